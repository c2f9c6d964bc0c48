#pragma once
// Shared plumbing of the aoctomap subcommands and of the programs in bench/ and demos/: option
// parsing with --help, the exit-code contract (0 ok, 1 runtime error, 2 usage error) and one-line
// JSON output.

#include "aoctomap/detail/statistics.h"

#include <boost/program_options.hpp>

#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace aoctomap::cli
{
    namespace po = boost::program_options;

    /// Wrong flags or values: printed with the usage line, exit status 2.
    class UsageError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct Command
    {
        std::string name;
        std::string summary;
        std::function<int(const std::vector<std::string> &args)> run;
    };

    /// Parses args against `options` (plus --help). Returns false when --help was printed.
    /// Positional names are given in order. Throws UsageError for anything malformed.
    bool parseOptions(const std::string &command, const std::string &usage, const std::vector<std::string> &args,
                      po::options_description &options, po::variables_map &values,
                      const std::vector<std::string> &positional = {});

    /// --depth D for a tree of dimension dim: UsageError unless 0 <= D <= the tree's deepest level.
    int checkedTreeDepth(int depth, int dim);

    /// The value of an integer flag, or UsageError ("--repeats 0: expected 1 or more") below `least`.
    template <typename T>
    T atLeast(const po::variables_map &values, const std::string &flag, T least)
    {
        static_assert(std::is_integral_v<T>, "integer flags only");
        const T value = values[flag].as<T>();
        if (value < least)
            throw UsageError("--" + flag + " " + std::to_string(value) + ": expected " + std::to_string(least) + " or more");
        return value;
    }

    /// Throws UsageError unless exactly one of the flags is present.
    void requireOneOf(const po::variables_map &values, std::initializer_list<const char *> flags);

    /// Runs a command, turning exceptions into the message on stderr and the exit status.
    int runGuarded(const Command &command, const std::vector<std::string> &args);

    /// main() of a program of its own (a benchmark or demo): runs `run` on argv[1..] under the
    /// rules of an aoctomap subcommand (parseOptions, exit status 2 for usage errors, 1 for
    /// runtime errors), with messages and usage lines naming `program` alone.
    int runProgram(const std::string &program, int argc, char **argv,
                   const std::function<int(const std::vector<std::string> &args)> &run);

    /// A flat JSON object written in insertion order, numbers in shortest round-trip form.
    class JsonObject
    {
    public:
        JsonObject &add(const std::string &key, const std::string &value);
        JsonObject &add(const std::string &key, const char *value) { return add(key, std::string(value)); }
        JsonObject &add(const std::string &key, double value);
        JsonObject &add(const std::string &key, long long value);
        JsonObject &add(const std::string &key, std::size_t value) { return add(key, static_cast<long long>(value)); }
        JsonObject &add(const std::string &key, int value) { return add(key, static_cast<long long>(value)); }
        JsonObject &add(const std::string &key, bool value);
        JsonObject &add(const std::string &key, const std::vector<double> &values);
        JsonObject &addNull(const std::string &key);
        std::string str() const { return "{" + body_ + "}"; }

    private:
        void key(const std::string &name);
        std::string body_;
    };

    /// A command's output files, written whole or not at all, and all of them or none: each is
    /// written to stage(path), a hidden file beside it with the same extension (writers choose the
    /// format by it), and commit() moves them all into place once every one is written. Without a
    /// commit (an error on the way) the staged files are removed and no output appears.
    class StagedOutputs
    {
    public:
        StagedOutputs() = default;
        StagedOutputs(const StagedOutputs &) = delete;
        StagedOutputs &operator=(const StagedOutputs &) = delete;
        ~StagedOutputs();
        /// Where to write the file the flag names until commit(), or empty when the flag is absent.
        /// Throws UsageError for a name without an extension among `extensions` (lower case, with
        /// the dot), when given.
        std::string stage(const po::variables_map &values, const std::string &flag,
                          std::initializer_list<const char *> extensions = {});
        void commit();

    private:
        std::vector<std::pair<std::string, std::string>> files_;  // staged, final
    };

    /// Escapes a string for JSON.
    std::string jsonString(const std::string &text);

    bool endsWith(const std::string &text, const std::string &suffix);
    using detail::median;
    using detail::percentile;
    /// The shortest text that reads back as the same double.
    std::string shortestNumber(double value);
    /// "2.6,2.8,3" -> {2.6, 2.8, 3}; UsageError naming the flag for anything else.
    std::vector<double> parseNumberList(const std::string &flag, const std::string &text);

    int commandInfo(const std::vector<std::string> &args);
    int commandConvert(const std::vector<std::string> &args);
    int commandPerlin(const std::vector<std::string> &args);
    int commandShapes(const std::vector<std::string> &args);
    int commandOnline(const std::vector<std::string> &args);
    int commandTree(const std::vector<std::string> &args);
    int commandMovingAi(const std::vector<std::string> &args);
    int commandPlan(const std::vector<std::string> &args);
    int commandExperiment(const std::vector<std::string> &args);
    int commandDownsample(const std::vector<std::string> &args);
}  // namespace aoctomap::cli
