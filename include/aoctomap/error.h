#pragma once
// Errors thrown by the library. Every message names what was wrong, where, and what was expected,
// so a user can fix the input without reading the code.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace aoctomap
{
    /// Base of every error the library throws.
    class Error : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// A file could not be read or parsed. what() is "<file>:<line>: <message>" for text and
    /// "<file>: byte <offset>: <message>" for binary content (compiler style, so editors jump there).
    class ParseError : public Error
    {
    public:
        enum class Unit
        {
            Line,
            Byte,
            None
        };

        ParseError(std::string file, Unit unit, std::size_t position, const std::string &message);

        const std::string &file() const { return file_; }
        Unit unit() const { return unit_; }
        /// 1-based line number for Unit::Line, 0-based byte offset for Unit::Byte.
        std::size_t position() const { return position_; }

    private:
        std::string file_;
        Unit unit_;
        std::size_t position_;
    };

    /// An argument given to the API is out of its valid range (negative size, NaN, empty input...).
    class InvalidArgument : public Error
    {
    public:
        using Error::Error;
    };
}  // namespace aoctomap
