#include "cli.h"

#include "aoctomap/error.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <typeinfo>

namespace aoctomap::cli
{
    namespace
    {
        /// What messages put before a command's name: the tool's, or nothing for a program of
        /// its own (runProgram).
        std::string commandPrefix = "aoctomap ";
    }  // namespace

    bool parseOptions(const std::string &command, const std::string &usage, const std::vector<std::string> &args,
                      po::options_description &options, po::variables_map &values, const std::vector<std::string> &positional)
    {
        options.add_options()("help,h", "show this help");
        po::positional_options_description positions;
        for (const std::string &name : positional)
            positions.add(name.c_str(), 1);
        try
        {
            // No guessing of abbreviations: `--in` is unknown, not `--inflation`.
            const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
            const po::parsed_options parsed =
                po::command_line_parser(args).options(options).positional(positions).style(style).run();
            po::store(parsed, values);
            // Boost reads "-5" as a huge unsigned number: counts and seeds refuse a sign.
            for (const po::option &option : parsed.options)
            {
                if (!values.count(option.string_key) || option.value.empty() || option.value.front().empty() ||
                    option.value.front().front() != '-')
                    continue;
                const std::type_info &type = values[option.string_key].value().type();
                if (type == typeid(unsigned) || type == typeid(unsigned long) || type == typeid(unsigned long long))
                    throw UsageError("--" + option.string_key + " must be a count >= 0, not " + option.value.front());
            }
            if (values.count("help"))
            {
                std::cout << "usage: " << commandPrefix << command << " " << usage << "\n\n" << options << "\n";
                return false;
            }
            po::notify(values);
        }
        catch (const po::error &e)
        {
            throw UsageError(e.what());
        }
        return true;
    }

    StagedOutputs::~StagedOutputs()
    {
        for (const auto &[staged, path] : files_)
            std::remove(staged.c_str());
    }

    std::string StagedOutputs::stage(const po::variables_map &values, const std::string &flag,
                                     std::initializer_list<const char *> extensions)
    {
        if (!values.count(flag))
            return {};
        const std::string path = values[flag].as<std::string>();
        if (extensions.size() > 0 &&
            std::none_of(extensions.begin(), extensions.end(), [&](const char *ext) { return endsWith(path, ext); }))
        {
            std::string names;
            for (const char *ext : extensions)
                names += (names.empty() ? "" : " or ") + std::string(ext);
            throw UsageError("--" + flag + " " + path + ": expected a file name ending in " + names);
        }
        const std::filesystem::path target(path);
        // A folder that is not there fails now, before the work, and names the user's path.
        if (!target.parent_path().empty() && !std::filesystem::is_directory(target.parent_path()))
            throw std::runtime_error(path + ": cannot write: the folder " + target.parent_path().string() + " does not exist");
        if (std::filesystem::is_directory(target))
            throw std::runtime_error(path + ": cannot write: it is a folder");
        std::string staged = (target.parent_path() / (".staged-" + target.filename().string())).string();
        files_.emplace_back(staged, path);
        return staged;
    }

    void StagedOutputs::commit()
    {
        for (const auto &[staged, path] : files_)
            if (std::rename(staged.c_str(), path.c_str()) != 0)
                throw std::runtime_error(path + ": cannot move the written file into place");
        files_.clear();
    }

    int checkedTreeDepth(int depth, int dim)
    {
        const int deepest = dim == 2 ? AdaptiveTree<2>::kMaxDepth : AdaptiveTree<3>::kMaxDepth;
        if (depth < 0 || depth > deepest)
            throw UsageError("--depth must lie in 0.." + std::to_string(deepest) + " for --dim " + std::to_string(dim) +
                             ", not " + std::to_string(depth));
        return depth;
    }

    void requireOneOf(const po::variables_map &values, std::initializer_list<const char *> flags)
    {
        int present = 0;
        std::string names;
        for (const char *flag : flags)
        {
            present += values.count(flag) ? 1 : 0;
            if (!names.empty())
                names += ", ";
            names += "--";
            names += flag;
        }
        if (present != 1)
            throw UsageError("exactly one of " + names + " is required");
    }

    int runGuarded(const Command &command, const std::vector<std::string> &args)
    {
        try
        {
            return command.run(args);
        }
        catch (const UsageError &e)
        {
            std::cerr << commandPrefix << command.name << ": " << e.what() << "\n"
                      << "try '" << commandPrefix << command.name << " --help'\n";
            return 2;
        }
        catch (const std::exception &e)
        {
            std::cerr << commandPrefix << command.name << ": error: " << e.what() << "\n";
            return 1;
        }
    }

    int runProgram(const std::string &program, int argc, char **argv,
                   const std::function<int(const std::vector<std::string> &args)> &run)
    {
        commandPrefix.clear();
        return runGuarded({program, "", run}, std::vector<std::string>(argv + 1, argv + argc));
    }

    std::string jsonString(const std::string &text)
    {
        std::string out = "\"";
        for (const char c : text)
        {
            switch (c)
            {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20)
                {
                    char buffer[8];
                    std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
                    out += buffer;
                }
                else
                    out += c;
            }
        }
        return out + "\"";
    }

    namespace
    {
        std::string jsonNumber(double value)
        {
            if (!std::isfinite(value))
                return "null";
            char buffer[32];
            return std::string(buffer, std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
        }
    }  // namespace

    void JsonObject::key(const std::string &name)
    {
        if (!body_.empty())
            body_ += ',';
        body_ += jsonString(name) + ':';
    }

    JsonObject &JsonObject::add(const std::string &name, const std::string &value)
    {
        key(name);
        body_ += jsonString(value);
        return *this;
    }

    JsonObject &JsonObject::add(const std::string &name, double value)
    {
        key(name);
        body_ += jsonNumber(value);
        return *this;
    }

    JsonObject &JsonObject::add(const std::string &name, long long value)
    {
        key(name);
        body_ += std::to_string(value);
        return *this;
    }

    JsonObject &JsonObject::add(const std::string &name, bool value)
    {
        key(name);
        body_ += value ? "true" : "false";
        return *this;
    }

    JsonObject &JsonObject::add(const std::string &name, const std::vector<double> &values)
    {
        key(name);
        body_ += '[';
        for (std::size_t i = 0; i < values.size(); ++i)
        {
            if (i > 0)
                body_ += ',';
            body_ += jsonNumber(values[i]);
        }
        body_ += ']';
        return *this;
    }

    JsonObject &JsonObject::addNull(const std::string &name)
    {
        key(name);
        body_ += "null";
        return *this;
    }

    bool endsWith(const std::string &text, const std::string &suffix)
    {
        return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
    }

    std::string shortestNumber(double value)
    {
        char buffer[32];
        return std::string(buffer, std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
    }

    std::vector<double> parseNumberList(const std::string &flag, const std::string &text)
    {
        std::vector<double> numbers;
        std::size_t begin = 0;
        while (true)
        {
            const std::size_t end = std::min(text.find(',', begin), text.size());
            const std::string item = text.substr(begin, end - begin);
            double value = 0;
            const auto [ptr, error] = std::from_chars(item.data(), item.data() + item.size(), value);
            if (item.empty() || error != std::errc() || ptr != item.data() + item.size() || !std::isfinite(value))
                throw UsageError("--" + flag + " expects comma-separated numbers, got '" + text + "' ('" + item +
                                 "' is not a number)");
            numbers.push_back(value);
            if (end == text.size())
                return numbers;
            begin = end + 1;
        }
    }
}  // namespace aoctomap::cli
