// updateWithScan against brute force: the free-space rule over every (map point, ray) pair on
// random maps and on room_scan1 scanned by a 32-ring sensor, the spacing rule for hits, the hull
// compaction of full leaves, and bad settings.

#include "aoctomap/online/scan_update.h"

#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/range_sensor.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace aoctomap;

namespace
{
    struct Rule
    {
        double rayRadius, tanAngle, margin, grazingAngle;
    };

    /// The header's rule for one point and one ray, written out independently: the foot of the
    /// perpendicular from p on the ray's line, and the distance to it.
    template <int D>
    bool clearsBrute(const Eigen::Matrix<double, D, 1> &o, const Eigen::Matrix<double, D, 1> &h,
                     const Eigen::Matrix<double, D, 1> &p, const Rule &rule)
    {
        const Eigen::Matrix<double, D, 1> ray = h - o;
        const double length = ray.norm();
        if (length == 0)
            return false;
        const Eigen::Matrix<double, D, 1> u = ray / length;
        const double t = (p - o).dot(u);
        const double freeEnd = length - rule.margin - (rule.rayRadius + length * rule.tanAngle) / std::tan(rule.grazingAngle);
        if (t < 0 || t > freeEnd)
            return false;
        const double w = rule.rayRadius + t * rule.tanAngle;
        return (p - (o + t * u)).norm() <= w;
    }

    /// The map's input indices still held.
    template <int D>
    std::set<std::uint32_t> heldInputs(const AdaptiveTree<D> &tree)
    {
        std::set<std::uint32_t> held;
        tree.forEachLeaf([&](auto leaf) {
            for (const std::uint32_t i : tree.leafInputIndices(leaf))
                held.insert(i);
        });
        return held;
    }

    /// Random map and scan; hits land beyond random map points (so rays pass through the map),
    /// short of others, and in empty space. Checks which map points went against brute force.
    /// With `withMisses`, as many misses again, through map points too: they clear as rays and
    /// add nothing.
    template <int D>
    void randomScansClearAsTheRuleSays(unsigned seed, double rayAngle, bool withMisses = false)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, 10);
        PointCloud map;
        for (int i = 0; i < 4000; ++i)
        {
            Point3 p(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
            map.points.push_back(p);
        }
        const Eigen::AlignedBox<double, D> domain(Vector::Zero(), Vector::Constant(10));
        AdaptiveTree<D> tree(map, TreeResolution::depth(D == 2 ? 6 : 4), domain);
        Point3 origin(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
        PointCloud scan;
        for (int i = 0; i < (D == 2 ? 400 : 1500); ++i)
        {
            const Point3 &through = map.points[rng() % map.size()];
            const double stretch = std::uniform_real_distribution<double>(0.3, 1.6)(rng);
            scan.points.push_back(origin + stretch * (through - origin));
        }
        PointCloud misses;
        for (int i = 0; withMisses && i < (D == 2 ? 400 : 1500); ++i)
        {
            const Point3 &through = map.points[rng() % map.size()];
            misses.points.push_back(origin + std::uniform_real_distribution<double>(1.1, 2.0)(rng) * (through - origin));
        }
        ScanUpdateOptions options;
        options.rayRadius = 0.08;
        options.rayAngle = rayAngle;
        options.margin = 0.2;
        options.grazingAngle = seed % 2 ? 0.3 : 1.0;
        options.minSpacing = 0;
        options.leafBudget = 0;
        const Rule rule{0.08, std::tan(rayAngle), 0.2, options.grazingAngle};
        std::set<std::uint32_t> expectedHeld;
        for (std::uint32_t i = 0; i < map.size(); ++i)
        {
            bool cleared = false;
            for (const PointCloud *rays : {&scan, &misses})
                for (const Point3 &h : rays->points)
                    cleared = cleared || clearsBrute<D>(origin.head<D>(), h.head<D>(), map.points[i].head<D>(), rule);
            if (!cleared)
                expectedHeld.insert(i);
        }
        // Hits inside the domain go in, numbered after the map's points in scan order.
        auto next = static_cast<std::uint32_t>(map.size());
        for (const Point3 &h : scan.points)
            if (domain.contains(Vector(h.head<D>())))
                expectedHeld.insert(next++);
        ASSERT_GT(map.size() + scan.size() - expectedHeld.size(), 50u) << "the scan must clear something to test";
        const ScanUpdateResult result =
            withMisses ? updateWithScan(tree, scan, origin, options, misses) : updateWithScan(tree, scan, origin, options);
        const std::set<std::uint32_t> held = heldInputs(tree);
        for (const std::uint32_t i : expectedHeld)
            EXPECT_TRUE(held.count(i)) << "point " << i << " was cleared; the rule keeps it";
        for (const std::uint32_t i : held)
            EXPECT_TRUE(expectedHeld.count(i)) << "point " << i << " was kept; the rule clears it";
        std::size_t clearedExpected = 0;
        for (std::uint32_t i = 0; i < map.size(); ++i)
            clearedExpected += expectedHeld.count(i) ? 0 : 1;
        EXPECT_EQ(result.cleared, clearedExpected);
        EXPECT_EQ(result.inserted + result.outsideDomain, scan.size());
        EXPECT_EQ(tree.pointCount(), expectedHeld.size());
    }
}  // namespace

TEST(ScanUpdate, RandomScansClearAsTheRuleSays2D)
{
    for (unsigned seed = 0; seed < 4; ++seed)
        randomScansClearAsTheRuleSays<2>(seed, seed % 2 ? 0.01 : 0.0);
}

TEST(ScanUpdate, RandomScansClearAsTheRuleSays3D)
{
    for (unsigned seed = 0; seed < 3; ++seed)
        randomScansClearAsTheRuleSays<3>(seed, seed % 2 ? 0.01 : 0.0);
}

TEST(ScanUpdate, MissesClearAsRaysAndAddNothing)
{
    for (unsigned seed = 10; seed < 12; ++seed)
    {
        randomScansClearAsTheRuleSays<2>(seed, seed % 2 ? 0.01 : 0.0, true);
        randomScansClearAsTheRuleSays<3>(seed, seed % 2 ? 0.01 : 0.0, true);
    }
}

TEST(ScanUpdate, TheRealRoomClearsAsTheRuleSays)
{
    // room_scan1 as the map; a box of points stands in it where the scan's world has none (an
    // obstacle that moved away). The scan of the world without it, from a 32-ring sensor, must
    // clear the ghost points its rays pass and nothing the brute force keeps: checked on every
    // ghost point and on a seeded sample of 3000 room points.
    const PointCloud room = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    const Box3 bounds = room.bounds();
    const Point3 centre = (bounds.min + bounds.max) / 2;
    PointCloud map = room;
    const std::size_t ghostFirst = map.size();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.4, 0.4);
    const Point3 ghostCentre = centre + Point3(2.0, 0.5, -0.3);
    for (int i = 0; i < 2000; ++i)
        map.points.push_back(ghostCentre + Point3(u(rng), u(rng), u(rng)));
    const AdaptiveTree<3> world(room, TreeResolution::leafSize(0.1));
    AdaptiveTree<3> tree(map, TreeResolution::leafSize(0.1), world.domain());
    const RangeSensor<3> sensor(ringBeams(hdl32Elevations(), 512), {30, 0.05, 0, 1});
    const PointCloud scan = sensor.scan(world, centre, Eigen::Quaterniond::Identity());
    ASSERT_GT(scan.size(), 10000u);
    ScanUpdateOptions options;
    options.rayAngle = 0.5 * 1.33 * M_PI / 180;
    options.minSpacing = 0;
    options.leafBudget = 0;
    const Rule rule{tree.leafSize() / 2, std::tan(options.rayAngle), tree.leafSize() / 2, options.grazingAngle};
    const ScanUpdateResult result = updateWithScan(tree, scan, centre, options);
    const std::set<std::uint32_t> held = heldInputs(tree);
    std::vector<std::uint32_t> sample;
    for (std::uint32_t i = static_cast<std::uint32_t>(ghostFirst); i < map.size(); ++i)
        sample.push_back(i);
    for (int k = 0; k < 3000; ++k)
        sample.push_back(static_cast<std::uint32_t>(rng() % ghostFirst));
    std::size_t ghostsCleared = 0, roomCleared = 0;
    for (const std::uint32_t i : sample)
    {
        bool cleared = false;
        for (const Point3 &h : scan.points)
            if (clearsBrute<3>(centre, h, map.points[i], rule))
            {
                cleared = true;
                break;
            }
        ASSERT_EQ(held.count(i) == 0, cleared) << "map point " << i << (i >= ghostFirst ? " (ghost)" : " (room)");
        (i >= ghostFirst ? ghostsCleared : roomCleared) += cleared ? 1 : 0;
    }
    // The rays that passed the ghost's place cleared most of it, and the room keeps its walls.
    EXPECT_GT(ghostsCleared, 1000u);
    EXPECT_LT(roomCleared, 300u);
    EXPECT_GE(result.cleared, ghostsCleared);
}

TEST(ScanUpdate, AnyThreadCountGivesTheSameMap)
{
    // Six frames of a moving 32-ring sensor in room_scan1 (scans of over 4096 hits, so the
    // clearing and the hits' test run on the threads), on one thread and on four: the same points
    // cleared, inserted and compacted, frame after frame.
    const PointCloud room = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    const Box3 bounds = room.bounds();
    const Point3 centre = (bounds.min + bounds.max) / 2;
    const AdaptiveTree<3> world(room, TreeResolution::leafSize(0.1));
    AdaptiveTree<3> one(room, TreeResolution::leafSize(0.1), world.domain()), four = one;
    const RangeSensor<3> sensor(ringBeams(hdl32Elevations(), 512), {30, 0.05, 0.01, 1});
    ScanUpdateOptions serial, parallel;
    serial.threads = 1;
    parallel.threads = 4;
    for (int f = 0; f < 6; ++f)
    {
        const Point3 origin = centre + Point3(-2 + 0.4 * f, 0.1 * f, 0);
        const PointCloud scan = sensor.scan(world, origin, Eigen::Quaterniond::Identity(), static_cast<std::uint64_t>(f));
        ASSERT_GT(scan.size(), 4096u);
        const ScanUpdateResult a = updateWithScan(one, scan, origin, serial);
        const ScanUpdateResult b = updateWithScan(four, scan, origin, parallel);
        EXPECT_EQ(a.cleared, b.cleared) << "frame " << f;
        EXPECT_EQ(a.inserted, b.inserted) << "frame " << f;
        EXPECT_EQ(a.nearMap, b.nearMap) << "frame " << f;
        EXPECT_EQ(a.compactedPoints, b.compactedPoints) << "frame " << f;
        ASSERT_EQ(heldInputs(one), heldInputs(four)) << "frame " << f;
    }
}

namespace
{
    /// Points uniform in the cube [0, edge]^3.
    PointCloud uniformCube(std::size_t n, double edge, std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> u(0, edge);
        PointCloud cloud;
        for (std::size_t i = 0; i < n; ++i)
            cloud.points.emplace_back(u(rng), u(rng), u(rng));
        return cloud;
    }

    /// The spacing rule by brute force, in scan order: a hit in the domain is dropped when it lies
    /// within `spacing` of a point left in its leaf of `before` (cleared[input index] false) or of
    /// a hit kept before it.
    struct SpacingBrute
    {
        std::vector<Eigen::Vector3d> kept;
        std::size_t dropped = 0;
        std::size_t nearOnlyCleared = 0;  ///< kept hits within spacing of cleared points only
    };

    SpacingBrute spacingBrute(const AdaptiveTree<3> &before, const PointCloud &scan, double spacing,
                              const std::vector<bool> &cleared)
    {
        SpacingBrute out;
        for (const Point3 &h : scan.points)
        {
            if (!before.domain().contains(Eigen::Vector3d(h)))
                continue;
            bool nearLeft = false, nearCleared = false;
            const auto leaf = before.leafAt(h);
            if (leaf != AdaptiveTree<3>::kNone)
            {
                const auto points = before.leafPoints(leaf);
                const auto inputs = before.leafInputIndices(leaf);
                for (std::size_t k = 0; k < points.size(); ++k)
                    if ((points[k] - h).norm() <= spacing)
                        (cleared[inputs[k]] ? nearCleared : nearLeft) = true;
            }
            for (const auto &k : out.kept)
                nearLeft = nearLeft || (k - h).norm() <= spacing;
            if (nearLeft)
                ++out.dropped;
            else
            {
                out.kept.push_back(h);
                out.nearOnlyCleared += nearCleared ? 1 : 0;
            }
        }
        return out;
    }
}  // namespace

TEST(ScanUpdate, HitsKeepTheirSpacing)
{
    // Each hit kept lies more than minSpacing from the map points of its leaf and from the hits
    // kept before it; each one dropped lies within it of one of those.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 4);
    const PointCloud map = uniformCube(3000, 4, rng);
    PointCloud scan;
    for (int i = 0; i < 3000; ++i)
        scan.points.push_back(i % 2 ? map.points[rng() % map.size()] + Point3::Constant(0.01) : Point3(u(rng), u(rng), u(rng)));
    const AdaptiveTree<3>::Box domain(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(4));
    AdaptiveTree<3> tree(map, TreeResolution::depth(4), domain);
    const AdaptiveTree<3> before = tree;
    ScanUpdateOptions options;
    options.minSpacing = 0.06;
    options.leafBudget = 0;
    options.margin = 1e9;  // no clearing: only the spacing rule acts
    const ScanUpdateResult result = updateWithScan(tree, scan, Point3(2, 2, 2), options);
    EXPECT_EQ(result.cleared, 0u);
    const SpacingBrute expected = spacingBrute(before, scan, 0.06, std::vector<bool>(map.size(), false));
    EXPECT_EQ(result.nearMap, expected.dropped);
    EXPECT_EQ(result.inserted, expected.kept.size());
    EXPECT_GT(expected.dropped, 1400u);
    EXPECT_EQ(tree.pointCount(), map.size() + expected.kept.size());
}

TEST(ScanUpdate, HitsNearClearedPointsGoIn)
{
    // The spacing rule reads the map after the clearing: a hit next to a map point that another
    // ray clears is kept, and one next to a point that stays is dropped. Brute force: the cleared
    // points by the rule, then the spacing against the points left in the hit's leaf and the hits
    // kept before it.
    std::mt19937_64 rng(21);
    const PointCloud map = uniformCube(4000, 10, rng);
    PointCloud scan;
    const Point3 origin(5, 5, 5);
    for (int i = 0; i < 3000; ++i)
    {
        const Point3 &p = map.points[rng() % map.size()];
        // Half the hits just off a map point, half beyond one (their rays clear what they pass).
        scan.points.push_back(i % 2 ? Point3(p + Point3(0.02, -0.01, 0.01)) : Point3(origin + 1.4 * (p - origin)));
    }
    const AdaptiveTree<3>::Box domain(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(10));
    AdaptiveTree<3> tree(map, TreeResolution::depth(4), domain);
    const AdaptiveTree<3> before = tree;
    ScanUpdateOptions options;
    options.rayRadius = 0.08;
    options.margin = 0.2;
    options.minSpacing = 0.05;
    options.leafBudget = 0;
    const Rule rule{0.08, 0.0, 0.2, options.grazingAngle};
    const ScanUpdateResult result = updateWithScan(tree, scan, origin, options);
    std::vector<bool> cleared(map.size(), false);
    for (std::size_t i = 0; i < map.size(); ++i)
        for (const Point3 &h : scan.points)
            if (!cleared[i] && clearsBrute<3>(origin, h, map.points[i], rule))
                cleared[i] = true;
    const SpacingBrute expected = spacingBrute(before, scan, 0.05, cleared);
    EXPECT_GT(expected.nearOnlyCleared, 50u) << "too few hits lie next to cleared points only to test the rule";
    EXPECT_EQ(result.cleared, static_cast<std::size_t>(std::count(cleared.begin(), cleared.end(), true)));
    EXPECT_EQ(result.nearMap, expected.dropped);
    EXPECT_EQ(result.inserted, expected.kept.size());
    EXPECT_EQ(tree.pointCount(), map.size() - result.cleared + expected.kept.size());
}

TEST(ScanUpdate, FullLeavesAreCompactedToTheirHulls)
{
    // Dense hits on a wall patch: every leaf over the budget keeps exactly its hull points
    // (leafHullPoints), and its NodeBoundary.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 2);
    PointCloud scan;
    for (int i = 0; i < 20000; ++i)
        scan.points.emplace_back(1.0 + 0.002 * u(rng), u(rng), u(rng));
    const AdaptiveTree<3>::Box domain(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(2));
    AdaptiveTree<3> tree(PointCloud{}, TreeResolution::depth(3), domain);
    AdaptiveTree<3> reference = tree;
    ScanUpdateOptions options;
    options.minSpacing = 0;
    options.leafBudget = 64;
    const ScanUpdateResult result = updateWithScan(tree, scan, Point3(0.1, 1, 1), options);
    reference.insert(scan);
    EXPECT_GT(result.compactedLeaves, 0u);
    EXPECT_EQ(tree.pointCount() + result.compactedPoints, reference.pointCount());
    std::size_t checked = 0;
    reference.forEachLeaf([&](auto leaf) {
        const auto points = reference.leafPoints(leaf);
        const auto mine = tree.leafAt(points[0]);
        ASSERT_NE(mine, AdaptiveTree<3>::kNone);
        const auto &n = tree.node(mine);
        ASSERT_TRUE(n.nodeBoundary.min() == reference.node(leaf).nodeBoundary.min() &&
                    n.nodeBoundary.max() == reference.node(leaf).nodeBoundary.max());
        if (points.size() <= options.leafBudget)
            return;
        const auto hull = leafHullPoints<3>(points, reference.splitBoundary(leaf).center());
        EXPECT_EQ(tree.leafPoints(mine).size(), hull.size());
        ++checked;
    });
    EXPECT_GT(checked, 0u);
}

TEST(ScanUpdate, BadSettingsChangeNothing)
{
    const PointCloud map = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    AdaptiveTree<3> tree(map, TreeResolution::leafSize(0.1));
    const std::size_t points = tree.pointCount();
    PointCloud scan;
    scan.points.push_back(map.points[0]);
    const Point3 origin = (map.bounds().min + map.bounds().max) / 2;
    const auto refused = [&](ScanUpdateOptions options, const Point3 &o, const PointCloud &s) {
        EXPECT_THROW(updateWithScan(tree, s, o, options), InvalidArgument);
        EXPECT_EQ(tree.pointCount(), points);
    };
    ScanUpdateOptions o;
    o.rayRadius = -0.5;
    refused(o, origin, scan);
    o = {};
    o.rayAngle = 1.0;
    refused(o, origin, scan);
    o = {};
    o.margin = std::nan("");
    refused(o, origin, scan);
    o = {};
    o.grazingAngle = 0;
    refused(o, origin, scan);
    o = {};
    o.minSpacing = INFINITY;
    refused(o, origin, scan);
    o = {};
    o.threads = -1;
    refused(o, origin, scan);
    refused({}, Point3(0, std::nan(""), 0), scan);
    PointCloud bad = scan;
    bad.points.emplace_back(0, 0, INFINITY);
    refused({}, origin, bad);
    // A bad miss names itself, after the scan's good hits and its good misses.
    PointCloud misses;
    misses.points.push_back(map.points[1]);
    misses.points.emplace_back(std::nan(""), 0, 0);
    try
    {
        updateWithScan(tree, scan, origin, {}, misses);
        ADD_FAILURE() << "a non-finite miss must be refused";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_NE(std::string(e.what()).find("miss 1"), std::string::npos) << e.what();
    }
    EXPECT_EQ(tree.pointCount(), points);
    // A hit outside the domain is dropped and counted, not an error.
    PointCloud far;
    far.points.emplace_back(1e6, 0, 0);
    const ScanUpdateResult result = updateWithScan(tree, far, origin);
    EXPECT_EQ(result.outsideDomain, 1u);
    EXPECT_EQ(result.inserted, 0u);
}

TEST(ScanUpdate, ChangedCellsAreTheLeavesWhosePointsChanged)
{
    // room_scan1 and a ghost cluster, two frames of a 32-ring sensor: the cells reported are
    // exactly the leaf cells whose points (by input index) differ before and after, by a scan of
    // every leaf.
    const PointCloud room = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    const Box3 bounds = room.bounds();
    const Point3 centre = (bounds.min + bounds.max) / 2;
    PointCloud map = room;
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-0.4, 0.4);
    for (int i = 0; i < 1000; ++i)
        map.points.push_back(centre + Point3(1.5, 0.4, -0.3) + Point3(u(rng), u(rng), u(rng)));
    const AdaptiveTree<3> world(room, TreeResolution::leafSize(0.1));
    AdaptiveTree<3> tree(map, TreeResolution::leafSize(0.1), world.domain());
    // Leaves of two depths: every third one split.
    std::vector<AdaptiveTree<3>::NodeIndex> split;
    tree.forEachLeaf([&](auto leaf) {
        if (leaf % 3 == 0)
            split.push_back(leaf);
    });
    tree.subdivide(split);
    const RangeSensor<3> sensor(ringBeams(hdl32Elevations(), 512), {30, 0.05, 0.01, 1});
    using Corner = std::array<double, 6>;
    const auto cellsOf = [](const AdaptiveTree<3> &t) {
        std::map<Corner, std::set<std::uint32_t>> cells;
        t.forEachLeaf([&](auto leaf) {
            const auto box = t.splitBoundary(leaf);
            const auto inputs = t.leafInputIndices(leaf);
            cells[{box.min().x(), box.min().y(), box.min().z(), box.max().x(), box.max().y(), box.max().z()}] =
                std::set<std::uint32_t>(inputs.begin(), inputs.end());
        });
        return cells;
    };
    for (int f = 0; f < 2; ++f)
    {
        const Point3 origin = centre + Point3(-1 + 0.5 * f, 0, 0);
        const auto before = cellsOf(tree);
        const ScanUpdateResult result = updateWithScan(
            tree, sensor.scan(world, origin, Eigen::Quaterniond::Identity(), static_cast<std::uint64_t>(f)), origin);
        const auto after = cellsOf(tree);
        std::set<Corner> expected;
        for (const auto *side : {&before, &after})
            for (const auto &[corner, inputs] : *side)
            {
                const auto &other = side == &before ? after : before;
                const auto it = other.find(corner);
                if (it == other.end() || it->second != inputs)
                    expected.insert(corner);
            }
        std::set<Corner> reported;
        std::vector<Corner> inOrder;
        for (const Box3 &b : result.changedCells)
        {
            inOrder.push_back({b.min.x(), b.min.y(), b.min.z(), b.max.x(), b.max.y(), b.max.z()});
            reported.insert(inOrder.back());
        }
        EXPECT_EQ(reported.size(), result.changedCells.size()) << "each cell once";
        EXPECT_TRUE(std::is_sorted(inOrder.begin(), inOrder.end())) << "sorted by corner, then by the far corner";
        std::set<long> edges;  // log2 of the edges
        for (const Corner &c : inOrder)
            edges.insert(std::lround(std::log2(c[3] - c[0])));
        EXPECT_GE(edges.size(), 2u) << "cells of two depths";
        EXPECT_GT(expected.size(), 100u) << "frame " << f;
        EXPECT_EQ(reported, expected) << "frame " << f;
    }
}
