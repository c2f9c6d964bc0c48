#pragma once
// Shared by the libFuzzer targets: the library's own errors are answers, anything else (another
// exception, a sanitizer report, a broken property) is a finding and aborts with a message.

#include "aoctomap/error.h"

#include <cstdio>
#include <cstdlib>

namespace aoctomap::fuzz
{
    [[noreturn]] inline void finding(const char *what)
    {
        std::fprintf(stderr, "fuzz finding: %s\n", what);
        std::abort();
    }

    inline void require(bool condition, const char *what)
    {
        if (!condition)
            finding(what);
    }

    /// Runs f; aoctomap::Error (ParseError, InvalidArgument) is an expected answer to bad input.
    template <typename F>
    void expectingErrors(const F &f)
    {
        try
        {
            f();
        }
        catch (const Error &)
        {
        }
    }
}  // namespace aoctomap::fuzz
