#pragma once
// Shared by the benchmark executables: timing, medians, the machine's name and CSV output (their
// flags are parsed with the project's aoctomap_cli, see apps/common/cli.h).

#include "cli.h"

#include "aoctomap/detail/statistics.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace aoctomap::bench
{
    /// Milliseconds taken by fn().
    template <typename Fn>
    double timeMs(Fn &&fn)
    {
        const auto start = std::chrono::steady_clock::now();
        fn();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

    using detail::median;
    using detail::percentile;

    /// The CPU model from /proc/cpuinfo and the core count, for the tables.
    inline std::string machineName()
    {
        std::ifstream in("/proc/cpuinfo");
        std::string line, model = "unknown CPU";
        int cores = 0;
        while (std::getline(in, line))
        {
            if (line.rfind("model name", 0) == 0 && model == "unknown CPU")
                model = line.substr(line.find(':') + 2);
            if (line.rfind("processor", 0) == 0)
                ++cores;
        }
        return model + ", " + std::to_string(cores) + " cores";
    }
}  // namespace aoctomap::bench
