// AdaptiveTree against brute force: the structure's invariants and every query, on random clouds
// in 2D and 3D, degenerate clouds, large offsets, and after refinement and insertion.

#include "aoctomap/tree/adaptive_tree.h"

#include "aoctomap/error.h"
#include "planning/planning_support.h"
#include "tree/morton.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

using namespace aoctomap;

namespace
{
    template <int D>
    using Tree = AdaptiveTree<D>;

    PointCloud randomCloud(std::size_t n, unsigned seed, double offset = 0, double scale = 10, int dims = 3)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, scale);
        PointCloud cloud;
        for (std::size_t i = 0; i < n; ++i)
        {
            Point3 p(offset + u(rng), offset + u(rng), dims == 3 ? offset + u(rng) : 0.0);
            // Clusters and repeats, as scans have.
            if (i % 7 == 3 && !cloud.points.empty())
                p = cloud.points[rng() % cloud.points.size()];
            cloud.points.push_back(p);
        }
        return cloud;
    }

    /// Every structural invariant, checked by walking the nodes and the input; with `alive`, the
    /// tree holds exactly the input points marked alive (the others were removed).
    template <int D>
    void checkInvariants(const Tree<D> &tree, const PointCloud &input, const std::vector<bool> *alive = nullptr)
    {
        using Vector = typename Tree<D>::Vector;
        using Box = typename Tree<D>::Box;
        const std::size_t held = alive ? static_cast<std::size_t>(std::count(alive->begin(), alive->end(), true)) : input.size();
        ASSERT_EQ(tree.pointCount(), held);
        ASSERT_EQ(tree.nodeCount(), tree.nodes().size());
        if (held == 0)
        {
            EXPECT_TRUE(tree.empty());
            return;
        }
        std::vector<int> seen(input.size(), 0);
        std::size_t leaves = 0;
        for (std::size_t i = 0; i < tree.nodes().size(); ++i)
        {
            const auto index = static_cast<typename Tree<D>::NodeIndex>(i);
            const auto &n = tree.node(index);
            ASSERT_GT(n.count, 0u) << "sparse: node " << i << " holds no point";
            if (i == 0)
                ASSERT_EQ(n.parent, Tree<D>::kNone);
            else
            {
                ASSERT_NE(n.parent, Tree<D>::kNone);
                const auto &p = tree.node(n.parent);
                ASSERT_EQ(n.depth, p.depth + 1);
                int digit = -1;
                for (int c = 0; c < Tree<D>::kChildren; ++c)
                    if (p.children[c] == index)
                        digit = c;
                ASSERT_GE(digit, 0) << "node " << i << " missing from its parent";
                for (int axis = 0; axis < D; ++axis)
                    ASSERT_EQ(n.cell[axis], 2 * p.cell[axis] + ((digit >> axis) & 1));
            }
            // Points below, by walking down.
            Box tight;
            tight.setEmpty();
            std::uint32_t count = 0;
            std::vector<typename Tree<D>::NodeIndex> stack{index};
            while (!stack.empty())
            {
                const auto &m = tree.node(stack.back());
                const auto mi = stack.back();
                stack.pop_back();
                if (m.isLeaf())
                {
                    for (const Vector &q : tree.leafPoints(mi))
                        tight.extend(q);
                    count += static_cast<std::uint32_t>(tree.leafPoints(mi).size());
                }
                for (auto c : m.children)
                    if (c != Tree<D>::kNone)
                        stack.push_back(c);
            }
            ASSERT_EQ(count, n.count) << "node " << i;
            ASSERT_TRUE(tight.min() == n.nodeBoundary.min() && tight.max() == n.nodeBoundary.max()) << "node " << i;
            ASSERT_TRUE(tree.splitBoundary(index).contains(n.nodeBoundary)) << "node " << i;
            if (!n.isLeaf())
                continue;
            ++leaves;
            ASSERT_GE(n.depth, tree.depth());
            const auto points = tree.leafPoints(index);
            const auto inputs = tree.leafInputIndices(index);
            ASSERT_EQ(points.size(), inputs.size());
            for (std::size_t k = 0; k < points.size(); ++k)
            {
                ASSERT_LT(inputs[k], input.size());
                ++seen[inputs[k]];
                ASSERT_EQ(points[k], Vector(input.points[inputs[k]].template head<D>()));
                ASSERT_EQ(tree.leafAt(points[k]), index) << "a point's leaf must be the one holding it";
            }
        }
        EXPECT_EQ(leaves, tree.leafCount());
        // Leaves' slots, their spare ones included, never overlap: an insertion writes there.
        std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
        for (const auto &n : tree.nodes())
            if (n.isLeaf())
                ranges.emplace_back(n.begin, n.end + n.spare);
            else
                ASSERT_EQ(n.spare, 0u) << "an internal node holds spare slots";
        std::sort(ranges.begin(), ranges.end());
        for (std::size_t k = 1; k < ranges.size(); ++k)
            ASSERT_LE(ranges[k - 1].second, ranges[k].first) << "two leaves share slots";
        int deepest = 0;
        for (const auto &n : tree.nodes())
            deepest = std::max<int>(deepest, n.depth);
        if (!tree.empty())
        {
            EXPECT_EQ(deepest, tree.maxDepth()) << "maxDepth() must be the deepest node present";
        }
        for (std::size_t i = 0; i < seen.size(); ++i)
            ASSERT_EQ(seen[i], !alive || (*alive)[i] ? 1 : 0) << "input point " << i << " held " << seen[i] << " times";
    }

    template <int D>
    void checkQueries(const Tree<D> &tree, const PointCloud &input, unsigned seed)
    {
        using Vector = typename Tree<D>::Vector;
        using Box = typename Tree<D>::Box;
        std::mt19937_64 rng(seed);
        const Box domain = tree.domain();
        std::uniform_real_distribution<double> u(0, 1);
        auto randomPoint = [&] {
            Vector p;
            for (int axis = 0; axis < D; ++axis)
                p[axis] = domain.min()[axis] + (u(rng) * 1.2 - 0.1) * domain.sizes()[axis];
            return p;
        };
        std::vector<typename Tree<D>::NodeIndex> allLeaves;
        tree.forEachLeaf([&](auto leaf) { allLeaves.push_back(leaf); });
        ASSERT_EQ(allLeaves.size(), tree.leafCount());
        for (int q = 0; q < 60; ++q)
        {
            const Vector p = randomPoint();
            // Nearest point, against every input point.
            double best = std::numeric_limits<double>::infinity();
            for (const Point3 &x : input.points)
                best = std::min(best, (Vector(x.template head<D>()) - p).norm());
            const auto nearest = tree.nearest(p);
            if (input.empty())
                EXPECT_FALSE(nearest.found());
            else
            {
                ASSERT_TRUE(nearest.found());
                EXPECT_DOUBLE_EQ(nearest.distance, best);
                EXPECT_DOUBLE_EQ((tree.point(nearest.slot) - p).norm(), best);
            }
            // Segment within r, against every point with an independent distance formula.
            const Vector b = randomPoint();
            const double r = u(rng) * domain.sizes().maxCoeff() * 0.05;
            bool expected = false;
            for (const Point3 &x : input.points)
                expected = expected || test::bruteSegmentDistance(Vector(x.template head<D>()), p, b) <= r;
            EXPECT_EQ(tree.anyPointNearSegment(p, b, r), expected);
            // Leaves in a box: every leaf whose cell meets it.
            Box box(p);
            box.extend(b);
            std::set<typename Tree<D>::NodeIndex> expectedLeaves;
            for (auto leaf : allLeaves)
                if (tree.splitBoundary(leaf).intersects(box))
                    expectedLeaves.insert(leaf);
            const auto found = tree.leavesInBox(box);
            EXPECT_EQ(std::set<typename Tree<D>::NodeIndex>(found.begin(), found.end()), expectedLeaves);
            // Leaf lookup: the leaf returned contains p; kNone means no leaf cell does.
            const auto leaf = tree.leafAt(p);
            if (leaf != Tree<D>::kNone)
                EXPECT_TRUE(tree.splitBoundary(leaf).contains(p));
            else
                for (auto l : allLeaves)
                {
                    const Box cell = tree.splitBoundary(l);
                    bool inside = true;
                    for (int axis = 0; axis < D; ++axis)
                        inside = inside && p[axis] >= cell.min()[axis] && p[axis] < cell.max()[axis];
                    EXPECT_FALSE(inside) << "leaf " << l << " holds the query point";
                }
        }
        // A point exactly at distance r counts as near.
        if (!input.empty())
        {
            const Vector c = input.points[0].template head<D>();
            Vector a = c, e = c;
            a[0] += 0.5;
            e[0] += 0.5;
            e[1] += 1.0;
            EXPECT_TRUE(tree.anyPointNearSegment(a, e, 0.5));
        }
    }

    template <int D>
    void buildAndCheck(const PointCloud &cloud, const TreeResolution &resolution, unsigned seed)
    {
        const Tree<D> tree(cloud, resolution);
        checkInvariants(tree, cloud);
        checkQueries(tree, cloud, seed);
    }
}  // namespace

namespace
{
    /// Segment queries where whole leaves lie within r of the segment or just beyond it: dense
    /// blobs, leaves much smaller than r, segments through and past the blobs. Every slot
    /// pointsNearSegment returns, and no other, lies within r by an independent formula; points
    /// placed at exactly r from a segment count.
    template <int D>
    void segmentQueriesOnDenseLeaves(unsigned seed)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, 1);
        std::normal_distribution<double> blob(0, 0.15);
        PointCloud cloud;
        for (int b = 0; b < 12; ++b)
        {
            const Point3 centre(1 + 8 * u(rng), 1 + 8 * u(rng), D == 3 ? 1 + 8 * u(rng) : 0.0);
            for (int i = 0; i < 400; ++i)
                cloud.points.push_back(centre + Point3(blob(rng), blob(rng), D == 3 ? blob(rng) : 0.0));
        }
        const Tree<D> tree(cloud, TreeResolution::leafSize(0.02));
        const auto brute = [&](const Vector &a, const Vector &b, double r) {
            std::vector<std::size_t> slots;
            for (std::size_t s = 0; s < tree.pointCount(); ++s)
                if (test::bruteSegmentDistance(tree.point(s), a, b) <= r)
                    slots.push_back(s);
            return slots;
        };
        for (int q = 0; q < 80; ++q)
        {
            // From one blob point towards another, with a radius from a tenth of a blob to two.
            const Vector a = Vector(cloud.points[rng() % cloud.size()].template head<D>()) + Vector::Constant(0.3 * u(rng));
            const Vector b = Vector(cloud.points[rng() % cloud.size()].template head<D>()) - Vector::Constant(0.3 * u(rng));
            const double r = 0.015 + 0.3 * u(rng);
            std::vector<std::size_t> found = tree.pointsNearSegment(a, b, r);
            std::sort(found.begin(), found.end());
            const std::vector<std::size_t> expected = brute(a, b, r);
            EXPECT_EQ(found, expected) << "seed " << seed << " query " << q << " r " << r;
            EXPECT_EQ(tree.anyPointNearSegment(a, b, r), !expected.empty());
            // A limit keeps the first slots the walk meets: that many of the same set, no more.
            const std::size_t limit = 1 + q % 7;
            const std::vector<std::size_t> some = tree.pointsNearSegment(a, b, r, limit);
            EXPECT_EQ(some.size(), std::min(limit, expected.size()));
            for (const std::size_t slot : some)
                EXPECT_TRUE(std::binary_search(expected.begin(), expected.end(), slot));
            EXPECT_TRUE(tree.pointsNearSegment(a, b, r, 0).empty());
        }
        // A point at exactly r from a segment, with the other points of its leaf closer or farther.
        for (int q = 0; q < 20; ++q)
        {
            const Vector c = tree.point(rng() % tree.pointCount());
            Vector a = c, b = c;
            a[0] += 0.25;
            b[0] += 0.25;
            a[1] -= 1.0;
            b[1] += 1.0;
            const std::vector<std::size_t> found = tree.pointsNearSegment(a, b, 0.25);
            EXPECT_EQ(found.size(), brute(a, b, 0.25).size());
            EXPECT_TRUE(tree.anyPointNearSegment(a, b, 0.25));
        }
    }
}  // namespace

TEST(AdaptiveTree, SegmentQueriesOnDenseLeaves2D)
{
    for (unsigned seed = 0; seed < 3; ++seed)
        segmentQueriesOnDenseLeaves<2>(seed);
}
TEST(AdaptiveTree, SegmentQueriesOnDenseLeaves3D)
{
    for (unsigned seed = 0; seed < 3; ++seed)
        segmentQueriesOnDenseLeaves<3>(seed);
}

namespace
{
    /// r = 0: a point the brute-force formula puts on the segment must count, also when it is
    /// repeated (its leaf's box has size 0, so no margin comes from the leaf or the radius).
    template <int D>
    void zeroRadiusFindsPointsOnTheSegment()
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        std::mt19937_64 rng(D);
        std::uniform_real_distribution<double> u(-100, 100), t(0, 1);
        int onSegment = 0;
        for (int q = 0; q < 300; ++q)
        {
            Vector a, b;
            for (int axis = 0; axis < D; ++axis)
                a[axis] = u(rng), b[axis] = u(rng);
            if (q % 2 == 0)
                b = a + Vector::Constant(u(rng));  // diagonals, as a grid path takes them
            const Vector p = a + t(rng) * (b - a);
            PointCloud cloud;
            for (int copy = 0; copy < 3; ++copy)
                cloud.points.push_back(Point3(p[0], p[1], D == 3 ? p[2] : 0.0));
            cloud.points.emplace_back(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
            const Tree<D> tree(cloud, TreeResolution::depth(13));
            const bool expected = test::bruteSegmentDistance(p, a, b) <= 0;
            onSegment += expected;
            EXPECT_EQ(tree.anyPointNearSegment(a, b, 0), expected) << "query " << q;
            EXPECT_EQ(tree.pointsNearSegment(a, b, 0).size(), expected ? 3u : 0u) << "query " << q;
        }
        EXPECT_GT(onSegment, 30) << "the queries are meant to put many points exactly on their segment";
    }
}  // namespace

TEST(AdaptiveTree, ZeroRadiusFindsPointsOnTheSegment2D)
{
    zeroRadiusFindsPointsOnTheSegment<2>();
}
TEST(AdaptiveTree, ZeroRadiusFindsPointsOnTheSegment3D)
{
    zeroRadiusFindsPointsOnTheSegment<3>();
}

TEST(Morton, InterleaveMatchesBitByBit)
{
    std::mt19937_64 rng(1);
    for (int i = 0; i < 1000; ++i)
    {
        const std::array<std::uint32_t, 3> q3{std::uint32_t(rng() & 0x1fffff), std::uint32_t(rng() & 0x1fffff),
                                              std::uint32_t(rng() & 0x1fffff)};
        std::uint64_t expected = 0;
        for (int bit = 0; bit < 21; ++bit)
            for (int axis = 0; axis < 3; ++axis)
                expected |= std::uint64_t((q3[axis] >> bit) & 1) << (3 * bit + axis);
        ASSERT_EQ(tree_detail::interleave<3>(q3), expected);
        ASSERT_EQ(tree_detail::cellOfPrefix<3>(expected, 21), q3);
        const std::array<std::uint32_t, 2> q2{std::uint32_t(rng() & 0x7fffffff), std::uint32_t(rng() & 0x7fffffff)};
        expected = 0;
        for (int bit = 0; bit < 31; ++bit)
            for (int axis = 0; axis < 2; ++axis)
                expected |= std::uint64_t((q2[axis] >> bit) & 1) << (2 * bit + axis);
        ASSERT_EQ(tree_detail::interleave<2>(q2), expected);
        ASSERT_EQ(tree_detail::cellOfPrefix<2>(expected, 31), q2);
    }
}

TEST(DepthFor, McrRule)
{
    EXPECT_EQ(depthFor(200, 1.5, 2), 7);  // log2(200 / 3) = 6.06
    EXPECT_EQ(depthFor(256, 1, 2), 7);    // exactly 2^7: leaves of edge k p
    EXPECT_EQ(depthFor(1, 5, 2), 0);
    EXPECT_THROW(depthFor(200, 0, 2), InvalidArgument);
    EXPECT_THROW(depthFor(200, 1, 1), InvalidArgument);
    EXPECT_THROW(depthFor(-1, 1, 2), InvalidArgument);
}

TEST(AdaptiveTree, RandomClouds2D)
{
    for (unsigned seed = 0; seed < 6; ++seed)
        for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{500}, std::size_t{4000}})
            buildAndCheck<2>(randomCloud(n, seed, 0, 10, 2), TreeResolution::depth(static_cast<int>(seed % 7)), seed);
}

TEST(AdaptiveTree, RandomClouds3D)
{
    for (unsigned seed = 0; seed < 6; ++seed)
        for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{500}, std::size_t{4000}})
            buildAndCheck<3>(randomCloud(n, seed), TreeResolution::mcr(0.2 + 0.1 * seed), seed);
}

TEST(AdaptiveTree, EveryWidthOfLeafPrefix)
{
    // The build sorts D * depth bits: one counting pass up to 16 bits, several passes of 32-bit
    // prefixes up to 32, of 64-bit ones beyond, down to the deepest level a key holds. (Seeds
    // whose first x + 0.5 is exact in doubles, as the distance-r check in checkQueries needs.)
    const PointCloud cloud2 = randomCloud(3000, 11, 0, 10, 2);
    for (int depth : {0, 1, 8, 9, 12, 16, 17, 24, 31})
        buildAndCheck<2>(cloud2, TreeResolution::depth(depth), static_cast<unsigned>(depth));
    const PointCloud cloud3 = randomCloud(3000, 13);
    for (int depth : {0, 1, 5, 6, 8, 10, 11, 16, 21})
        buildAndCheck<3>(cloud3, TreeResolution::depth(depth), static_cast<unsigned>(depth));
}

TEST(AdaptiveTree, IdenticalPointsAndLargeOffsets)
{
    PointCloud same;
    same.points.assign(300, Point3(1e6 + 0.25, -1e6, 7));
    buildAndCheck<3>(same, TreeResolution::depth(5), 1);
    buildAndCheck<2>(same, TreeResolution::leafSize(0.5), 2);
    buildAndCheck<3>(randomCloud(2000, 9, 1e6, 50), TreeResolution::leafSize(0.7), 3);
    buildAndCheck<2>(randomCloud(2000, 10, -1e6, 50, 2), TreeResolution::mcr(0.3, 3), 4);
}

TEST(AdaptiveTree, PointsOnTheFacesOfAGivenDomain)
{
    PointCloud cloud = randomCloud(1000, 5);
    for (double x : {0.0, 10.0})
        for (double y : {0.0, 10.0})
            cloud.points.emplace_back(x, y, 5.0);
    const Tree<3>::Box domain(Tree<3>::Vector(0, 0, 0), Tree<3>::Vector(10, 10, 10));
    const Tree<3> tree(cloud, TreeResolution::depth(4), domain);
    EXPECT_EQ(tree.domainSize(), 10);
    EXPECT_EQ(tree.leafSize(), 10.0 / 16);
    checkInvariants(tree, cloud);
    checkQueries(tree, cloud, 7);
}

TEST(AdaptiveTree, ResolutionRules)
{
    const PointCloud cloud = randomCloud(500, 2, 0, 200, 2);
    const Tree<2> mcr(cloud, TreeResolution::mcr(1.5, 2));
    EXPECT_LE(mcr.leafSize(), 3.0);
    EXPECT_GT(mcr.leafSize(), 1.5);
    const Tree<2> leaf(cloud, TreeResolution::leafSize(3.0));
    EXPECT_EQ(leaf.leafSize(), 3.0);
    EXPECT_GE(leaf.domainSize(), 200 * (1 - 1e-9));
    EXPECT_EQ(leaf.depth(), 7);  // 3 * 2^7 = 384 covers 200
    EXPECT_THROW(Tree<3>(cloud, TreeResolution::depth(22)), InvalidArgument);
    EXPECT_THROW(Tree<3>(cloud, TreeResolution::mcr(1e-9)), InvalidArgument);
    EXPECT_THROW(Tree<2>(cloud, TreeResolution::leafSize(-1)), InvalidArgument);
    PointCloud bad = cloud;
    bad.points[3].y() = std::nan("");
    EXPECT_THROW(Tree<2>(bad, TreeResolution::depth(3)), InvalidArgument);
    const Tree<2>::Box small(Tree<2>::Vector(0, 0), Tree<2>::Vector(50, 50));
    EXPECT_THROW(Tree<2>(cloud, TreeResolution::depth(3), small), InvalidArgument);
}

TEST(AdaptiveTree, SubdivideKeepsInvariants)
{
    for (unsigned seed = 0; seed < 4; ++seed)
    {
        const PointCloud cloud = randomCloud(3000, seed + 20);
        Tree<3> tree(cloud, TreeResolution::depth(3));
        std::mt19937 rng(seed);
        for (int round = 0; round < 4; ++round)
        {
            std::vector<Tree<3>::NodeIndex> chosen;
            tree.forEachLeaf([&](auto leaf) {
                if (rng() % 3 == 0)
                    chosen.push_back(leaf);
            });
            const std::size_t before = tree.leafCount();
            const auto created = tree.subdivide(chosen);
            EXPECT_EQ(tree.leafCount(), before - chosen.size() + created.size());
            for (auto leaf : chosen)
                EXPECT_FALSE(tree.node(leaf).isLeaf());
            checkInvariants(tree, cloud);
        }
        EXPECT_GT(tree.maxDepth(), 3);
        checkQueries(tree, cloud, seed);
    }
}

TEST(AdaptiveTree, InsertKeepsInvariants)
{
    for (unsigned seed = 0; seed < 4; ++seed)
    {
        PointCloud all = randomCloud(2000, seed + 40, 0, 10, 2);
        const Tree<2>::Box domain(Tree<2>::Vector(0, 0), Tree<2>::Vector(10, 10));
        Tree<2> tree(all, TreeResolution::depth(4), domain);
        std::vector<Tree<2>::NodeIndex> some;
        tree.forEachLeaf([&](auto leaf) {
            if (some.size() < 10)
                some.push_back(leaf);
        });
        tree.subdivide(some);
        for (int round = 0; round < 5; ++round)
        {
            // Some batches land in empty regions (new branches), some in existing leaves.
            PointCloud batch = randomCloud(300 + 200 * round, seed * 10 + round, 0, round % 2 ? 10 : 3, 2);
            // Sorted batches come in runs that share a leaf, as a scan's hits do (insert skips
            // the descent along such runs).
            if (round >= 2)
                std::sort(batch.points.begin(), batch.points.end(),
                          [](const Point3 &a, const Point3 &b) { return std::tie(a.x(), a.y()) < std::tie(b.x(), b.y()); });
            const std::vector<Tree<2>::NodeIndex> receiving = tree.insert(batch);
            all.points.insert(all.points.end(), batch.points.begin(), batch.points.end());
            checkInvariants(tree, all);
            std::vector<Tree<2>::NodeIndex> expected;
            for (const Point3 &p : batch.points)
                expected.push_back(tree.leafAt(p.head<2>()));
            std::sort(expected.begin(), expected.end());
            expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
            EXPECT_EQ(receiving, expected) << "insert returns the leaves that took points, by index, each once";
        }
        checkQueries(tree, all, seed);
    }
}

namespace
{
    template <int D>
    void removalKeepsInvariants(unsigned seed)
    {
        using Vector = typename Tree<D>::Vector;
        using Box = typename Tree<D>::Box;
        PointCloud all = randomCloud(3000, seed + 70, 0, 10, D);
        const Box domain(Vector::Zero(), Vector::Constant(10));
        Tree<D> tree(all, TreeResolution::depth(D == 2 ? 5 : 4), domain);
        std::vector<typename Tree<D>::NodeIndex> some;
        tree.forEachLeaf([&](auto leaf) {
            if (some.size() < 10)
                some.push_back(leaf);
        });
        tree.subdivide(some);
        std::vector<bool> alive(all.size(), true);
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, 10);
        const auto holding = [&] {
            PointCloud held;
            for (std::size_t i = 0; i < all.size(); ++i)
                if (alive[i])
                    held.points.push_back(all.points[i]);
            return held;
        };
        bool nodesWent = false;
        for (int round = 0; round < 6; ++round)
        {
            const std::size_t nodesBefore = tree.nodeCount();
            // A ball (sometimes big enough to empty leaves and whole branches), then every third
            // point of a box by slot: the callback sees each point of the leaves it is asked about.
            Vector centre;
            for (int a = 0; a < D; ++a)
                centre[a] = u(rng);
            const double radius = round % 3 == 2 ? 4.0 : 1.5;
            const Box ball(Vector(centre.array() - radius), Vector(centre.array() + radius));
            std::size_t expected = 0;
            for (std::size_t i = 0; i < all.size(); ++i)
                if (alive[i] && (Vector(all.points[i].template head<D>()) - centre).norm() <= radius)
                {
                    alive[i] = false;
                    ++expected;
                }
            EXPECT_EQ(tree.removePointsIf(ball, [&](const Vector &p, std::size_t) { return (p - centre).norm() <= radius; }),
                      expected);
            checkInvariants(tree, all, &alive);
            nodesWent = nodesWent || tree.nodeCount() < nodesBefore;
            const Box band(Vector::Zero(), Vector(Vector::Constant(10).array() * 0.5));
            std::vector<std::size_t> thirds;
            const std::size_t removed = tree.removePointsIf(band, [&](const Vector &, std::size_t slot) {
                if (slot % 3 != 0)
                    return false;
                thirds.push_back(slot);
                return true;
            });
            EXPECT_EQ(removed, thirds.size());
            std::size_t stillAlive = 0;
            for (std::size_t i = 0; i < all.size(); ++i)
                stillAlive += alive[i] ? 1 : 0;
            ASSERT_EQ(tree.pointCount(), stillAlive - removed);
            // The slots removed are the tree's business; which points went is read back from the
            // input indices, and none that went before may come back.
            std::vector<bool> held(all.size(), false);
            tree.forEachLeaf([&](auto leaf) {
                for (const std::uint32_t i : tree.leafInputIndices(leaf))
                    held[i] = true;
            });
            for (std::size_t i = 0; i < all.size(); ++i)
                ASSERT_TRUE(!held[i] || alive[i]) << "input point " << i << " came back";
            alive = held;
            checkInvariants(tree, all, &alive);
            checkQueries(tree, holding(), seed + round);
        }
        EXPECT_TRUE(nodesWent) << "no ball emptied a leaf: the renumbering went untested";
        // A node that is not a leaf is refused, and nothing changes.
        const std::size_t held = tree.pointCount();
        const std::vector<typename Tree<D>::NodeIndex> notLeaves{tree.root(),
                                                                 static_cast<typename Tree<D>::NodeIndex>(tree.nodeCount())};
        for (const auto bad : notLeaves)
        {
            const std::vector<typename Tree<D>::NodeIndex> one{bad};
            EXPECT_THROW(tree.removePointsIf(Span<const typename Tree<D>::NodeIndex>(one),
                                             [](const Vector &, std::size_t) { return true; }),
                         InvalidArgument);
        }
        EXPECT_EQ(tree.pointCount(), held);
        // Everything: the tree is empty, and takes points again.
        const std::size_t before = tree.pointCount();
        EXPECT_EQ(tree.removePointsIf(domain, [](const Vector &, std::size_t) { return true; }), before);
        EXPECT_TRUE(tree.empty());
        EXPECT_EQ(tree.leafCount(), 0u);
        PointCloud batch = randomCloud(400, seed + 90, 0, 10, D);
        tree.insert(batch);
        EXPECT_EQ(tree.pointCount(), batch.size());
        checkQueries(tree, batch, seed);
    }
}  // namespace

TEST(AdaptiveTree, RemovalKeepsInvariants2D)
{
    for (unsigned seed = 0; seed < 3; ++seed)
        removalKeepsInvariants<2>(seed);
}

TEST(AdaptiveTree, RemovalKeepsInvariants3D)
{
    for (unsigned seed = 0; seed < 3; ++seed)
        removalKeepsInvariants<3>(seed);
}

TEST(AdaptiveTree, RepeatedSmallInsertsKeepInvariants)
{
    // A scan update's pattern: many small batches into the same leaves, with removals and a
    // refinement in between, so that leaves fill their spare slots, move, shrink and split.
    const Tree<3>::Box domain(Tree<3>::Vector::Zero(), Tree<3>::Vector::Constant(10));
    PointCloud all = randomCloud(1500, 5, 0, 10);
    Tree<3> tree(all, TreeResolution::depth(3), domain);
    std::vector<bool> alive(all.size(), true);
    std::mt19937_64 rng(9);
    std::size_t inPlace = 0;
    for (int round = 0; round < 40; ++round)
    {
        PointCloud batch = randomCloud(5 + round % 7 * 10, 100 + round, 2, 3);
        // The leaf of the batch's first point, and where its slots start: if it has room for
        // every point of the batch that falls in its cell, its points must not move.
        const auto leaf = tree.leafAt(batch.points[0]);
        std::size_t landing = 0;
        for (const Point3 &p : batch.points)
            landing += leaf != Tree<3>::kNone && tree.splitBoundary(leaf).contains(p) ? 1 : 0;
        const bool fits = leaf != Tree<3>::kNone && tree.node(leaf).isLeaf() && landing <= tree.node(leaf).spare;
        const std::uint32_t begin = fits ? tree.node(leaf).begin : 0;
        tree.insert(batch);
        if (fits)
        {
            EXPECT_EQ(tree.node(leaf).begin, begin) << "round " << round << ": a leaf with room moved";
            ++inPlace;
        }
        all.points.insert(all.points.end(), batch.points.begin(), batch.points.end());
        alive.resize(all.size(), true);
        if (round % 5 == 4)
        {
            // Every other point of a box: the freed slots join the leaves' spare ones.
            const Tree<3>::Box box(Tree<3>::Vector::Constant(1.5), Tree<3>::Vector::Constant(4));
            tree.removePointsIf(box, [&](const Tree<3>::Vector &, std::size_t slot) { return slot % 2 == 0; });
            std::fill(alive.begin(), alive.end(), false);
            tree.forEachLeaf([&](auto l) {
                for (const std::uint32_t i : tree.leafInputIndices(l))
                    alive[i] = true;
            });
        }
        if (round == 20)
        {
            std::vector<Tree<3>::NodeIndex> some;
            tree.forEachLeaf([&](auto l) {
                if (rng() % 4 == 0)
                    some.push_back(l);
            });
            tree.subdivide(some);
        }
        checkInvariants(tree, all, &alive);
    }
    EXPECT_GT(inPlace, 5u) << "too few insertions went into spare slots to test them";
}

TEST(AdaptiveTree, InsertIntoAnEmptyTree)
{
    const Tree<3>::Box domain(Tree<3>::Vector(-5, -5, -5), Tree<3>::Vector(5, 5, 5));
    Tree<3> tree(PointCloud{}, TreeResolution::depth(5), domain);
    EXPECT_TRUE(tree.empty());
    PointCloud batch = randomCloud(500, 3, -5, 10);
    tree.insert(batch);
    checkInvariants(tree, batch);
    checkQueries(tree, batch, 1);
}

TEST(AdaptiveTree, BadChangesChangeNothing)
{
    const PointCloud cloud = randomCloud(500, 8);
    Tree<3> tree(cloud, TreeResolution::depth(3));
    const auto nodes = tree.nodes().size();
    const std::vector<Tree<3>::NodeIndex> notLeaves{0};
    EXPECT_THROW(tree.subdivide(notLeaves), InvalidArgument);
    const std::vector<Tree<3>::NodeIndex> outOfRange{999999};
    EXPECT_THROW(tree.subdivide(outOfRange), InvalidArgument);
    PointCloud outside = randomCloud(10, 1);
    outside.points[7] = Point3(100, 0, 0);
    EXPECT_THROW(tree.insert(outside), InvalidArgument);
    PointCloud nan = randomCloud(10, 1);
    nan.points[2].z() = std::nan("");
    EXPECT_THROW(tree.insert(nan), InvalidArgument);
    EXPECT_EQ(tree.nodes().size(), nodes);
    checkInvariants(tree, cloud);
    EXPECT_THROW(tree.nearest(Tree<3>::Vector(std::nan(""), 0, 0)), InvalidArgument);
}

namespace
{
    /// Node by node, field by field, and every leaf's points and input indices.
    template <int D>
    void expectSameTree(const Tree<D> &a, const Tree<D> &b)
    {
        ASSERT_EQ(a.nodes().size(), b.nodes().size());
        ASSERT_EQ(a.leafCount(), b.leafCount());
        for (std::size_t i = 0; i < a.nodes().size(); ++i)
        {
            const auto &x = a.nodes()[i];
            const auto &y = b.nodes()[i];
            ASSERT_EQ(x.parent, y.parent) << "node " << i;
            ASSERT_EQ(x.children, y.children) << "node " << i;
            ASSERT_EQ(x.begin, y.begin) << "node " << i;
            ASSERT_EQ(x.end, y.end) << "node " << i;
            ASSERT_EQ(x.count, y.count) << "node " << i;
            ASSERT_EQ(x.depth, y.depth) << "node " << i;
            ASSERT_EQ(x.cell, y.cell) << "node " << i;
            ASSERT_EQ(x.nodeBoundary.min(), y.nodeBoundary.min()) << "node " << i;
            ASSERT_EQ(x.nodeBoundary.max(), y.nodeBoundary.max()) << "node " << i;
            if (x.isLeaf())
            {
                const auto p = a.leafPoints(static_cast<typename Tree<D>::NodeIndex>(i));
                const auto q = b.leafPoints(static_cast<typename Tree<D>::NodeIndex>(i));
                ASSERT_TRUE(std::equal(p.begin(), p.end(), q.begin(), q.end())) << "leaf " << i;
                const auto u = a.leafInputIndices(static_cast<typename Tree<D>::NodeIndex>(i));
                const auto v = b.leafInputIndices(static_cast<typename Tree<D>::NodeIndex>(i));
                ASSERT_TRUE(std::equal(u.begin(), u.end(), v.begin(), v.end())) << "leaf " << i;
            }
        }
    }
}  // namespace

TEST(AdaptiveTree, ParallelBuildIsTheSerialBuild)
{
    // Above the size where the build runs in chunks, with the one-pass sort (2D depth 8, 3D depth
    // 5) and the record sort (2D depth 12, 3D depth 9). Within a leaf, points keep input order.
    const std::size_t n = 3 * (std::size_t{1} << 17);
    const PointCloud cloud2 = randomCloud(n, 21, 0, 10, 2), cloud3 = randomCloud(n, 22);
    for (int depth : {8, 12})
    {
        const Tree<2> serial(cloud2, TreeResolution::depth(depth), {}, 1);
        checkInvariants(serial, cloud2);
        for (int threads : {2, 3, 0})
            expectSameTree(serial, Tree<2>(cloud2, TreeResolution::depth(depth), {}, threads));
    }

    for (int depth : {5, 9})
    {
        const Tree<3> serial(cloud3, TreeResolution::depth(depth), {}, 1);
        checkInvariants(serial, cloud3);
        for (int threads : {2, 0})
            expectSameTree(serial, Tree<3>(cloud3, TreeResolution::depth(depth), {}, threads));
    }
}

TEST(AdaptiveTree, InsertFromASpanMatchesInsertFromACloud)
{
    const PointCloud cloud = randomCloud(800, 21);
    const PointCloud first = randomCloud(300, 22), second = randomCloud(200, 23);
    const Tree<3>::Box domain(Tree<3>::Vector(-1, -1, -1), Tree<3>::Vector(11, 11, 11));
    Tree<3> fromClouds(cloud, TreeResolution::depth(4), domain), fromSpans(cloud, TreeResolution::depth(4), domain);
    const auto leavesA = fromClouds.insert(first);
    const auto leavesB = fromSpans.insert(Span<const Point3>(first.points));
    EXPECT_EQ(leavesA, leavesB);
    EXPECT_EQ(fromClouds.insert(second), fromSpans.insert(Span<const Point3>(second.points.data(), second.size())));
    expectSameTree(fromClouds, fromSpans);
    EXPECT_TRUE(fromSpans.insert(Span<const Point3>()).empty());
}

TEST(AdaptiveTree, LeafHintsNeverChangeTheTree)
{
    // Right hints, stale ones (another cell's leaf, an internal node, out of range) and none: the
    // tree comes out the same as without hints, new branches included.
    const PointCloud cloud = randomCloud(1500, 31);
    const Tree<3>::Box domain(Tree<3>::Vector(-1, -1, -1), Tree<3>::Vector(13, 13, 13));
    Tree<3> plain(cloud, TreeResolution::depth(4), domain), hinted(cloud, TreeResolution::depth(4), domain);
    std::vector<Tree<3>::NodeIndex> some;
    plain.forEachLeaf([&](auto leaf) {
        if (leaf % 5 == 0)
            some.push_back(leaf);
    });
    plain.subdivide(some);
    hinted.subdivide(some);
    std::mt19937 rng(3);
    for (int round = 0; round < 4; ++round)
    {
        const PointCloud batch = randomCloud(400, 40 + round, -1, 14);  // some land where no leaf is
        std::vector<Tree<3>::NodeIndex> hints;
        for (const Point3 &p : batch.points)
            switch (rng() % 5)
            {
            case 0:
                hints.push_back(Tree<3>::kNone);
                break;
            case 1:
                hints.push_back(static_cast<Tree<3>::NodeIndex>(rng() % hinted.nodeCount()));
                break;
            case 2:
                hints.push_back(static_cast<Tree<3>::NodeIndex>(hinted.nodeCount() + rng() % 10));
                break;
            default:
                hints.push_back(hinted.leafAt(p));  // right, or kNone where no leaf is yet
            }
        EXPECT_EQ(plain.insert(batch), hinted.insert(Span<const Point3>(batch.points), Span<const Tree<3>::NodeIndex>(hints)));
        expectSameTree(plain, hinted);
    }
    // One hint per point, or none.
    const PointCloud two = randomCloud(2, 50);
    const std::vector<Tree<3>::NodeIndex> one{Tree<3>::kNone};
    EXPECT_THROW(hinted.insert(Span<const Point3>(two.points), Span<const Tree<3>::NodeIndex>(one)), InvalidArgument);
    expectSameTree(plain, hinted);
}

TEST(AdaptiveTree, BuildErrorsDoNotDependOnThreads)
{
    // Two bad points in different chunks: the message names the first, whatever the threads.
    PointCloud cloud = randomCloud(3 * (std::size_t{1} << 17), 23);
    cloud.points[300000].x() = std::numeric_limits<double>::infinity();
    cloud.points[1000].z() = std::nan("");
    for (int threads : {1, 2, 0})
    {
        try
        {
            Tree<3> tree(cloud, TreeResolution::depth(6), {}, threads);
            ADD_FAILURE() << "a non-finite point was accepted with threads " << threads;
        }
        catch (const InvalidArgument &e)
        {
            EXPECT_STREQ(e.what(), "point 1000 has a non-finite coordinate") << "threads " << threads;
        }
    }
    EXPECT_THROW(Tree<2>(randomCloud(10, 1), TreeResolution::depth(3), {}, -1), InvalidArgument);
}

TEST(AdaptiveTree, DegenerateCloudsAndExtremeResolutions)
{
    // All points on a line, and all on a plane (3D), far from the origin too: the domain is a cube
    // around a flat set, and every query still matches brute force.
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> u(0, 20);
    PointCloud line, plane, farPlane;
    for (int i = 0; i < 1500; ++i)
    {
        const double t = u(rng), s = u(rng);
        line.points.emplace_back(1 + 0.5 * t, 2 - 0.25 * t, 3 + t);
        plane.points.emplace_back(t, s, 0.3 * t - 0.2 * s);
        farPlane.points.emplace_back(1e6 + t, -1e6 + s, 1e6);
    }
    buildAndCheck<3>(line, TreeResolution::mcr(0.1), 1);
    buildAndCheck<3>(plane, TreeResolution::mcr(0.2), 2);
    buildAndCheck<3>(farPlane, TreeResolution::leafSize(0.25), 3);
    buildAndCheck<2>(line, TreeResolution::depth(9), 4);  // in 2D the line's projection
    // A huge MCR gives the root alone; an MCR below what a key holds is refused, naming the depth.
    const Tree<3> root(plane, TreeResolution::mcr(1e9));
    EXPECT_EQ(root.depth(), 0);
    EXPECT_EQ(root.leafCount(), 1u);
    checkInvariants(root, plane);
    try
    {
        Tree<3> tooFine(plane, TreeResolution::mcr(1e-12));
        ADD_FAILURE() << "an MCR of 1e-12 m was accepted";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("deeper than the 21 levels"));
    }
}

TEST(AdaptiveTree, BuildsFromRowsInPlace)
{
    // Rows as numpy lays them out: padded rows (4 columns, 3 read), column-major, reversed
    // (negative stride), float32, and 2 columns for a 2D tree.
    const PointCloud cloud = randomCloud(5000, 31);
    const std::size_t n = cloud.size();
    std::vector<double> padded(4 * n), columnMajor(3 * n), reversed(3 * n);
    std::vector<float> singles(3 * n);
    PointCloud rounded;
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            const double v = cloud.points[i][c];
            padded[4 * i + static_cast<std::size_t>(c)] = v;
            columnMajor[static_cast<std::size_t>(c) * n + i] = v;
            reversed[3 * (n - 1 - i) + static_cast<std::size_t>(c)] = v;
            singles[3 * i + static_cast<std::size_t>(c)] = static_cast<float>(v);
        }
        rounded.points.emplace_back(static_cast<float>(cloud.points[i].x()), static_cast<float>(cloud.points[i].y()),
                                    static_cast<float>(cloud.points[i].z()));
    }
    const TreeResolution resolution = TreeResolution::leafSize(0.3);
    const Tree<3> reference(cloud, resolution);
    expectSameTree(reference, Tree<3>(PointRows<double>{padded.data(), n, 3, 4, 1}, resolution));
    expectSameTree(reference,
                   Tree<3>(PointRows<double>{columnMajor.data(), n, 3, 1, static_cast<std::ptrdiff_t>(n)}, resolution));
    expectSameTree(reference, Tree<3>(PointRows<double>{reversed.data() + 3 * (n - 1), n, 3, -3, 1}, resolution));
    expectSameTree(Tree<3>(rounded, resolution), Tree<3>(PointRows<float>{singles.data(), n, 3, 3, 1}, resolution));
    // 2D: two columns, or three with z ignored; every thread count.
    std::vector<double> xy(2 * n);
    for (std::size_t i = 0; i < n; ++i)
        xy[2 * i] = cloud.points[i].x(), xy[2 * i + 1] = cloud.points[i].y();
    const Tree<2> flat(cloud, resolution);
    for (int threads : {1, 2, 0})
    {
        expectSameTree(flat, Tree<2>(PointRows<double>{xy.data(), n, 2, 2, 1}, resolution, {}, threads));
        expectSameTree(flat, Tree<2>(PointRows<double>{padded.data(), n, 3, 4, 1}, resolution, {}, threads));
    }
}

TEST(AdaptiveTree, BadRowsAreRefused)
{
    const std::vector<double> values = {0, 0, 0, 1, 1, 1, std::nan(""), 2, 2};
    const TreeResolution resolution = TreeResolution::depth(3);
    EXPECT_THROW(Tree<3>(PointRows<double>{values.data(), 3, 2, 3, 1}, resolution), InvalidArgument);
    EXPECT_THROW(Tree<3>(PointRows<double>{values.data(), 2, 4, 4, 1}, resolution), InvalidArgument);
    EXPECT_THROW(Tree<2>(PointRows<double>{nullptr, 3, 2, 2, 1}, resolution), InvalidArgument);
    try
    {
        Tree<3>(PointRows<double>{values.data(), 3, 3, 3, 1}, resolution);
        FAIL() << "a NaN coordinate was accepted";
    }
    catch (const InvalidArgument &e)
    {
        EXPECT_THAT(e.what(), testing::HasSubstr("point 2"));
    }
    EXPECT_TRUE(Tree<2>(PointRows<double>{nullptr, 0, 2, 2, 1}, resolution).empty());
}

namespace
{
    /// nodeAt against a scan of every node: the node of that depth whose SplitBoundary holds p.
    template <int D>
    void nodeAtFindsTheNodeHoldingThePoint(unsigned seed)
    {
        const AdaptiveTree<D> tree(randomCloud(2000, seed, 0, 10, D), TreeResolution::depth(6));
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1, 11);
        std::size_t found = 0;
        for (int k = 0; k < 500; ++k)
        {
            typename AdaptiveTree<D>::Vector p;
            for (int axis = 0; axis < D; ++axis)
                p[axis] = u(rng);
            for (int depth = 0; depth <= tree.depth() + 1; ++depth)
            {
                typename AdaptiveTree<D>::NodeIndex expected = AdaptiveTree<D>::kNone;
                for (std::size_t i = 0; i < tree.nodes().size(); ++i)
                {
                    const auto index = static_cast<typename AdaptiveTree<D>::NodeIndex>(i);
                    const auto cell = tree.splitBoundary(index);
                    // Half-open cells, as keys cut them.
                    bool holds = tree.node(index).depth == depth;
                    for (int axis = 0; holds && axis < D; ++axis)
                        holds = p[axis] >= cell.min()[axis] && p[axis] < cell.max()[axis];
                    if (holds)
                        expected = index;
                }
                ASSERT_EQ(tree.nodeAt(p, depth), expected) << "point " << p.transpose() << " depth " << depth;
                found += expected != AdaptiveTree<D>::kNone ? 1 : 0;
            }
        }
        EXPECT_GT(found, 500u);
    }
}  // namespace

TEST(AdaptiveTree, NodeAtFindsTheNodeHoldingThePoint)
{
    nodeAtFindsTheNodeHoldingThePoint<2>(3);
    nodeAtFindsTheNodeHoldingThePoint<3>(4);
}

namespace
{
    /// Splits the first `count` leaves (in Morton order) that hold more than two points, so that
    /// the tree has leaves at two depths.
    template <int D>
    void splitSomeLeaves(AdaptiveTree<D> &tree, std::size_t count)
    {
        std::vector<typename AdaptiveTree<D>::NodeIndex> chosen;
        tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
            if (chosen.size() < count && tree.node(leaf).end - tree.node(leaf).begin > 2)
                chosen.push_back(leaf);
        });
        tree.subdivide(Span<const typename AdaptiveTree<D>::NodeIndex>(chosen));
    }

    /// leavesAt against leafAt point by point, on a tree with leaves at several depths: points
    /// inside, on the cells' faces, outside the domain and not finite, in a count that leaves a
    /// part-filled group of descents.
    template <int D>
    void leavesAtIsLeafAtForEachPoint(unsigned seed)
    {
        using Vector = typename AdaptiveTree<D>::Vector;
        AdaptiveTree<D> tree(randomCloud(3000, seed, 0, 10, D), TreeResolution::depth(D == 2 ? 5 : 4));
        splitSomeLeaves(tree, 40);
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1, 11);
        const double edge = tree.cellSize(tree.depth());
        std::vector<Vector> points;
        for (int k = 0; k < 1007; ++k)
        {
            Vector p;
            for (int axis = 0; axis < D; ++axis)
                p[axis] = u(rng);
            if (k % 5 == 1)  // on a face of the finest cells
                p[0] = tree.origin()[0] + std::round((p[0] - tree.origin()[0]) / edge) * edge;
            if (k % 97 == 2)
                p[D - 1] = std::numeric_limits<double>::quiet_NaN();
            points.push_back(p);
        }
        std::vector<typename AdaptiveTree<D>::NodeIndex> leaves(points.size(), 12345);
        tree.leavesAt(Span<const Vector>(points), Span<typename AdaptiveTree<D>::NodeIndex>(leaves));
        std::size_t found = 0;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            ASSERT_EQ(leaves[i], tree.leafAt(points[i])) << "point " << i << ": " << points[i].transpose();
            found += leaves[i] != AdaptiveTree<D>::kNone ? 1 : 0;
        }
        EXPECT_GT(found, 150u);
        EXPECT_THROW(tree.leavesAt(Span<const Vector>(points), Span<typename AdaptiveTree<D>::NodeIndex>(leaves.data(), 3)),
                     InvalidArgument);
        const AdaptiveTree<D> empty;
        empty.leavesAt(Span<const Vector>(points.data(), 20), Span<typename AdaptiveTree<D>::NodeIndex>(leaves.data(), 20));
        for (std::size_t i = 0; i < 20; ++i)
            EXPECT_EQ(leaves[i], AdaptiveTree<D>::kNone);
    }
}  // namespace

TEST(AdaptiveTree, LeavesAtIsLeafAtForEachPoint)
{
    leavesAtIsLeafAtForEachPoint<2>(5);
    leavesAtIsLeafAtForEachPoint<3>(6);
}

namespace
{
    /// cellOfBox inverts splitBoundary on every node of a tree with leaves at several depths, on a
    /// domain whose origin and edge are not powers of two.
    template <int D>
    void cellOfBoxInvertsSplitBoundary(unsigned seed)
    {
        AdaptiveTree<D> tree(randomCloud(2000, seed, -3.7, 10.3, D), TreeResolution::depth(5));
        splitSomeLeaves(tree, 30);
        for (std::size_t i = 0; i < tree.nodes().size(); ++i)
        {
            const auto index = static_cast<typename AdaptiveTree<D>::NodeIndex>(i);
            const auto address = tree.cellOfBox(tree.splitBoundary(index));
            ASSERT_EQ(address.depth, tree.node(index).depth) << "node " << i;
            ASSERT_EQ(address.cell, tree.node(index).cell) << "node " << i;
        }
        EXPECT_GT(tree.maxDepth(), tree.depth());
    }
}  // namespace

TEST(AdaptiveTree, CellOfBoxInvertsSplitBoundary)
{
    cellOfBoxInvertsSplitBoundary<2>(7);
    cellOfBoxInvertsSplitBoundary<3>(8);
}
