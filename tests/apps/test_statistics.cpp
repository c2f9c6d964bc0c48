// The median and percentile every table uses, against sorting by hand.

#include "aoctomap/detail/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using aoctomap::detail::median;
using aoctomap::detail::percentile;

TEST(Statistics, MedianIsTheMiddleOrTheMeanOfTheTwoMiddleValues)
{
    EXPECT_EQ(median({3, 1, 2}), 2);
    EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
    EXPECT_EQ(median({7}), 7);
    EXPECT_TRUE(std::isnan(median({})));
    std::mt19937_64 rng(3);
    for (int n = 1; n < 60; ++n)
    {
        std::vector<double> values(static_cast<std::size_t>(n));
        for (double &v : values)
            v = std::uniform_int_distribution<int>(0, 9)(rng);  // ties too
        std::vector<double> sorted = values;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t h = sorted.size() / 2;
        EXPECT_EQ(median(values), n % 2 ? sorted[h] : (sorted[h - 1] + sorted[h]) / 2) << n;
    }
}

TEST(Statistics, PercentileIsTheNearestRank)
{
    const std::vector<double> values{5, 1, 4, 2, 3};
    EXPECT_EQ(percentile(values, 0), 1);
    EXPECT_EQ(percentile(values, 0.2), 1);
    EXPECT_EQ(percentile(values, 0.21), 2);
    EXPECT_EQ(percentile(values, 0.95), 5);
    EXPECT_EQ(percentile(values, 1), 5);
    EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}
