// Hull downsampling (Algorithm 3) against an independent brute force of its definition, and the
// properties the method promises on whole trees: kept points are input points, NodeBoundary and
// occupancy at the leaf size do not change, and the output does not depend on the thread count.
// The brute force works in exact integer arithmetic on small-integer coordinates: the interior of
// conv(E) is "in a closed simplex of E and on no facet of it", and hull vertices come from
// Carathéodory (geometry/exact_hull_reference.h), while the library uses supporting halfspaces and
// CGAL's hulls.

#include "aoctomap/downsampling/hull_downsampling.h"

#include "aoctomap/error.h"
#include "aoctomap/grid/grid_mapping.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/shapes_scene.h"

#include "geometry/exact_hull_reference.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

using namespace aoctomap;
using namespace aoctomap::test::exact;

namespace
{
    template <int D>
    using Vec = Eigen::Matrix<double, D, 1>;

    /// The axis-extremal points of step 1 (first on ties), as distinct exact points.
    template <int D>
    std::vector<Vec<D>> extremalPoints(const std::vector<Vec<D>> &points)
    {
        std::vector<Vec<D>> e;
        for (int axis = 0; axis < D; ++axis)
        {
            std::size_t low = 0, high = 0;
            for (std::size_t i = 1; i < points.size(); ++i)
            {
                if (points[i][axis] < points[low][axis])
                    low = i;
                if (points[i][axis] > points[high][axis])
                    high = i;
            }
            for (std::size_t k : {low, high})
                if (std::find(e.begin(), e.end(), points[k]) == e.end())
                    e.push_back(points[k]);
        }
        return e;
    }

    /// Interior of conv(e) by definition: inside a closed simplex of e, and on no supporting
    /// segment (2D) or triangle (3D), with a full-dimensional hull.
    bool inInterior(const V2 &q, const std::vector<V2> &e)
    {
        std::vector<I2> p;
        for (const V2 &v : e)
            p.push_back(exact(v));
        const I2 x = exact(q);
        const std::size_t n = p.size();
        bool solid = false, inside = false;
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a; b < n; ++b)
                for (std::size_t c = b; c < n; ++c)
                {
                    solid |= cross(p[b] - p[a], p[c] - p[a]) != 0;
                    inside |= inTriangle(x, p[a], p[b], p[c]);
                }
        if (!solid || !inside)
            return false;
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a + 1; b < n; ++b)
            {
                int lo = 0, hi = 0;
                for (const I2 &v : p)
                {
                    const int s = sign(cross(p[b] - p[a], v - p[a]));
                    lo = std::min(lo, s);
                    hi = std::max(hi, s);
                }
                if ((lo == 0 || hi == 0) && inSegment(x, p[a], p[b]))
                    return false;
            }
        return true;
    }

    bool inInterior(const V3 &q, const std::vector<V3> &e)
    {
        if (!spans3d(e))
            return false;
        std::vector<I3> p;
        for (const V3 &v : e)
            p.push_back(exact(v));
        const I3 x = exact(q);
        const std::size_t n = p.size();
        bool inside = false;
        for (std::size_t a = 0; a < n && !inside; ++a)
            for (std::size_t b = a; b < n && !inside; ++b)
                for (std::size_t c = b; c < n && !inside; ++c)
                    for (std::size_t d = c; d < n && !inside; ++d)
                        inside = inTetrahedron(x, p[a], p[b], p[c], p[d]);
        if (!inside)
            return false;
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a + 1; b < n; ++b)
                for (std::size_t c = b + 1; c < n; ++c)
                {
                    if (isZero(cross(p[b] - p[a], p[c] - p[a])))
                        continue;
                    int lo = 0, hi = 0;
                    for (const I3 &v : p)
                    {
                        const int s = orientation(p[a], p[b], p[c], v);
                        lo = std::min(lo, s);
                        hi = std::max(hi, s);
                    }
                    if ((lo == 0 || hi == 0) && inTriangle(x, p[a], p[b], p[c]))
                        return false;
                }
        return true;
    }

    /// Algorithm 3 on one leaf, by definition.
    template <int D>
    std::vector<std::size_t> bruteForceLeaf(const std::vector<Vec<D>> &points, const Vec<D> &centre)
    {
        if (points.empty())
            return {};
        const std::vector<Vec<D>> e = extremalPoints<D>(points);
        std::map<int, std::vector<std::size_t>> groups;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            if (inInterior(points[i], e))
                continue;
            int group = 0;
            for (int axis = 0; axis < D; ++axis)
                group |= (points[i][axis] >= centre[axis]) << axis;
            groups[group].push_back(i);
        }
        std::vector<std::size_t> kept;
        for (const auto &[group, members] : groups)
        {
            std::vector<Vec<D>> groupPoints;
            for (std::size_t i : members)
                groupPoints.push_back(points[i]);
            for (std::size_t v : bruteForceVertices(groupPoints))
                kept.push_back(members[v]);
        }
        std::sort(kept.begin(), kept.end());
        return kept;
    }

    template <int D>
    std::vector<Vec<D>> randomIntegerPoints(std::mt19937_64 &rng, std::size_t n, int range, bool flat)
    {
        std::uniform_int_distribution<int> u(-range, range);
        std::vector<Vec<D>> points;
        for (std::size_t i = 0; i < n; ++i)
        {
            Vec<D> p;
            for (int axis = 0; axis < D; ++axis)
                p[axis] = u(rng);
            if (flat)
                p[D - 1] = D == 3 ? p[0] - p[1] : 2 * p[0];  // a plane (3D) or a line (2D)
            points.push_back(p);
        }
        return points;
    }

    template <int D>
    void checkLeafRuleAgainstBruteForce()
    {
        std::mt19937_64 rng(7 + D);
        int cases = 0;
        for (int range : {1, 2, 3, 5, 10, 1000})
            for (int trial = 0; trial < (D == 2 ? 80 : 40); ++trial)
            {
                const std::size_t n = 1 + trial % (D == 2 ? 24 : 14);
                const bool flat = trial % 5 == 4;
                const std::vector<Vec<D>> points = randomIntegerPoints<D>(rng, n, range, flat);
                std::uniform_int_distribution<int> c(-range, range);
                Vec<D> centre;
                for (int axis = 0; axis < D; ++axis)
                    centre[axis] = c(rng);
                const std::vector<std::size_t> expected = bruteForceLeaf<D>(points, centre);
                ASSERT_EQ(leafHullPoints<D>(Span<const Vec<D>>(points), centre), expected)
                    << "range " << range << " trial " << trial << " n " << n;
                ASSERT_FALSE(expected.empty());
                ++cases;
            }
        EXPECT_GT(cases, 200);
    }

    PointCloud randomCloud(std::mt19937_64 &rng, std::size_t n, double extent)
    {
        std::uniform_real_distribution<double> u(0, extent);
        PointCloud cloud;
        for (std::size_t i = 0; i < n; ++i)
            cloud.points.emplace_back(u(rng), u(rng), u(rng) * 0.5);
        return cloud;
    }

    /// Properties on a whole tree: kept are distinct input indices grouped by leaf in forEachLeaf
    /// order, ascending within a leaf, the leaf's NodeBoundary is the box of its kept points, each
    /// leaf's kept set is leafHullPoints of its points, and occupancy at the leaf size is unchanged.
    template <int D>
    void checkTreeProperties(const PointCloud &cloud, const TreeResolution &resolution)
    {
        const AdaptiveTree<D> tree(cloud, resolution);
        const HullDownsampleResult result = hullDownsample(tree);
        ASSERT_FALSE(result.kept.empty());
        ASSERT_LE(result.kept.size(), cloud.size());

        std::size_t next = 0;
        PointCloud keptCloud;
        tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
            const auto points = tree.leafPoints(leaf);
            const auto inputs = tree.leafInputIndices(leaf);
            std::vector<std::uint32_t> expected;
            for (std::size_t position : leafHullPoints<D>(points, tree.splitBoundary(leaf).center()))
                expected.push_back(inputs[position]);
            std::sort(expected.begin(), expected.end());
            ASSERT_LE(next + expected.size(), result.kept.size());
            const std::vector<std::uint32_t> got(result.kept.begin() + static_cast<std::ptrdiff_t>(next),
                                                 result.kept.begin() + static_cast<std::ptrdiff_t>(next + expected.size()));
            ASSERT_EQ(got, expected) << "leaf " << leaf;
            next += expected.size();

            Eigen::AlignedBox<double, D> box;
            for (std::uint32_t index : got)
            {
                box.extend(cloud.points[index].template head<D>());
                keptCloud.points.push_back(cloud.points[index]);
            }
            EXPECT_TRUE(box.min() == tree.node(leaf).nodeBoundary.min() && box.max() == tree.node(leaf).nodeBoundary.max())
                << "leaf " << leaf << " lost a bound of its NodeBoundary";
        });
        EXPECT_EQ(next, result.kept.size());
        std::set<std::uint32_t> distinct(result.kept.begin(), result.kept.end());
        EXPECT_EQ(distinct.size(), result.kept.size());

        // Occupancy at the leaf size: the downsampled cloud in a tree over the same domain.
        const AdaptiveTree<D> keptTree(keptCloud, TreeResolution::depth(tree.depth()), tree.domain());
        OccupancyGrid<D> before = emptyGridOver<D>(tree.domain(), tree.leafSize());
        OccupancyGrid<D> after = before;
        mapFixed(tree, 0.0, before);
        mapFixed(keptTree, 0.0, after);
        EXPECT_TRUE(before == after);
        EXPECT_EQ(keptTree.leafCount(), tree.leafCount());
    }
}  // namespace

TEST(LeafHullPoints, MatchesBruteForce2D)
{
    checkLeafRuleAgainstBruteForce<2>();
}
TEST(LeafHullPoints, MatchesBruteForce3D)
{
    checkLeafRuleAgainstBruteForce<3>();
}

TEST(LeafHullPoints, DegenerateLeavesKeepTheirExtremalPoints)
{
    const V3 centre(0.5, 0.5, 0.5);
    const std::vector<V3> one{V3(0.2, 0.3, 0.4)};
    EXPECT_THAT(leafHullPoints<3>(one, centre), testing::ElementsAre(0u));
    const std::vector<V3> same(7, V3(0.1, 0.1, 0.1));
    EXPECT_THAT(leafHullPoints<3>(same, centre), testing::ElementsAre(0u));
    // -0 and 0 are equal coordinates with other bits: still one point, the first.
    const std::vector<V3> signedZeros{V3(0.0, -0.0, 0.2), V3(-0.0, 0.0, 0.2), V3(0.0, 0.0, 0.2), V3(-0.0, -0.0, 0.2)};
    EXPECT_THAT(leafHullPoints<3>(signedZeros, centre), testing::ElementsAre(0u));
    // Collinear points on one side of the centre: the two ends.
    std::vector<V3> line;
    for (int i = 0; i < 9; ++i)
        line.emplace_back(0.1 + 0.04 * i, 0.2, 0.3);
    EXPECT_THAT(leafHullPoints<3>(line, centre), testing::ElementsAre(0u, 8u));
    // A flat grid of points inside one octant: the interior of conv(E) is empty, and the group's
    // hull is the square's four corners.
    std::vector<V3> square;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            square.emplace_back(0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.3);
    EXPECT_THAT(leafHullPoints<3>(square, V3(0.9, 0.9, 0.9)), testing::ElementsAre(0u, 4u, 20u, 24u));
    const std::vector<V3> bad{V3(0, 0, 0), V3(std::nan(""), 0, 0)};
    EXPECT_THROW(leafHullPoints<3>(bad, centre), InvalidArgument);
}

TEST(HullDownsample, TreePropertiesOnRandomClouds)
{
    std::mt19937_64 rng(11);
    const PointCloud cloud = randomCloud(rng, 20000, 10);
    checkTreeProperties<3>(cloud, TreeResolution::depth(4));
    checkTreeProperties<2>(cloud, TreeResolution::depth(5));
    // Many identical and one-point leaves.
    PointCloud clumps;
    for (int i = 0; i < 3000; ++i)
        clumps.points.push_back(Point3(i % 17, (i * 7) % 13, 0.25 * (i % 3)));
    checkTreeProperties<3>(clumps, TreeResolution::depth(6));
    checkTreeProperties<2>(clumps, TreeResolution::depth(6));
}

TEST(HullDownsample, TreePropertiesOnTheShapesSceneAndARealScan)
{
    ShapesSceneOptions options;
    options.spacing = 0.1;
    checkTreeProperties<3>(generateShapesScene(options), TreeResolution::depth(7));
    const PointCloud scan = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    checkTreeProperties<3>(scan, TreeResolution::depth(7));
}

TEST(HullDownsample, SameOutputForAnyThreadCount)
{
    std::mt19937_64 rng(5);
    const PointCloud cloud = randomCloud(rng, 60000, 20);
    const AdaptiveTree<3> tree(cloud, TreeResolution::depth(5));
    HullDownsampleOptions one, two, all;
    one.threads = 1;
    two.threads = 2;
    one.meshes = two.meshes = all.meshes = true;
    const HullDownsampleResult a = hullDownsample(tree, one);
    const HullDownsampleResult b = hullDownsample(tree, two);
    const HullDownsampleResult c = hullDownsample(tree, all);
    EXPECT_EQ(a.kept, b.kept);
    EXPECT_EQ(a.kept, c.kept);
    EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}

TEST(HullDownsample, MeshesAreHullsOfKeptPoints)
{
    std::mt19937_64 rng(3);
    const PointCloud cloud = randomCloud(rng, 5000, 4);
    const AdaptiveTree<3> tree(cloud, TreeResolution::depth(2));
    HullDownsampleOptions options;
    options.meshes = true;
    const HullDownsampleResult result = hullDownsample(tree, options);
    ASSERT_FALSE(result.mesh.triangles.empty());
    std::set<std::tuple<double, double, double>> kept;
    for (std::uint32_t index : result.kept)
        kept.insert({cloud.points[index].x(), cloud.points[index].y(), cloud.points[index].z()});
    for (const Eigen::Vector3d &v : result.mesh.vertices)
        EXPECT_TRUE(kept.count({v.x(), v.y(), v.z()})) << "mesh vertex is not a kept point";
    const int n = static_cast<int>(result.mesh.vertices.size());
    for (const auto &t : result.mesh.triangles)
        for (int k : t)
            ASSERT_TRUE(k >= 0 && k < n);

    // A flat wall: each leaf adds its polygon as a fan, with the wall's corners among the vertices.
    PointCloud wall;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 20; ++j)
            wall.points.emplace_back(0.1 * i, 1.5, 0.1 * j);
    const AdaptiveTree<3> wallTree(wall, TreeResolution::depth(2));
    const HullDownsampleResult flat = hullDownsample(wallTree, options);
    ASSERT_FALSE(flat.mesh.triangles.empty());
    for (const Eigen::Vector3d &v : flat.mesh.vertices)
        EXPECT_EQ(v.y(), 1.5);
    double area = 0;
    for (const auto &t : flat.mesh.triangles)
    {
        const Eigen::Vector3d &a = flat.mesh.vertices[t[0]], &b = flat.mesh.vertices[t[1]], &c = flat.mesh.vertices[t[2]];
        const double twice = (b - a).cross(c - a).norm();
        EXPECT_GT(twice, 0) << "degenerate fan triangle";
        area += twice / 2;
    }
    // The fans tile the wall up to the gaps between the leaves' patches, never more than it.
    EXPECT_LE(area, 4.0 * 2.0 + 1e-9);
    EXPECT_GT(area, 0.5 * 4.0 * 2.0);
}

TEST(HullDownsample, BadOptionsThrow)
{
    std::mt19937_64 rng(1);
    const PointCloud cloud = randomCloud(rng, 100, 1);
    const AdaptiveTree<3> tree(cloud, TreeResolution::depth(2));
    HullDownsampleOptions options;
    options.threads = -1;
    EXPECT_THROW(hullDownsample(tree, options), InvalidArgument);
    const AdaptiveTree<2> flat(cloud, TreeResolution::depth(2));
    HullDownsampleOptions meshes;
    meshes.meshes = true;
    EXPECT_THROW(hullDownsample(flat, meshes), InvalidArgument);
    EXPECT_TRUE(hullDownsample(AdaptiveTree<3>()).kept.empty());
}
