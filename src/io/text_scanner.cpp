#include "text_scanner.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace aoctomap::io_detail
{
    std::string readFile(const std::string &path)
    {
        // A directory opens and reads as empty, and a device or pipe may never end: only
        // regular files (or links to them) are read.
        std::error_code error;
        const auto status = std::filesystem::status(path, error);
        if (!error && std::filesystem::is_directory(status))
            throw ParseError(path, ParseError::Unit::None, 0, "is a directory, expected a file");
        if (!error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
            throw ParseError(path, ParseError::Unit::None, 0, "is not a regular file (a device, pipe or socket)");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ParseError(path, ParseError::Unit::None, 0, "cannot open file for reading");
        std::ostringstream buffer;
        buffer << in.rdbuf();
        if (in.bad())
            throw ParseError(path, ParseError::Unit::None, 0, "read error");
        return std::move(buffer).str();
    }

    void writeFile(const std::string &path, std::string_view bytes)
    {
        const std::string temporary = path + ".part";
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            if (!out)
                throw Error(path + ": cannot open file for writing");
            out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
            out.flush();
            if (!out)
            {
                out.close();
                std::remove(temporary.c_str());
                throw Error(path + ": write failed");
            }
        }
        if (std::rename(temporary.c_str(), path.c_str()) != 0)
        {
            std::remove(temporary.c_str());
            throw Error(path + ": cannot replace file");
        }
    }

    LineScanner::LineScanner(std::string_view text, std::string file, std::size_t startOffset, std::size_t startLine)
      : text_(text)
      , file_(std::move(file))
      , pos_(startOffset)
      , line_(startLine)
    {
    }

    bool LineScanner::next(std::string_view &line)
    {
        if (pos_ >= text_.size())
            return false;
        std::size_t end = text_.find('\n', pos_);
        const std::size_t after = end == std::string_view::npos ? text_.size() : end + 1;
        if (end == std::string_view::npos)
            end = text_.size();
        if (end > pos_ && text_[end - 1] == '\r')
            --end;
        line = text_.substr(pos_, end - pos_);
        pos_ = after;
        ++line_;
        return true;
    }

    void LineScanner::fail(const std::string &message) const
    {
        // Before the first line is read (an empty file) the fault is on line 1, not 0.
        throw ParseError(file_, ParseError::Unit::Line, std::max<std::size_t>(line_, 1), message);
    }

    bool WordScanner::next(std::string_view &word)
    {
        while (index_ >= words_.size())
        {
            std::string_view line;
            if (!lines_.next(line))
                return false;
            splitWords(line, words_);
            index_ = 0;
        }
        word = words_[index_++];
        return true;
    }

    void splitWords(std::string_view line, std::vector<std::string_view> &words)
    {
        words.clear();
        std::size_t i = 0;
        while (i < line.size())
        {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
                ++i;
            const std::size_t start = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
                ++i;
            if (i > start)
                words.push_back(line.substr(start, i - start));
        }
    }

    bool parseDouble(std::string_view token, double &value)
    {
        const char *first = token.data();
        const char *last = token.data() + token.size();
        if (first != last && *first == '+')  // from_chars rejects a leading '+', files use it
            ++first;
        const auto [ptr, ec] = std::from_chars(first, last, value);
        return ec == std::errc() && ptr == last && first != last;
    }

    bool parseInt(std::string_view token, std::int64_t &value)
    {
        const char *first = token.data();
        const char *last = token.data() + token.size();
        if (first != last && *first == '+')
            ++first;
        const auto [ptr, ec] = std::from_chars(first, last, value);
        return ec == std::errc() && ptr == last && first != last;
    }

    void appendNumber(std::string &out, double value, bool doublePrecision)
    {
        char buffer[32];
        const auto result = doublePrecision ? std::to_chars(buffer, buffer + sizeof(buffer), value)
                                            : std::to_chars(buffer, buffer + sizeof(buffer), static_cast<float>(value));
        out.append(buffer, result.ptr);
    }

    void appendAsciiPoints(std::string &out, const PointCloud &cloud, bool doublePrecision)
    {
        out.reserve(out.size() + cloud.size() * (doublePrecision ? 60 : 30));
        for (const Point3 &p : cloud.points)
            for (int axis = 0; axis < 3; ++axis)
            {
                appendNumber(out, p[axis], doublePrecision);
                out += axis < 2 ? ' ' : '\n';
            }
    }

    std::string quote(std::string_view token)
    {
        constexpr std::size_t maxShown = 40;
        std::string shown;
        for (char c : token.substr(0, maxShown))
            shown += (c >= 32 && c < 127) ? c : '?';
        if (token.size() > maxShown)
            shown += "...";
        return "'" + shown + "'";
    }
}  // namespace aoctomap::io_detail
