// convexHullVertices / convexHullMesh against an independent brute force. Coordinates are small
// integers (exact in doubles), so the brute force uses exact integer arithmetic: by Carathéodory a
// point is not a hull vertex iff it lies in the closed triangle (2D) or tetrahedron (3D) of three
// or four other points, degenerate simplices (segments, triangles) included.

#include "aoctomap/geometry/convex_hull.h"

#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/tree/adaptive_tree.h"

#include "geometry/exact_hull_reference.h"
#include "test_support.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <utility>

using namespace aoctomap;

namespace
{
    using namespace aoctomap::test::exact;

    /// Everything a hull mesh promises, checked against the input and the expected vertices.
    /// solid says whether the points span 3D, i.e. whether the mesh must have triangles.
    void checkMesh(const std::vector<V3> &points, const HullMesh &mesh, const std::vector<std::size_t> &expected, bool solid)
    {
        ASSERT_EQ(mesh.vertices.size(), expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k)
            ASSERT_EQ(mesh.vertices[k], points[expected[k]]) << "vertex " << k;
        if (!solid)
        {
            EXPECT_TRUE(mesh.triangles.empty());
            return;
        }
        ASSERT_FALSE(mesh.triangles.empty());

        const int n = static_cast<int>(mesh.vertices.size());
        std::vector<I3> v;
        for (const V3 &q : mesh.vertices)
            v.push_back(exact(q));
        std::vector<I3> input;
        for (const V3 &q : points)
            input.push_back(exact(q));

        std::vector<int> used(n, 0);
        std::map<std::pair<int, int>, int> directedEdges;
        for (const auto &t : mesh.triangles)
        {
            for (int k = 0; k < 3; ++k)
            {
                ASSERT_GE(t[k], 0);
                ASSERT_LT(t[k], n);
                ++used[t[k]];
                ++directedEdges[{t[k], t[(k + 1) % 3]}];
            }
            const I3 normal = cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
            ASSERT_FALSE(isZero(normal)) << "degenerate triangle";
            // Outward orientation: no input point on the outer side of any triangle's plane.
            for (std::size_t i = 0; i < input.size(); ++i)
                ASSERT_LE(sign(dot(normal, input[i] - v[t[0]])), 0)
                    << "point " << i << " outside triangle (" << t[0] << ", " << t[1] << ", " << t[2] << ")";
        }
        // The triangle vertices are exactly the hull vertices.
        for (int k = 0; k < n; ++k)
            EXPECT_GT(used[k], 0) << "hull vertex " << k << " is in no triangle";

        // A closed, consistently oriented surface: every directed edge once, and its reverse once.
        for (const auto &[edge, count] : directedEdges)
        {
            EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
            const auto reverse = directedEdges.find({edge.second, edge.first});
            EXPECT_TRUE(reverse != directedEdges.end() && reverse->second == 1)
                << "edge " << edge.first << "-" << edge.second << " has no opposite";
        }
        const long long V = n;
        const long long E = static_cast<long long>(directedEdges.size()) / 2;
        const long long F = static_cast<long long>(mesh.triangles.size());
        EXPECT_EQ(V - E + F, 2) << "V " << V << " E " << E << " F " << F;
    }

    std::vector<V2> random2(std::mt19937_64 &rng, std::size_t n, int range, double offset = 0, double scale = 1)
    {
        std::uniform_int_distribution<int> u(-range, range);
        std::vector<V2> points;
        for (std::size_t i = 0; i < n; ++i)
            points.emplace_back(offset + scale * u(rng), offset + scale * u(rng));
        return points;
    }

    std::vector<V3> random3(std::mt19937_64 &rng, std::size_t n, int range, double offset = 0, double scale = 1)
    {
        std::uniform_int_distribution<int> u(-range, range);
        std::vector<V3> points;
        for (std::size_t i = 0; i < n; ++i)
            points.emplace_back(offset + scale * u(rng), offset + scale * u(rng), offset + scale * u(rng));
        return points;
    }

    /// Integer points on the plane through base spanned by integer directions u and w, or on the
    /// line base + s u when w is zero.
    std::vector<V3> randomFlat(std::mt19937_64 &rng, std::size_t n, int range, const V3 &base, const V3 &u, const V3 &w)
    {
        std::uniform_int_distribution<int> s(-range, range);
        std::vector<V3> points;
        for (std::size_t i = 0; i < n; ++i)
            points.push_back(base + s(rng) * u + s(rng) * w);
        return points;
    }

    std::vector<std::size_t> hull(const std::vector<V2> &points)
    {
        return convexHullVertices(points);
    }
    std::vector<std::size_t> hull(const std::vector<V3> &points)
    {
        return convexHullVertices(points);
    }
    HullMesh mesh(const std::vector<V3> &points)
    {
        return convexHullMesh(points);
    }

    /// Coordinate ranges from "everything collides" to "almost general position".
    constexpr int kRanges[] = {1, 2, 3, 5, 10, 1000};
    /// `count` seeded lattice points p, uniform over the cube of half-edge `outer`, with inner <=
    /// |p| <= outer.
    std::vector<V3> latticeShell(unsigned seed, std::size_t count, int outer, int inner)
    {
        std::mt19937_64 rng(seed);
        std::uniform_int_distribution<int> u(-outer, outer);
        std::vector<V3> points;
        while (points.size() < count)
        {
            const V3 p(u(rng), u(rng), u(rng));
            if (p.squaredNorm() <= double(outer) * outer && p.squaredNorm() >= double(inner) * inner)
                points.push_back(p);
        }
        return points;
    }
}  // namespace

TEST(ConvexHull2, EmptySingleAndIdentical)
{
    EXPECT_TRUE(hull(std::vector<V2>{}).empty());
    EXPECT_THAT(hull(std::vector<V2>{V2(3, -4)}), testing::ElementsAre(0u));
    EXPECT_THAT(hull(std::vector<V2>(6, V2(1.5, 2.5))), testing::ElementsAre(0u));
    EXPECT_THAT(hull(std::vector<V2>{V2(0, 0), V2(1, 0)}), testing::ElementsAre(0u, 1u));
    EXPECT_THAT(hull(std::vector<V2>{V2(1, 0), V2(1, 0), V2(0, 0), V2(0, 0)}), testing::ElementsAre(0u, 2u));
}

TEST(ConvexHull2, DuplicatesKeepTheLowestIndex)
{
    const std::vector<V2> points{V2(0.5, 0.5), V2(1, 0), V2(0, 0), V2(1, 1), V2(1, 0), V2(0, 1), V2(0, 0), V2(0, 1), V2(1, 1)};
    EXPECT_THAT(hull(points), testing::ElementsAre(1u, 2u, 3u, 5u));
}

TEST(ConvexHull2, CollinearGivesTheEndPoints)
{
    // Unordered, with repeats, on a slanted line.
    const std::vector<V2> points{V2(2, 3), V2(0, 1), V2(4, 5), V2(-3, -2), V2(1, 2), V2(4, 5), V2(-3, -2)};
    EXPECT_THAT(hull(points), testing::ElementsAre(2u, 3u));
    const std::vector<V2> vertical{V2(7, 0), V2(7, -5), V2(7, 2), V2(7, 9), V2(7, 1)};
    EXPECT_THAT(hull(vertical), testing::ElementsAre(1u, 3u));
}

TEST(ConvexHull2, PointsOnEdgesAreNotVertices)
{
    // A square's corners, edge midpoints and centre; then a triangle with points along its edges.
    std::vector<V2> square;
    for (int x = 0; x <= 2; ++x)
        for (int y = 0; y <= 2; ++y)
            square.emplace_back(x, y);
    EXPECT_THAT(hull(square), testing::ElementsAre(0u, 2u, 6u, 8u));
    const std::vector<V2> triangle{V2(1, 0), V2(0, 0), V2(2, 2), V2(4, 0), V2(3, 1), V2(1, 1), V2(2, 0)};
    EXPECT_THAT(hull(triangle), testing::ElementsAre(1u, 2u, 3u));
}

TEST(ConvexHull2, NonFiniteThrowsNamingTheIndex)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<V2> points{V2(0, 0), V2(1, 0), V2(0, 1), V2(nan, 0)};
    EXPECT_THAT([&] { hull(points); }, testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("point 3")));
    points[3] = V2(0, -inf);
    EXPECT_THROW(hull(points), InvalidArgument);
}

TEST(ConvexHull2, MatchesBruteForceOnRandomIntegerClouds)
{
    for (unsigned seed = 0; seed < 600; ++seed)
    {
        std::mt19937_64 rng(seed);
        const int range = kRanges[seed % std::size(kRanges)];
        const std::size_t n = 1 + rng() % 25;
        const std::vector<V2> points = random2(rng, n, range);
        ASSERT_EQ(hull(points), bruteForceVertices(points)) << "seed " << seed << " n " << n << " range " << range;
    }
}

TEST(ConvexHull2, MatchesBruteForceFarFromTheOrigin)
{
    // Large offsets and scales: the hull must not depend on rounding of constructed quantities.
    for (unsigned seed = 0; seed < 200; ++seed)
    {
        std::mt19937_64 rng(1000 + seed);
        const double offset = (seed % 2 == 0) ? 1 << 24 : -(1 << 20);
        const double scale = (seed % 3 == 0) ? 1 : 64;
        const std::vector<V2> points = random2(rng, 1 + rng() % 25, kRanges[seed % 4], offset, scale);
        ASSERT_EQ(hull(points), bruteForceVertices(points)) << "seed " << seed;
    }
}

TEST(ConvexHull3, EmptySingleAndIdentical)
{
    EXPECT_TRUE(hull(std::vector<V3>{}).empty());
    EXPECT_THAT(hull(std::vector<V3>{V3(1, 2, 3)}), testing::ElementsAre(0u));
    EXPECT_THAT(hull(std::vector<V3>(5, V3(-1, 0, 2))), testing::ElementsAre(0u));
    EXPECT_THAT(hull(std::vector<V3>{V3(0, 0, 0), V3(0, 0, 1), V3(0, 0, 0)}), testing::ElementsAre(0u, 1u));

    const HullMesh empty = mesh({});
    EXPECT_TRUE(empty.vertices.empty());
    EXPECT_TRUE(empty.triangles.empty());
    const HullMesh single = mesh(std::vector<V3>(3, V3(4, 5, 6)));
    EXPECT_THAT(single.vertices, testing::ElementsAre(V3(4, 5, 6)));
    EXPECT_TRUE(single.triangles.empty());
}

TEST(ConvexHull3, CollinearGivesTheEndPoints)
{
    const std::vector<V3> points{V3(2, 3, 4), V3(0, 1, 2), V3(-2, -1, 0), V3(4, 5, 6), V3(1, 2, 3), V3(4, 5, 6)};
    EXPECT_THAT(hull(points), testing::ElementsAre(2u, 3u));
    const HullMesh m = mesh(points);
    EXPECT_THAT(m.vertices, testing::ElementsAre(points[2], points[3]));
    EXPECT_TRUE(m.triangles.empty());
    const std::vector<V3> alongZ{V3(1, 1, 5), V3(1, 1, -5), V3(1, 1, 0), V3(1, 1, 6)};
    EXPECT_THAT(hull(alongZ), testing::ElementsAre(1u, 3u));
}

TEST(ConvexHull3, CoplanarGivesThePolygonCorners)
{
    // A 3 x 3 grid on a tilted plane: 4 corners, edge midpoints and centre, and a repeated corner.
    std::vector<V3> tilted;
    for (int s = 0; s <= 2; ++s)
        for (int t = 0; t <= 2; ++t)
            tilted.push_back(V3(1, 2, 3) + s * V3(1, 1, 0) + t * V3(0, 1, 1));
    tilted.push_back(tilted[8]);
    EXPECT_THAT(hull(tilted), testing::ElementsAre(0u, 2u, 6u, 8u));
    checkMesh(tilted, mesh(tilted), {0, 2, 6, 8}, false);

    // Planes containing a coordinate axis direction: the projection must not drop that plane's
    // only varying pair of coordinates.
    const std::vector<V3> xConst{V3(5, 0, 0), V3(5, 2, 0), V3(5, 0, 2), V3(5, 2, 2), V3(5, 1, 1), V3(5, 1, 0)};
    EXPECT_THAT(hull(xConst), testing::ElementsAre(0u, 1u, 2u, 3u));
    const std::vector<V3> diagonal{V3(0, 0, 0), V3(1, 1, 0), V3(0, 0, 1), V3(1, 1, 1), V3(2, 2, 2), V3(2, 2, 0)};
    EXPECT_THAT(hull(diagonal), testing::ElementsAre(0u, 2u, 4u, 5u));

    // Three points in general position.
    const std::vector<V3> triangle{V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0)};
    EXPECT_THAT(hull(triangle), testing::ElementsAre(0u, 1u, 2u));
    checkMesh(triangle, mesh(triangle), {0, 1, 2}, false);
}

TEST(ConvexHull3, CubeWithInteriorFaceAndEdgePoints)
{
    // The 27 points of a 3 x 3 x 3 grid: only the 8 corners are vertices, although the faces and
    // edges hold points that a triangulation could use.
    std::vector<V3> points;
    std::vector<std::size_t> corners;
    for (int x = 0; x <= 2; ++x)
        for (int y = 0; y <= 2; ++y)
            for (int z = 0; z <= 2; ++z)
            {
                if (x != 1 && y != 1 && z != 1)
                    corners.push_back(points.size());
                points.emplace_back(x, y, z);
            }
    // Repeats of a corner and of the centre at the end.
    points.push_back(points[0]);
    points.push_back(V3(1, 1, 1));
    EXPECT_EQ(hull(points), corners);
    const HullMesh m = mesh(points);
    checkMesh(points, m, corners, true);
    EXPECT_EQ(m.triangles.size(), 12u);

    // Face centres listed before the corners, so they reach the hull algorithm first.
    std::vector<V3> reversed(points.rbegin(), points.rend());
    EXPECT_EQ(hull(reversed), bruteForceVertices(reversed));
    checkMesh(reversed, mesh(reversed), bruteForceVertices(reversed), true);
}

TEST(ConvexHull3, NearlyCoplanarPointsAreAllVertices)
{
    // Five points of a sampled cuboid face, within 1e-17 of one plane but in convex position
    // (checked in exact rational arithmetic: none lies in the tetrahedron of the other four).
    // CGAL's triangle-soup convex_hull_3 returns four of them.
    const std::vector<V3> points{V3(8.1889266589518162, 5.6989779403801801, 1.0120362317584162),
                                 V3(8.1011363355986497, 5.7102728855871021, 1.0113679109467859),
                                 V3(8.1755044895366211, 5.7007048125719226, 1.1233073303745218),
                                 V3(8.1377079837425672, 5.7055676430713564, 1.1407549314228398),
                                 V3(8.0500846033451712, 5.7168411096976541, 1.1346179195252373)};
    EXPECT_THAT(hull(points), testing::ElementsAre(0u, 1u, 2u, 3u, 4u));
    const HullMesh m = mesh(points);
    EXPECT_EQ(m.vertices.size(), 5u);
    EXPECT_EQ(m.triangles.size(), 6u);
}

TEST(ConvexHull3, NonFiniteThrowsNamingTheIndex)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<V3> points{V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1), V3(0, 0, nan)};
    EXPECT_THAT([&] { hull(points); }, testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("point 4")));
    EXPECT_THAT([&] { mesh(points); }, testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("point 4")));
    points[4] = V3(std::numeric_limits<double>::infinity(), 0, 0);
    EXPECT_THROW(hull(points), InvalidArgument);
}

TEST(ConvexHull3, MatchesBruteForceOnRandomIntegerClouds)
{
    int solid = 0;
    for (unsigned seed = 0; seed < 400; ++seed)
    {
        std::mt19937_64 rng(seed);
        const int range = kRanges[seed % std::size(kRanges)];
        const std::size_t n = 1 + rng() % 14;
        const std::vector<V3> points = random3(rng, n, range);
        const std::vector<std::size_t> expected = bruteForceVertices(points);
        ASSERT_EQ(hull(points), expected) << "seed " << seed << " n " << n << " range " << range;
        const bool full = spans3d(points);
        solid += full;
        SCOPED_TRACE("seed " + std::to_string(seed));
        checkMesh(points, mesh(points), expected, full);
        if (HasFatalFailure())
            return;
    }
    // Most clouds span 3D; the rest exercise the degenerate paths.
    EXPECT_GT(solid, 250);
}

TEST(ConvexHull3, MatchesBruteForceWhenMostPointsAreVertices)
{
    // Lattice points on a thin spherical shell, some repeated and some inside: nearly every point
    // is added to the hull, so faces are removed and glued again many times per cloud.
    for (unsigned seed = 0; seed < 40; ++seed)
    {
        std::mt19937_64 rng(7000 + seed);
        const int radius = 6 + static_cast<int>(seed % 5) * 3;
        std::uniform_int_distribution<int> u(-radius, radius);
        std::vector<V3> points;
        const std::size_t n = 16 + rng() % 13;
        while (points.size() < n)
        {
            const V3 p(u(rng), u(rng), u(rng));
            const double r2 = p.squaredNorm();
            if (r2 < (radius - 2) * (radius - 2) && rng() % 8 == 0)
                points.push_back(p);  // inside
            else if (r2 <= radius * radius && r2 >= (radius - 1) * (radius - 1))
                points.push_back(p);
            if (points.size() > 2 && rng() % 10 == 0)
                points.push_back(points[rng() % points.size()]);
        }
        const std::vector<std::size_t> expected = bruteForceVertices(points);
        ASSERT_EQ(hull(points), expected) << "seed " << seed;
        SCOPED_TRACE("seed " + std::to_string(seed));
        checkMesh(points, mesh(points), expected, spans3d(points));
        if (HasFatalFailure())
            return;
    }
}

TEST(ConvexHull3, LargeShellMeshIsClosedAndOutward)
{
    // 5000 lattice points on a shell of radius 400: thousands of vertices, every face checked
    // against every point.
    const std::vector<V3> points = latticeShell(43, 5000, 400, 399);
    const std::vector<std::size_t> vertices = hull(points);
    ASSERT_GT(vertices.size(), 1000u);
    checkMesh(points, mesh(points), vertices, true);
}

TEST(ConvexHull3, MatchesBruteForceOnFlatClouds)
{
    // Coplanar and collinear clouds in general directions, including planes that are parallel to
    // a coordinate axis and ones through awkward integer directions.
    const V3 directions[] = {V3(1, 0, 0),  V3(0, 1, 0),  V3(0, 0, 1),  V3(1, 1, 0), V3(1, 2, 3),
                             V3(-2, 1, 1), V3(3, -1, 2), V3(0, 1, -1), V3(5, 7, -3)};
    const std::size_t count = std::size(directions);
    for (unsigned seed = 0; seed < 300; ++seed)
    {
        std::mt19937_64 rng(5000 + seed);
        const V3 base(static_cast<double>(rng() % 21) - 10, static_cast<double>(rng() % 21) - 10,
                      static_cast<double>(rng() % 21) - 10);
        const V3 &u = directions[rng() % count];
        V3 w = directions[rng() % count];
        if (seed % 5 == 0)
            w = V3::Zero();
        const std::size_t n = 1 + rng() % 14;
        const std::vector<V3> points = randomFlat(rng, n, kRanges[seed % 4], base, u, w);
        const std::vector<std::size_t> expected = bruteForceVertices(points);
        ASSERT_EQ(hull(points), expected) << "seed " << seed;
        checkMesh(points, mesh(points), expected, false);
    }
}

TEST(ConvexHull3, MatchesBruteForceFarFromTheOrigin)
{
    for (unsigned seed = 0; seed < 150; ++seed)
    {
        std::mt19937_64 rng(9000 + seed);
        const double offset = (seed % 2 == 0) ? 1 << 24 : -(1 << 20);
        const double scale = (seed % 3 == 0) ? 1 : 64;
        const std::vector<V3> points = random3(rng, 1 + rng() % 14, kRanges[seed % 4], offset, scale);
        const std::vector<std::size_t> expected = bruteForceVertices(points);
        ASSERT_EQ(hull(points), expected) << "seed " << seed;
        checkMesh(points, mesh(points), expected, spans3d(points));
    }
}

TEST(ConvexHull3, MatchesBruteForceAtFractionalScanCoordinates)
{
    // Integer clouds, solid and flat, mapped by p -> offset + s p exactly (every result fits a
    // double), s = m 2^-k with m near 2^27 and k = 30, 35, 40 (steps of 1/8 m down to 0.1 mm).
    // The map keeps the hull's vertices, so the brute force on the integer cloud is the
    // reference. The differences carry about 40 significant bits and their products round, so
    // neither the filter nor interval arithmetic settles the degenerate tests: the integers do.
    const V3 directions[] = {V3(1, 0, 0), V3(0, 0, 1), V3(1, 2, 3), V3(-2, 1, 1), V3(5, 7, -3)};
    const double offsets[] = {0.0, 3.25, 17.0, -1234.5};
    int flat = 0;
    for (unsigned seed = 0; seed < 300; ++seed)
    {
        std::mt19937_64 rng(20000 + seed);
        const std::size_t n = 1 + rng() % 24;
        const int range = kRanges[seed % 4];
        std::vector<V3> points;
        if (seed % 2 == 0)
            points = random3(rng, n, range);
        else
        {
            const V3 &u = directions[rng() % std::size(directions)];
            const V3 &w = directions[rng() % std::size(directions)];
            points = randomFlat(rng, n, range, V3::Zero(), u, w);
            ++flat;
        }
        const std::vector<std::size_t> expected = bruteForceVertices(points);
        const double step = std::ldexp(static_cast<double>((1 << 27) + 29), -30 - static_cast<int>(seed % 3) * 5);
        const double offset = offsets[seed % std::size(offsets)];
        std::vector<V3> scan;
        for (const V3 &p : points)
            scan.push_back(V3::Constant(offset) + p * step);
        for (std::size_t i = 0; i < points.size(); ++i)
            ASSERT_EQ((scan[i] - V3::Constant(offset)) / step, points[i]) << "the map must be exact";
        ASSERT_EQ(hull(scan), expected) << "seed " << seed << " n " << n << " step " << step << " offset " << offset;
        // The mesh, mapped back (exactly) onto the integer cloud for the exact checks.
        HullMesh back = mesh(scan);
        for (V3 &v : back.vertices)
            v = (v - V3::Constant(offset)) / step;
        checkMesh(points, back, expected, spans3d(points));
        if (HasFatalFailure())
            return;
    }
    EXPECT_GT(flat, 100);
}

TEST(ConvexHull3, LargeBallMeshContainsEveryPoint)
{
    // 100k lattice points in a ball of radius 1000: exact coordinates, many coplanar hull facets
    // and lattice points on them.
    const std::vector<V3> points = latticeShell(42, 100000, 1000, 0);
    const std::vector<std::size_t> vertices = hull(points);
    const HullMesh m = mesh(points);
    ASSERT_GT(vertices.size(), 20u);
    checkMesh(points, m, vertices, true);

    // Independent spot checks of extremality. The squared norm is strictly convex, so every point
    // of maximal norm is a vertex; so are the lexicographic extremes.
    const std::set<std::size_t> vertexSet(vertices.begin(), vertices.end());
    double maxNorm = 0;
    for (const V3 &p : points)
        maxNorm = std::max(maxNorm, p.squaredNorm());
    std::set<std::tuple<double, double, double>> seen;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        if (points[i].squaredNorm() == maxNorm && seen.insert({points[i].x(), points[i].y(), points[i].z()}).second)
        {
            EXPECT_TRUE(vertexSet.count(i)) << "farthest point " << i << " is not a vertex";
        }
    }
    const auto lexLess = [](const V3 &a, const V3 &b) {
        return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
    };
    // min_element and max_element both return the first of equal elements, the index kept.
    const auto lo = std::min_element(points.begin(), points.end(), lexLess);
    const auto hi = std::max_element(points.begin(), points.end(), lexLess);
    EXPECT_TRUE(vertexSet.count(static_cast<std::size_t>(lo - points.begin())));
    EXPECT_TRUE(vertexSet.count(static_cast<std::size_t>(hi - points.begin())));
}

TEST(ConvexHull3, MatchesCgalExactExtremePointsOnRealScanLeaves)
{
    // Every depth-7 leaf of two real scans against CGAL's extreme_points_3 in exact
    // constructions, a hull built independently of ours: room_scan1 (float coordinates, every
    // point twice, depth-quantized planes) and geb079 (an OctoMap's voxel centres: lattice
    // points, so coplanar and collinear sets everywhere).
    using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
    for (const char *file : {"pointclouds/room_scan1.pcd", "pointclouds/geb079.bt"})
    {
        const AdaptiveTree<3> tree(readPointCloud(test::dataPath(file)), TreeResolution::depth(7));
        std::size_t leaves = 0, solid = 0;
        tree.forEachLeaf([&](AdaptiveTree<3>::NodeIndex leaf) {
            const auto points = tree.leafPoints(leaf);
            std::vector<Exact::Point_3> exact;
            for (const V3 &p : points)
                exact.emplace_back(p.x(), p.y(), p.z());
            std::vector<Exact::Point_3> extreme;
            CGAL::extreme_points_3(exact, std::back_inserter(extreme));
            // Positions of the first copies of the extreme points, as ours are given.
            std::vector<std::size_t> expected;
            for (const Exact::Point_3 &e : extreme)
                expected.push_back(static_cast<std::size_t>(std::find(exact.begin(), exact.end(), e) - exact.begin()));
            std::sort(expected.begin(), expected.end());
            expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
            ASSERT_EQ(convexHullVertices(points), expected) << file << " leaf " << leaf << " of " << points.size() << " points";
            ++leaves;
            solid += expected.size() >= 4 ? 1 : 0;
        });
        EXPECT_GT(leaves, 4000u) << file;
        EXPECT_GT(solid, 1000u) << file;
    }
}
