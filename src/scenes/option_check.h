#pragma once
// Internal: the range checks of the scene generators' options, with one message format.

#include "aoctomap/error.h"

#include <sstream>
#include <string>

namespace aoctomap::scenes_detail
{
    inline std::string str(double v)
    {
        std::ostringstream out;
        out << v;
        return out.str();
    }

    /// Throws InvalidArgument "<owner>::<name> = <value> is out of range: expected <expected>".
    inline void checkOption(bool ok, const char *owner, const std::string &name, const std::string &value,
                            const std::string &expected)
    {
        if (!ok)
            throw InvalidArgument(std::string(owner) + "::" + name + " = " + value + " is out of range: expected " + expected);
    }
}  // namespace aoctomap::scenes_detail
