#pragma once
// Shared by the benchmark executables: timing, medians, the machine's name, CSV output.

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

    inline double median(std::vector<double> values)
    {
        if (values.empty())
            return 0;
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
    }

    /// The nearest-rank q-quantile (q in [0, 1]; 0.5 the median, 0.95 the p95); 0 for no values.
    inline double percentile(std::vector<double> values, double q)
    {
        if (values.empty())
            return 0;
        std::sort(values.begin(), values.end());
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
        return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
    }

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
