#pragma once
// Internal helpers shared by the text readers (XYZ, PLY/PCD headers, Moving AI): line walking with
// line numbers and byte offsets, strict number parsing, and message formatting.

#include "aoctomap/error.h"
#include "aoctomap/point_cloud.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aoctomap::io_detail
{
    /// The whole file in memory; throws ParseError naming the file when it cannot be read.
    std::string readFile(const std::string &path);

    /// Writes bytes to a file, throwing Error naming the file on failure. Writes to a temporary
    /// name first and renames, so a failed write never leaves a partial file behind.
    void writeFile(const std::string &path, std::string_view bytes);

    /// Walks text line by line; LF and CRLF both end a line, a last line without newline counts.
    class LineScanner
    {
    public:
        /// startOffset/startLine let a body be scanned after a header: line numbers stay those of the file.
        LineScanner(std::string_view text, std::string file, std::size_t startOffset = 0, std::size_t startLine = 0);

        /// The next line without its line end; false at the end of the text.
        bool next(std::string_view &line);
        /// 1-based number of the line last returned by next().
        std::size_t lineNumber() const { return line_; }
        /// Byte offset just past the line last returned (after its line end).
        std::size_t offset() const { return pos_; }
        const std::string &file() const { return file_; }

        [[noreturn]] void fail(const std::string &message) const;

    private:
        std::string_view text_;
        std::string file_;
        std::size_t pos_;
        std::size_t line_ = 0;
    };

    /// Whitespace-separated words across line ends (PLY/PCD ascii bodies), with the line of the
    /// word last returned for messages.
    class WordScanner
    {
    public:
        explicit WordScanner(LineScanner lines)
          : lines_(std::move(lines))
        {
        }

        /// The next word; false at the end of the text.
        bool next(std::string_view &word);
        /// Whether the line of the last word has more words after it.
        bool lineHasMore() const { return index_ < words_.size(); }
        const LineScanner &lines() const { return lines_; }
        [[noreturn]] void fail(const std::string &message) const { lines_.fail(message); }

    private:
        LineScanner lines_;
        std::vector<std::string_view> words_;
        std::size_t index_ = 0;
    };

    /// Splits a line at spaces and tabs (runs of them count once).
    void splitWords(std::string_view line, std::vector<std::string_view> &words);

    /// Strict parsers: the whole token must be the number, no trailing characters.
    bool parseDouble(std::string_view token, double &value);
    bool parseInt(std::string_view token, std::int64_t &value);

    /// Appends the shortest text that reads back to the same value (as float unless
    /// doublePrecision).
    void appendNumber(std::string &out, double value, bool doublePrecision = true);
    /// "x y z\n" per point, as the ascii bodies of XYZ, PLY and PCD have them.
    void appendAsciiPoints(std::string &out, const PointCloud &cloud, bool doublePrecision);

    /// A token for an error message, quoted and cut to a readable length.
    std::string quote(std::string_view token);
}  // namespace aoctomap::io_detail
