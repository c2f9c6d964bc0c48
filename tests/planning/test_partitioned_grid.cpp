// PartitionedGrid: the base grid and every fully refined level against the mappings computed
// independently (the fixed rule by brute force over the points, the adaptive one by mapAdaptive on
// a tree built at that depth), partial refinement, and bad arguments.

#include "planning_support.h"

#include "aoctomap/error.h"
#include "aoctomap/grid/adaptive_mapping.h"
#include "aoctomap/grid/partitioned_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using namespace aoctomap;

namespace
{
    template <int D>
    using Box = Eigen::AlignedBox<double, D>;

    /// Fixed rule by brute force, at the grid's own depth: with r = 0 a cell is occupied iff it
    /// holds a point; with r > 0 iff it lies within r of the bounding box of the points of some
    /// cell two levels below the grid's, or of the leaves' where those are coarser (the rule of
    /// PartitionedGridOptions::inflation), which must hold every cell within r of a point.
    template <int D>
    void expectFixedByBruteForce(const OccupancyGrid<D> &grid, const AdaptiveTree<D> &tree, const PointCloud &cloud, double r,
                                 const std::string &what)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        const double s = grid.cellSize();
        const int gridDepth = static_cast<int>(std::lround(std::log2(tree.cellSize(0) / s)));
        const int depth = std::max(gridDepth, std::min(tree.depth(), gridDepth + 2));
        std::map<std::array<long, D>, Box<D>> boxes;  // per cell of the full-domain grid
        for (const Point3 &p3 : cloud.points)
        {
            const Vector q = p3.head<D>();
            // The tree's cell of the point, quantised as the tree does (at its deepest keys, so a
            // point on a cell face lands where the tree puts it).
            const int kMax = AdaptiveTree<D>::kMaxDepth;
            const double keyScale = std::ldexp(1.0, kMax) / tree.cellSize(0);
            std::array<long, D> c;
            for (int a = 0; a < D; ++a)
                c[a] = std::clamp<long>(static_cast<long>(std::floor((q[a] - tree.origin()[a]) * keyScale)) >> (kMax - depth), 0,
                                        (1L << depth) - 1);
            boxes[c].extend(q);
        }
        std::size_t mismatches = 0, uncovered = 0;
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const auto cell = grid.cellAt(i);
            const auto lo = grid.cellMin(cell);
            const Box<D> box(lo, lo + Vector::Constant(s));
            bool expected = false;
            if (r == 0)
                for (const Point3 &p : cloud.points)
                {
                    // Cells are half-open: a point on the upper face belongs to the next cell.
                    const Vector q = p.head<D>();
                    expected = expected || (box.contains(q) && (q.array() < box.max().array()).all());
                }
            else
                for (const auto &[c, points] : boxes)
                    expected = expected || box.squaredExteriorDistance(points) <= r * r;
            mismatches += grid.occupied(cell) != expected ? 1 : 0;
            for (const Point3 &p : cloud.points)
                if (box.squaredExteriorDistance(Vector(p.head<D>())) <= r * r && r > 0 && !grid.occupied(cell))
                {
                    ++uncovered;
                    break;
                }
        }
        EXPECT_EQ(mismatches, 0u) << what;
        EXPECT_EQ(uncovered, 0u) << what << ": cells within r of a point left free";
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> allNodes(const AdaptiveTree<D> &tree)
    {
        std::vector<typename AdaptiveTree<D>::NodeIndex> nodes;
        tree.forEachLeaf([&](auto leaf) { nodes.push_back(leaf); });
        return nodes;
    }

    template <int D>
    void fixedLevels(double r)
    {
        for (unsigned seed = 0; seed < 6; ++seed)
        {
            const PointCloud cloud = test::obstacleCloud<D>(seed, 16, 5, 0.37);
            const AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(0.25));
            const Box<D> region(Eigen::Matrix<double, D, 1>::Constant(0.5), Eigen::Matrix<double, D, 1>::Constant(15));
            PartitionedGrid<D> grid(tree, region, {GridMapping::Fixed, tree.depth() - 3, 0.5, r});
            for (int level = 0; level <= 3; ++level)
            {
                // Only cells whose centres lie in the region.
                const auto &g = grid.grid();
                EXPECT_TRUE(region.contains(g.cellCentre({})));
                typename OccupancyGrid<D>::Cell last = g.dims();
                for (int a = 0; a < D; ++a)
                    --last[a];
                EXPECT_TRUE(region.contains(g.cellCentre(last)));
                EXPECT_DOUBLE_EQ(g.cellSize(), tree.cellSize(tree.depth() - 3 + level));
                expectFixedByBruteForce<D>(g, tree, cloud, r, "seed " + std::to_string(seed) + " level " + std::to_string(level));
                if (level < 3)
                {
                    EXPECT_GT(grid.refine(allNodes(tree), tree.depth()), 0u);
                }
            }
            EXPECT_EQ(grid.refine(allNodes(tree), tree.depth()), 0u) << "at the depth limit nothing is refined";
        }
    }

    /// The adaptive grid refined everywhere to depth d equals mapAdaptive at d on the window.
    template <int D>
    void adaptiveLevels(double r)
    {
        for (unsigned seed = 0; seed < 6; ++seed)
        {
            const PointCloud cloud = test::obstacleCloud<D>(seed, 16, 5, 0.37);
            const AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(0.25));
            const Box<D> region = tree.domain();
            const int base = tree.depth() - 3;
            PartitionedGrid<D> grid(tree, region, {GridMapping::Adaptive, base, 0.5, r});
            for (int level = 0; level <= 3; ++level)
            {
                OccupancyGrid<D> expected = adaptiveGridFor(tree, base + level);
                mapAdaptive(tree, {base + level, 0.5, r}, expected);
                const auto &g = grid.grid();
                std::size_t mismatches = 0;
                for (std::size_t i = 0; i < g.cellCount(); ++i)
                {
                    const auto cell = g.cellAt(i);
                    mismatches += g.occupied(cell) != expected.occupied(expected.cellOf(g.cellCentre(cell))) ? 1 : 0;
                }
                EXPECT_EQ(mismatches, 0u) << "seed " << seed << " level " << level;
                if (level < 3)
                    grid.refine(allNodes(tree), tree.depth());
            }
        }
    }
}  // namespace

TEST(PartitionedGrid, FixedLevelsMatchBruteForce2d)
{
    fixedLevels<2>(0);
}
TEST(PartitionedGrid, FixedLevelsMatchBruteForceInflated2d)
{
    fixedLevels<2>(0.3);
}
TEST(PartitionedGrid, FixedLevelsMatchBruteForce3d)
{
    fixedLevels<3>(0);
}
TEST(PartitionedGrid, AdaptiveLevelsMatchMapAdaptive2d)
{
    adaptiveLevels<2>(0);
}
TEST(PartitionedGrid, AdaptiveLevelsMatchMapAdaptiveInflated2d)
{
    adaptiveLevels<2>(0.2);
}
TEST(PartitionedGrid, AdaptiveLevelsMatchMapAdaptive3d)
{
    adaptiveLevels<3>(0);
}

TEST(PartitionedGrid, PartialRefinementOfTheFixedGridLiesBetweenItsLevels)
{
    // Refining some units frees cells only inside them: coarse (upsampled) >= partial >= fine.
    const PointCloud cloud = test::obstacleCloud<2>(3, 16, 6, 0.3);
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.5));
    const int base = tree.depth() - 2;
    const PartitionedGridOptions options{GridMapping::Fixed, base, 0.5, 0};
    PartitionedGrid<2> coarse(tree, tree.domain(), options), partial = coarse, fine = coarse;
    auto leaves = allNodes(tree);
    fine.refine(leaves, base + 1);
    leaves.resize(leaves.size() / 2);
    EXPECT_GT(partial.refine(leaves, base + 1), 0u);
    EXPECT_GT(partial.refinedUnitCount(), 0u);
    const auto &p = partial.grid();
    ASSERT_EQ(p.dims(), fine.grid().dims());
    std::size_t freed = 0;
    for (std::size_t i = 0; i < p.cellCount(); ++i)
    {
        const auto cell = p.cellAt(i);
        const bool coarseBit = coarse.grid().occupied(coarse.grid().cellOf(p.cellCentre(cell)));
        EXPECT_TRUE(!fine.grid().occupied(cell) || p.occupied(cell));
        EXPECT_TRUE(!p.occupied(cell) || coarseBit);
        freed += coarseBit && !p.occupied(cell) ? 1 : 0;
    }
    EXPECT_GT(freed, 0u);
}

TEST(PartitionedGrid, RefinedUnitCountMatchesTheUnitsMappedDeeper)
{
    // The count is kept as units change depth; recount it from mappedDepth() after refining some
    // units once, some twice and some already at the limit.
    const PointCloud cloud = test::obstacleCloud<2>(3, 16, 6, 0.3);
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.5));
    const int base = tree.depth() - 2;
    PartitionedGrid<2> grid(tree, tree.domain(), {GridMapping::Fixed, base, 0.5, 0});
    const auto recount = [&] {
        std::set<AdaptiveTree<2>::NodeIndex> units;
        for (const auto node : allNodes(tree))
            if (grid.unitOf(node) != AdaptiveTree<2>::kNone && grid.mappedDepth(node) > base)
                units.insert(grid.unitOf(node));
        return units.size();
    };
    auto leaves = allNodes(tree);
    leaves.resize(leaves.size() / 2);
    grid.refine(leaves, base + 1);
    EXPECT_EQ(grid.refinedUnitCount(), recount());
    leaves.resize(leaves.size() / 2);
    grid.refine(leaves, base + 2);
    grid.refine(allNodes(tree), base + 1);
    EXPECT_GT(grid.refinedUnitCount(), 0u);
    EXPECT_EQ(grid.refinedUnitCount(), recount());
}

TEST(PartitionedGrid, BadArgumentsThrowAndChangeNothing)
{
    const PointCloud cloud = test::obstacleCloud<2>(1, 16, 4, 0.5);
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.5));
    const Box<2> region = tree.domain();
    EXPECT_THROW(PartitionedGrid<2>(tree, region, {GridMapping::Adaptive, -1, 1.0, 0}), InvalidArgument);
    EXPECT_THROW(PartitionedGrid<2>(tree, region, {GridMapping::Adaptive, -1, 0.5, -1}), InvalidArgument);
    EXPECT_THROW(PartitionedGrid<2>(tree, region, {GridMapping::Fixed, 40, 0.5, 0}), InvalidArgument);
    EXPECT_THROW(PartitionedGrid<2>(tree, Box<2>(Eigen::Vector2d(-40, -40), Eigen::Vector2d(-50, -50))), InvalidArgument);
    EXPECT_THROW(PartitionedGrid<2>(tree, Box<2>(Eigen::Vector2d(0, 0), Eigen::Vector2d(std::nan(""), 3))), InvalidArgument);
    // A region past the tree's domain is space no scan has seen: all free.
    const PartitionedGrid<2> unseen(tree, Box<2>(Eigen::Vector2d(-50, -50), Eigen::Vector2d(-40, -40)));
    EXPECT_GT(unseen.grid().cellCount(), 0u);
    EXPECT_EQ(unseen.grid().occupiedCount(), 0u);
    PartitionedGrid<2> grid(tree, region, {GridMapping::Fixed, tree.depth() - 1, 0.5, 0});
    const OccupancyGrid<2> before = grid.grid();
    // The root is above the base depth: it belongs to no unit.
    const std::vector<AdaptiveTree<2>::NodeIndex> bad{tree.root()};
    EXPECT_THROW(grid.refine(bad, tree.depth()), InvalidArgument);
    EXPECT_EQ(grid.grid(), before);
    EXPECT_EQ(grid.refinedUnitCount(), 0u);
}

TEST(PartitionedGrid, InflationFarBeyondTheMapStaysBounded)
{
    // A fuzzing run found a map 0.1 m across, leaves of 2^-13 of it and an inflation of 2.9 m:
    // each point marked (2r/s)^2, about 10^7 cells, nearly all off the map, and one query took
    // minutes. Marks are clipped to the tree's cells now; every cell is occupied, as it must be
    // (the whole map lies within the inflation of its points).
    PointCloud cloud;
    for (int i = 0; i < 9; ++i)
        cloud.points.emplace_back(-69.27 + 0.01 * (i % 3), -69.27 + 0.03 * (i / 3), 0.0);
    const AdaptiveTree<2> tree(cloud, TreeResolution::depth(13));
    for (const GridMapping mapping : {GridMapping::Fixed, GridMapping::Adaptive})
    {
        PartitionedGridOptions options;
        options.mapping = mapping;
        options.depth = 6;
        options.inflation = 2.9;
        const PartitionedGrid<2> grid(tree, tree.domain(), options);
        EXPECT_EQ(grid.grid().occupiedCount(), grid.grid().cellCount());
    }
    // The same through OccupancyGrid::markCellsWithin: a radius far beyond the grid fills it.
    OccupancyGrid<2> small({8, 8}, 0.01, Eigen::Vector2d::Zero());
    small.markCellsWithin(Eigen::Vector2d(0.04, 0.04), 1e6);
    EXPECT_EQ(small.occupiedCount(), small.cellCount());
}

namespace
{
    /// A grid over a part of the map is the matching window of the grid over all of it: the
    /// units too far from the part to draw in it are left out, and no cell of it changes. Regions
    /// inside the points' box, across its edge and beyond it; base grids and fully refined ones.
    template <int D>
    void subRegionsAreWindowsOfTheWholeGrid()
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        const PointCloud cloud = test::obstacleCloud<D>(11, D == 2 ? 20.0 : 8.0, D == 2 ? 12 : 40, D == 2 ? 0.1 : 0.2);
        const AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(0.1));
        const Box<D> whole(Vector(tree.domain().min() - tree.domain().sizes()),
                           Vector(tree.domain().max() + tree.domain().sizes()));
        const Vector lo = cloud.bounds().min.head<D>(), span = cloud.bounds().max.head<D>() - lo;
        const std::vector<Box<D>> parts{Box<D>(Vector(lo + 0.3 * span), Vector(lo + 0.5 * span)),
                                        Box<D>(Vector(lo + 0.6 * span), Vector(lo + 1.1 * span)),
                                        Box<D>(Vector(lo - 0.2 * span), Vector(lo + 0.15 * span))};
        for (const GridMapping mapping : {GridMapping::Fixed, GridMapping::Adaptive})
            for (const double inflation : {0.0, 0.3, 1.2})
            {
                PartitionedGridOptions options;
                options.mapping = mapping;
                options.depth = tree.depth() - 2;
                options.inflation = inflation;
                PartitionedGrid<D> full(tree, whole, options);
                std::vector<PartitionedGrid<D>> windows;
                for (const Box<D> &part : parts)
                    windows.emplace_back(tree, part, options);
                for (int round = 0; round < 2; ++round)
                {
                    for (std::size_t k = 0; k < windows.size(); ++k)
                    {
                        const OccupancyGrid<D> &w = windows[k].grid(), &f = full.grid();
                        ASSERT_EQ(w.cellSize(), f.cellSize());
                        std::size_t occupied = 0;
                        for (std::size_t i = 0; i < w.cellCount(); ++i)
                        {
                            const auto cell = w.cellAt(i);
                            const bool expected = f.occupied(f.cellOf(w.cellCentre(cell)));
                            ASSERT_EQ(w.occupied(cell), expected) << gridMappingName(mapping) << " inflation " << inflation
                                                                  << " part " << k << " round " << round << " cell " << i;
                            occupied += expected ? 1 : 0;
                        }
                        if (k < 2)
                        {
                            EXPECT_GT(occupied, 0u) << "part " << k << " holds obstacles";
                        }
                    }
                    // Every unit one level deeper, in all of them.
                    std::vector<typename AdaptiveTree<D>::NodeIndex> leaves;
                    tree.forEachLeaf([&](auto leaf) { leaves.push_back(leaf); });
                    full.refine(leaves, tree.depth());
                    for (PartitionedGrid<D> &w : windows)
                        w.refine(leaves, tree.depth());
                }
            }
    }
}  // namespace

TEST(PartitionedGrid, SubRegionsAreWindowsOfTheWholeGrid2d)
{
    subRegionsAreWindowsOfTheWholeGrid<2>();
}

TEST(PartitionedGrid, SubRegionsAreWindowsOfTheWholeGrid3d)
{
    subRegionsAreWindowsOfTheWholeGrid<3>();
}
