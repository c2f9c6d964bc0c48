// The ray index: its approximate arc tangent against std::atan2 and its bounds on asin and cos
// against the functions (what keeps the clearing walk's direction bounds conservative), and the
// rays it lists for a box.

#include "online/ray_index.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using aoctomap::online_detail::RayIndex;
using aoctomap::online_detail::ScanArray;
using Vector = Eigen::Vector3d;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    /// Whether the ray ends in the box grown by 1e-9 m: a ray's end, origin + direction * length,
    /// is its hit to within rounding, so a hit on the box's bound counts.
    bool endsIn(const RayIndex<3> &rays, std::uint32_t ray, const Eigen::AlignedBox3d &box)
    {
        const Vector end = rays.origin() + rays.direction(ray) * rays.length(ray);
        return (end.array() >= box.min().array() - 1e-9).all() && (end.array() <= box.max().array() + 1e-9).all();
    }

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

TEST(RayIndex, CheapBoundsStayOnTheirSide)
{
    // asinAbove and cosBelow widen the direction intervals: they must never cross the function.
    using aoctomap::online_detail::asinAbove;
    using aoctomap::online_detail::cosBelow;
    constexpr int kSteps = 1 << 20;
    for (int i = 0; i <= kSteps; ++i)
    {
        const double x = static_cast<double>(i) / kSteps;
        ASSERT_GE(asinAbove(x), std::asin(x)) << "x = " << x;
        const double angle = x * kPi / 2;
        ASSERT_LE(cosBelow(angle), std::cos(angle)) << "angle = " << angle;
    }
    // Tight where the walk uses them most: small angles.
    EXPECT_LT(asinAbove(0.1) - std::asin(0.1), 1e-3);
    EXPECT_LT(std::cos(0.5) - cosBelow(0.5), 1e-6);
}

TEST(RayIndex, EveryRayToAPointOfABoxIsListedForTheBox)
{
    // around(box, 0) and the bins must list every ray whose hit lies in the box, also for rays
    // on a bin's edge, past the azimuth seam at +-pi and steep above or below the origin: the
    // approximate arc tangents of the bounds and of the rays' own bins must not drop one.
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(0, 1);
    int checked = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        const Vector origin(u(rng) * 4 - 2, u(rng) * 4 - 2, u(rng) * 2);
        // A box off the origin; every few trials straddling the seam (-x, y near 0) or steep.
        Vector centre(u(rng) * 40 - 20, u(rng) * 40 - 20, u(rng) * 10 - 5);
        if (trial % 3 == 1)
            centre = origin + Vector(-5 - 20 * u(rng), 0.01 * (u(rng) - 0.5), u(rng) - 0.5);
        if (trial % 3 == 2)
            centre = origin + Vector(0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5), (u(rng) < 0.5 ? -1 : 1) * (3 + 10 * u(rng)));
        const Vector half = Vector::Constant(0.01 + 0.3 * u(rng));
        Eigen::AlignedBox3d box(Vector(centre - half), Vector(centre + half));
        // Every fourth trial: the box's lowest-azimuth corner (max x, min y, in the quadrant
        // x, y > 0) on the edge between two azimuth bins (3000 hits: 128 bins), and a hit on
        // that corner: its ray lies on the box's own bound.
        const bool onEdge = trial % 4 == 3;
        Vector corner = Vector::Zero();
        if (onEdge)
        {
            const double azimuth = -kPi + 2 * kPi * (33 + trial % 30) / 128;  // in (0, pi / 2)
            const double range = 5 + 20 * u(rng), w = 0.05 + 0.5 * u(rng);
            corner = origin + Vector(range * std::cos(azimuth), range * std::sin(azimuth), 0.5 * (u(rng) - 0.5));
            box = Eigen::AlignedBox3d(Vector(corner.x() - w, corner.y(), corner.z() - w),
                                      Vector(corner.x(), corner.y() + w, corner.z() + w));
        }
        if (box.contains(origin))
            continue;
        ScanArray<Vector> hits;
        for (int k = 0; k < 3000; ++k)
        {
            const Vector inside = box.min() + Vector(u(rng), u(rng), u(rng)).cwiseProduct(box.sizes());
            // Half in the box, half scattered, so the bins hold rays of other directions too.
            hits.push_back(k % 2 ? inside : Vector(origin + Vector(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 60));
        }
        if (onEdge)
            hits.front() = corner;
        aoctomap::tree_detail::ChunkRunner runner(1, hits.size());
        const RayIndex<3> rays(origin, hits, runner);
        std::size_t listed = 0, expected = 0;
        rays.anyRayIn(rays.around(box, 0.0), 0.0, [&](std::uint32_t ray) {
            listed += endsIn(rays, ray, box) ? 1 : 0;
            return false;
        });
        for (std::uint32_t ray = 0; ray < rays.rayCount(); ++ray)
            expected += endsIn(rays, ray, box) ? 1 : 0;
        ASSERT_EQ(listed, expected) << "trial " << trial;
        ++checked;
    }
    EXPECT_GT(checked, 250);
}

TEST(RayIndex, RaysOfARingSensorsBandAreListedAtItsEdges)
{
    // A 3D index keeps only the rows of bins that the rays' band of elevations meets. Boxes at
    // the band's top and bottom rings, and across them, must still list every ray ending in them,
    // and the pyramid must not report them shorter than they are.
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(0, 1);
    int checked = 0;
    for (int trial = 0; trial < 60; ++trial)
    {
        const Vector origin(u(rng) * 4 - 2, u(rng) * 4 - 2, 1 + u(rng));
        const double top = 0.1 + 0.2 * u(rng), spacing = 0.02;
        ScanArray<Vector> hits;
        for (int ring = 0; ring < 36; ++ring)
            for (int step = 0; step < 256; ++step)
            {
                const double elevation = top - ring * spacing, azimuth = -kPi + 2 * kPi * (step + 0.5 * u(rng)) / 256;
                const double range = 3 + 27 * u(rng);
                hits.push_back(origin + range * Vector(std::cos(elevation) * std::cos(azimuth),
                                                       std::cos(elevation) * std::sin(azimuth), std::sin(elevation)));
            }
        aoctomap::tree_detail::ChunkRunner runner(1, hits.size());
        const RayIndex<3> rays(origin, hits, runner);
        for (int query = 0; query < 20; ++query)
        {
            // A hit of the top or bottom ring (or any ring), and a box around it.
            const int ring = query % 3 == 0 ? 0 : query % 3 == 1 ? 35 : static_cast<int>(rng() % 36);
            const Vector &hit = hits[static_cast<std::size_t>(ring * 256) + rng() % 256];
            const Vector half = Vector::Constant(0.005 + 0.3 * u(rng));
            const Eigen::AlignedBox3d box(Vector(hit - half), Vector(hit + half));
            if (box.contains(origin))
                continue;
            std::size_t listed = 0, expected = 0;
            double longest = 0;
            for (std::uint32_t ray = 0; ray < rays.rayCount(); ++ray)
                if (endsIn(rays, ray, box))
                {
                    ++expected;
                    longest = std::max(longest, rays.length(ray));
                }
            const auto directions = rays.around(box, 0.0);
            rays.anyRayIn(directions, 0.0, [&](std::uint32_t ray) {
                listed += endsIn(rays, ray, box) ? 1 : 0;
                return false;
            });
            ASSERT_GT(expected, 0u);
            ASSERT_EQ(listed, expected) << "trial " << trial << ", ring " << ring;
            ASSERT_GE(rays.longestIn(directions), longest) << "trial " << trial << ", ring " << ring;
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

TEST(RayIndex, ALengthBoundListsExactlyTheRaysThatLong)
{
    // Rays come longest first within a bin, and anyRayIn stops a bin at the first shorter than
    // the bound: every ray of that length or more is still listed, each once, and no other.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    ScanArray<Vector> hits;
    const Vector origin(0.5, -0.2, 1);
    for (int k = 0; k < 20000; ++k)
    {
        // Few directions (many rays a bin) and many lengths, some repeated exactly.
        const Vector direction = Vector(k % 7 - 3, (k / 7) % 5 - 2, 0.5).normalized();
        const double length = k % 3 == 0 ? 10.0 : 1 + 30 * (u(rng) + 1) / 2;
        hits.push_back(origin + direction * length);
    }
    aoctomap::tree_detail::ChunkRunner runner(2, hits.size());
    const RayIndex<3> rays(origin, hits, runner);
    aoctomap::online_detail::Directions all;
    all.all = true;
    for (const double bound : {0.0, 5.0, 10.0, 10.000001, 25.0, 40.0})
    {
        std::vector<int> seen(rays.rayCount(), 0);
        rays.anyRayIn(all, bound, [&](std::uint32_t ray) {
            ++seen[ray];
            return false;
        });
        for (std::uint32_t ray = 0; ray < rays.rayCount(); ++ray)
            ASSERT_EQ(seen[ray], rays.length(ray) >= bound ? 1 : 0) << "bound " << bound << " ray " << ray;
    }
}
