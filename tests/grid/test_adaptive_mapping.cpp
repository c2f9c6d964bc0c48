// The adaptive mapping: the rule recomputed from the raw points (no tree), and the geometric
// promise that straight moves between free neighbouring cells clear every point by the inflation.

#include "aoctomap/grid/adaptive_mapping.h"

#include "aoctomap/error.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

using namespace aoctomap;

namespace
{
    template <int D>
    PointCloud blobs(unsigned seed, double extent)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, extent);
        std::normal_distribution<double> g(0, 0.3);
        PointCloud cloud;
        for (int b = 0; b < 12; ++b)
        {
            const Point3 c(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
            for (int i = 0; i < 30; ++i)
                cloud.points.emplace_back(std::clamp(c.x() + g(rng), 0.0, extent), std::clamp(c.y() + g(rng), 0.0, extent),
                                          D == 3 ? std::clamp(c.z() + g(rng), 0.0, extent) : 0.0);
        }
        return cloud;
    }

    /// The rule of adaptive_mapping.h, straight from the points.
    template <int D>
    OccupancyGrid<D> ruleFromPoints(const AdaptiveTree<D> &tree, const PointCloud &cloud, int depth, double ratio,
                                    double inflation)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        const double s = tree.cellSize(depth), h = s / 2;
        std::map<std::array<long, D>, std::vector<Vector>> cells;
        for (const Point3 &p3 : cloud.points)
        {
            const Vector p = p3.template head<D>();
            std::array<long, D> c;
            for (int a = 0; a < D; ++a)
                c[a] = std::min<long>((1L << depth) - 1, static_cast<long>(std::floor((p[a] - tree.origin()[a]) / s)));
            cells[c].push_back(p);
        }
        OccupancyGrid<D> grid = adaptiveGridFor(tree, depth);
        for (const auto &[c, points] : cells)
        {
            Vector centre;
            for (int a = 0; a < D; ++a)
                centre[a] = tree.origin()[a] + (c[a] + 0.5) * s;
            std::vector<bool> holds(1 << D);
            std::vector<Eigen::AlignedBox<double, D>> boxes(1 << D);
            std::vector<bool> unsafe(1 << D);
            const double safe = std::min(ratio * h, h - inflation);
            for (const Vector &p : points)
            {
                int q = 0;
                for (int a = 0; a < D; ++a)
                    if (p[a] >= centre[a])
                        q += 1 << a;
                holds[q] = true;
                boxes[q].extend(p);
                double off = 0;
                for (int a = 0; a < D; ++a)
                    off = std::max(off, std::abs(p[a] - centre[a]));
                if (off > safe)
                {
                    unsafe[q] = true;
                    grid.setOccupied(grid.cellOf(p));
                }
            }
            for (int q = 0; q < (1 << D) && inflation > 0; ++q)
                if (unsafe[q])
                    for (std::size_t k = 0; k < grid.cellCount(); ++k)
                    {
                        // Every cell within the inflation of the quadrant's box (all cells tried).
                        const auto cell = grid.cellAt(k);
                        const Vector lo = grid.cellMin(cell);
                        double d2 = 0;
                        for (int a = 0; a < D; ++a)
                        {
                            const double gap = std::max({lo[a] - boxes[q].max()[a], 0.0, boxes[q].min()[a] - lo[a] - s});
                            d2 += gap * gap;
                        }
                        if (d2 <= inflation * inflation)
                            grid.setOccupied(cell);
                    }
            for (int q = 0; q < (1 << D); ++q)
            {
                const int o = (1 << D) - 1 - q;
                if (holds[q] && holds[o])
                {
                    typename OccupancyGrid<D>::Cell corner;
                    for (int a = 0; a < D; ++a)
                        corner[a] = static_cast<int>(c[a]) + ((q >> a) & 1);
                    grid.setOccupied(corner);
                }
            }
        }
        return grid;
    }

    template <int D>
    void check(unsigned seed, int depth, double ratio, double inflation)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        const double extent = 16;
        const PointCloud cloud = blobs<D>(seed, extent);
        const Eigen::AlignedBox<double, D> domain(Vector::Zero(), Vector::Constant(extent));
        AdaptiveTree<D> tree(cloud, TreeResolution::depth(depth), domain);
        OccupancyGrid<D> grid = adaptiveGridFor(tree, depth);
        mapAdaptive(tree, AdaptiveMappingOptions{depth, ratio, inflation}, grid);
        ASSERT_TRUE(grid == ruleFromPoints(tree, cloud, depth, ratio, inflation)) << "seed " << seed;
        // One level above the leaves the children's boxes decide (no pass over the points).
        OccupancyGrid<D> coarser = adaptiveGridFor(tree, depth - 1);
        mapAdaptive(tree, AdaptiveMappingOptions{depth - 1, ratio, inflation}, coarser);
        ASSERT_TRUE(coarser == ruleFromPoints(tree, cloud, depth - 1, ratio, inflation)) << "seed " << seed;

        // Straight moves between free neighbours keep more than the inflation from every point.
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const auto a = grid.cellAt(i);
            if (grid.occupied(a))
                continue;
            for (int axis = 0; axis < D; ++axis)
            {
                auto b = a;
                ++b[axis];
                if (grid.occupied(b))
                    continue;
                const Vector pa = grid.cellCentre(a), pb = grid.cellCentre(b);
                for (const Point3 &p3 : cloud.points)
                {
                    const Vector p = p3.template head<D>();
                    const double t = std::clamp((p - pa).dot(pb - pa) / (pb - pa).squaredNorm(), 0.0, 1.0);
                    ASSERT_GT((pa + t * (pb - pa) - p).norm(), inflation) << "move " << i << " axis " << axis;
                }
            }
        }

        // After refinement the mapping at the deeper level follows the new nodes.
        std::vector<typename AdaptiveTree<D>::NodeIndex> leaves;
        tree.forEachLeaf([&](auto leaf) { leaves.push_back(leaf); });
        tree.subdivide(leaves);
        OccupancyGrid<D> deeper = adaptiveGridFor(tree, depth + 1);
        mapAdaptive(tree, AdaptiveMappingOptions{depth + 1, ratio, inflation}, deeper);
        ASSERT_TRUE(deeper == ruleFromPoints(tree, cloud, depth + 1, ratio, inflation));
    }
}  // namespace

TEST(AdaptiveMapping, RuleAndStraightMoveClearance2D)
{
    for (unsigned seed = 0; seed < 8; ++seed)
        for (double inflation : {0.0, 0.1, 0.3})
            check<2>(seed, 4 + static_cast<int>(seed % 3), 0.5, inflation);
}

TEST(AdaptiveMapping, RuleAndStraightMoveClearance3D)
{
    for (unsigned seed = 0; seed < 4; ++seed)
        for (double inflation : {0.0, 0.2})
            check<3>(seed, 3 + static_cast<int>(seed % 2), 0.4, inflation);
}

TEST(AdaptiveMapping, FreesAtLeastTheFixedGridsFreeSpaceNearObstacleCentres)
{
    // One tight cluster at a cell centre: the fixed grid blocks that cell; the adaptive grid blocks
    // nothing, since all points are safe.
    PointCloud cloud;
    for (int i = 0; i < 20; ++i)
        cloud.points.emplace_back(5.0 + 0.01 * i, 5.0, 0.0);  // cell [4, 6)^2 at depth 3 of 16 m
    const Eigen::AlignedBox2d domain(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(16));
    const AdaptiveTree<2> tree(cloud, TreeResolution::depth(3), domain);
    OccupancyGrid<2> grid = adaptiveGridFor(tree, 3);
    mapAdaptive(tree, AdaptiveMappingOptions{3, 0.5, 0.0}, grid);
    EXPECT_EQ(grid.occupiedCount(), 0u);
    // Inflation 0.9 of h = 1: points 0.1 or more off the centre are unsafe and mark the four cells
    // (boxes [3, 5] and [5, 7] per axis) within 0.9 of them.
    mapAdaptive(tree, AdaptiveMappingOptions{3, 0.5, 0.9}, grid);
    EXPECT_EQ(grid.occupiedCount(), 4u);
}

TEST(AdaptiveMapping, RejectsBadOptions)
{
    PointCloud cloud;
    cloud.points.emplace_back(1, 1, 0);
    const AdaptiveTree<2> tree(cloud, TreeResolution::depth(3));
    OccupancyGrid<2> grid = adaptiveGridFor(tree, 3);
    EXPECT_THROW(mapAdaptive(tree, AdaptiveMappingOptions{3, 1.0, 0.0}, grid), InvalidArgument);
    EXPECT_THROW(mapAdaptive(tree, AdaptiveMappingOptions{3, 0.5, -1.0}, grid), InvalidArgument);
    OccupancyGrid<2> wrong = adaptiveGridFor(tree, 2);
    EXPECT_THROW(mapAdaptive(tree, AdaptiveMappingOptions{3, 0.5, 0.0}, wrong), InvalidArgument);
    EXPECT_THROW(adaptiveGridFor(tree, 9), InvalidArgument);
}
