// The hulls' orientation predicates (src/geometry/exact_orientation.h) against CGAL's exact ones,
// on the inputs where each of their steps answers: random points (the filter), exactly
// degenerate sets on dyadic and float32 grids (the integers), nearly degenerate ones (interval
// arithmetic and integers), and coordinates too far apart in magnitude for 61-bit integers (CGAL).

#include "geometry/exact_orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
    namespace gd = aoctomap::geometry_detail;
    using P2 = gd::Kernel::Point_2;
    using P3 = gd::Kernel::Point_3;

    /// Every ordered quadruple (3D) of a few points and every triple (2D) of their projections
    /// against CGAL; returns the number of zero orientations seen, so a test can check that it
    /// reached the degenerate cases it was written for.
    int expectSameAsCgal(const std::vector<P3> &points)
    {
        int zeros = 0;
        const std::size_t n = points.size();
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b)
                for (std::size_t c = 0; c < n; ++c)
                {
                    const P2 pa(points[a].x(), points[a].y()), pb(points[b].x(), points[b].y()), pc(points[c].x(), points[c].y());
                    EXPECT_EQ(gd::orientation(pa, pb, pc), CGAL::orientation(pa, pb, pc)) << a << ' ' << b << ' ' << c;
                    EXPECT_EQ(gd::collinear(points[a], points[b], points[c]), CGAL::collinear(points[a], points[b], points[c]));
                    for (std::size_t d = 0; d < n; ++d)
                    {
                        const CGAL::Orientation expected = CGAL::orientation(points[a], points[b], points[c], points[d]);
                        EXPECT_EQ(gd::orientation(points[a], points[b], points[c], points[d]), expected)
                            << a << ' ' << b << ' ' << c << ' ' << d;
                        zeros += expected == CGAL::ZERO;
                    }
                }
        return zeros;
    }

    /// Six points on a plane through base, spanned by two lattice vectors, with coordinates
    /// exact in double: a face of a depth-quantized or grid-aligned scan.
    std::vector<P3> planarLatticePoints(std::mt19937 &rng, double base, double unit)
    {
        std::uniform_int_distribution<int> step(-40, 40);
        const double ax = step(rng), ay = step(rng), az = step(rng), bx = step(rng), by = step(rng), bz = step(rng);
        std::vector<P3> points;
        for (int k = 0; k < 6; ++k)
        {
            const double s = step(rng), t = step(rng);
            points.emplace_back(base + unit * (s * ax + t * bx), base + unit * (s * ay + t * by),
                                base + unit * (s * az + t * bz));
        }
        return points;
    }
}  // namespace

TEST(ExactOrientation, AgreesWithCgalOnRandomPoints)
{
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
    for (int trial = 0; trial < 200; ++trial)
    {
        std::vector<P3> points;
        for (int k = 0; k < 5; ++k)
            points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
        expectSameAsCgal(points);
    }
}

TEST(ExactOrientation, AgreesWithCgalOnPlanarLattices)
{
    std::mt19937 rng(2);
    int zeros = 0;
    for (const double unit : {1.0, 0.001, 0x1p-20, 0.1f * 1.0, 1e-9})
        for (const double base : {0.0, 3.25, 17.0, -1234.5})
            for (int trial = 0; trial < 10; ++trial)
                zeros += expectSameAsCgal(planarLatticePoints(rng, base, unit));
    EXPECT_GT(zeros, 100000);
}

TEST(ExactOrientation, AgreesWithCgalOnFloatQuantizedScans)
{
    // A depth camera's points: float32 coordinates on a few exact depth planes z = const, and
    // on lines where a row of the image meets a plane.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> lateral(-3.0f, 3.0f);
    std::uniform_int_distribution<int> depthPlane(0, 2);
    int zeros = 0;
    for (int trial = 0; trial < 100; ++trial)
    {
        const float depths[3] = {lateral(rng) + 5.0f, lateral(rng) + 5.0f, lateral(rng) + 5.0f};
        const float row = lateral(rng);
        std::vector<P3> points;
        for (int k = 0; k < 6; ++k)
            points.emplace_back(lateral(rng), k % 2 == 0 ? row : lateral(rng), depths[depthPlane(rng)]);
        zeros += expectSameAsCgal(points);
    }
    EXPECT_GT(zeros, 10000);
}

TEST(ExactOrientation, AgreesWithCgalOnNearlyDegenerateSets)
{
    // Coplanar lattice points, one of them moved by an ulp along each axis in turn: the
    // filter cannot decide, the sign is a rounding away from zero.
    std::mt19937 rng(4);
    for (int trial = 0; trial < 60; ++trial)
    {
        std::vector<P3> points = planarLatticePoints(rng, 7.0, 0.01);
        const int axis = trial % 3;
        const double moved = std::nextafter(points[5][axis], trial % 2 == 0 ? 1e9 : -1e9);
        points[5] = P3(axis == 0 ? moved : points[5].x(), axis == 1 ? moved : points[5].y(), axis == 2 ? moved : points[5].z());
        expectSameAsCgal(points);
    }
}

TEST(ExactOrientation, AgreesWithCgalWhereIntegersDoNotFit)
{
    // Differences from 1e-300 to 1e3 (no 61-bit scale holds both), and from subnormals: these
    // go to CGAL's own predicate.
    const double tiny = std::numeric_limits<double>::denorm_min();
    expectSameAsCgal({P3(0, 0, 0), P3(1e-300, 0, 0), P3(0, 1e3, 0), P3(0, 0, 1e-300), P3(1e-300, 1e3, 1e-300)});
    expectSameAsCgal({P3(0, 0, 0), P3(tiny, 0, 0), P3(0, tiny, 0), P3(0, 0, tiny), P3(tiny, tiny, 2 * tiny)});
    expectSameAsCgal({P3(1e200, 1e200, 0), P3(-1e200, 1e200, 1), P3(1e200, -1e200, 2), P3(3e200, 3e200, 0)});
    expectSameAsCgal({P3(0.1, 0.2, 0.3), P3(0.1 + 1e-17, 0.2, 0.3), P3(0.1, 0.2 + 1e-16, 0.3), P3(1e-30, 1e-30, 1e-30)});
}
