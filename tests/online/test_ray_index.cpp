// The ray index's approximate arc tangent against std::atan2: its error bound is what keeps the
// clearing walk's direction bounds conservative.

#include "online/ray_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    /// |a - b| with angles that differ by 2 pi counted as equal (at +-pi either sign may come).
    double angleError(double a, double b)
    {
        const double d = std::abs(a - b);
        return std::min(d, std::abs(d - 2 * kPi));
    }
}  // namespace

TEST(RayIndex, ApproxAtan2IsWithinItsBound)
{
    using aoctomap::online_detail::approxAtan2;
    using aoctomap::online_detail::kApproxAtan2Error;
    double worst = 0;
    // A fine sweep of the circle, radii from tiny to large, the axes and diagonals included.
    for (const double radius : {1e-9, 1.0, 37.5, 1e6})
        for (int k = 0; k <= 400000; ++k)
        {
            const double t = -kPi + 2 * kPi * k / 400000;
            const double y = radius * std::sin(t), x = radius * std::cos(t);
            worst = std::max(worst, angleError(approxAtan2(y, x), std::atan2(y, x)));
        }
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-50, 50);
    for (int k = 0; k < 200000; ++k)
    {
        const double y = u(rng), x = u(rng);
        worst = std::max(worst, angleError(approxAtan2(y, x), std::atan2(y, x)));
    }
    for (const double y : {0.0, -0.0, 1.0, -1.0})
        for (const double x : {0.0, -0.0, 1.0, -1.0})
            worst = std::max(worst, angleError(approxAtan2(y, x), std::atan2(y, x)));
    EXPECT_LT(worst, kApproxAtan2Error);
    // The bound is not slack by orders of magnitude: the fit's error is a quarter of it.
    EXPECT_GT(worst, kApproxAtan2Error / 10);
}
