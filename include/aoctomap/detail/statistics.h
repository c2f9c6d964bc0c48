#pragma once
// The one median and percentile every table of the project uses (the command-line tool, the
// benchmarks, the demos), so that two tables built from the same numbers agree.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace aoctomap::detail
{
    /// The median: the middle value, or the mean of the two middle values of an even count; NaN for
    /// no values.
    inline double median(std::vector<double> values)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        const std::size_t n = values.size();
        const auto middle = values.begin() + static_cast<std::ptrdiff_t>(n / 2);
        std::nth_element(values.begin(), middle, values.end());
        if (n % 2 == 1)
            return *middle;
        return (*std::max_element(values.begin(), middle) + *middle) / 2;
    }

    /// The nearest-rank q-quantile for q in [0, 1] (0 the least value, 0.95 the p95, 1 the
    /// greatest); NaN for no values. For the median, median().
    inline double percentile(std::vector<double> values, double q)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
        return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
    }
}  // namespace aoctomap::detail
