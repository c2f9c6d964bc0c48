// Fixed mapping against brute force: every cell, every point.

#include "aoctomap/grid/grid_mapping.h"

#include "aoctomap/error.h"

#include <gtest/gtest.h>

#include <random>

using namespace aoctomap;

namespace
{
    template <int D>
    void checkAgainstBruteForce(unsigned seed, double cellSize, double inflation, int depth, double extent = 10)
    {
        using Vector = typename AdaptiveTree<D>::Vector;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, extent);
        PointCloud cloud;
        for (int i = 0; i < 400; ++i)
            cloud.points.emplace_back(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
        // Points exactly on cell faces too.
        cloud.points.emplace_back(cellSize * 3, cellSize * 2, D == 3 ? cellSize : 0.0);
        const Eigen::AlignedBox<double, D> region(Vector::Zero(), Vector::Constant(extent));
        const AdaptiveTree<D> tree(cloud, TreeResolution::depth(depth), region);
        OccupancyGrid<D> grid = emptyGridOver<D>(region, cellSize);
        mapFixed(tree, inflation, grid);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const auto cell = grid.cellAt(i);
            const Vector lo = grid.cellMin(cell);
            bool expected = false;
            for (const Point3 &p3 : cloud.points)
            {
                const Vector p = p3.template head<D>();
                if (inflation == 0)
                {
                    bool inside = true;
                    for (int axis = 0; axis < D; ++axis)
                        inside = inside && p[axis] >= lo[axis] && p[axis] < lo[axis] + cellSize;
                    expected = expected || inside;
                }
                else
                {
                    double d2 = 0;
                    for (int axis = 0; axis < D; ++axis)
                    {
                        const double gap = std::max({lo[axis] - p[axis], 0.0, p[axis] - (lo[axis] + cellSize)});
                        d2 += gap * gap;
                    }
                    expected = expected || d2 <= inflation * inflation;
                }
            }
            ASSERT_EQ(grid.occupied(cell), expected) << "cell " << i << " seed " << seed;
        }
    }
}  // namespace

TEST(FixedMapping, MatchesBruteForce2D)
{
    for (unsigned seed = 0; seed < 5; ++seed)
        for (double inflation : {0.0, 0.3, 1.1})
            for (int depth : {2, 5, 8})
                checkAgainstBruteForce<2>(seed, 0.5, inflation, depth);
}

TEST(FixedMapping, MatchesBruteForce3D)
{
    for (unsigned seed = 0; seed < 3; ++seed)
        for (double inflation : {0.0, 0.45})
            for (int depth : {3, 6})
                checkAgainstBruteForce<3>(seed, 0.8, inflation, depth);
}

TEST(FixedMapping, GridOnTheTreesOwnCells)
{
    // Cell 0.5 = 8 / 2^4: the tree's depth-4 cells, read off the nodes (and a shallower tree,
    // where the points decide).
    for (unsigned seed = 0; seed < 4; ++seed)
        for (int depth : {2, 4, 6})
        {
            checkAgainstBruteForce<2>(seed, 0.5, 0.0, depth, 8.0);
            checkAgainstBruteForce<3>(seed, 0.5, 0.0, depth, 8.0);
        }
}

TEST(FixedMapping, RejectsBadArguments)
{
    const AdaptiveTree<2> tree;
    OccupancyGrid<2> grid({4, 4}, 1.0, Eigen::Vector2d::Zero());
    EXPECT_THROW(mapFixed(tree, -1.0, grid), InvalidArgument);
    EXPECT_THROW(emptyGridOver<2>(Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()), 0.0), InvalidArgument);
}
