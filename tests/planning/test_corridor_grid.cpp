// The polish grids against brute force: a free cell of the inflated leaf grid keeps more than the
// inflation from every point, and the corridor leaves free only cells near the path.

#include "planning_support.h"

#include "planning/corridor_grid.h"

#include <gtest/gtest.h>

using namespace aoctomap;

TEST(CorridorGrid, FreeCellsKeepTheInflationAndStayNearThePath)
{
    const double extent = 24, inflation = 0.2, cell = 0.375, halfWidth = 1.5;
    const PointCloud cloud = test::obstacleCloud<2>(3, extent, 12, 0.15);
    const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d(extent, 20.1));
    // A region smaller than the cloud: its top row of cells sticks out and must stay occupied.
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(cell),
                               Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(extent)));
    const OccupancyGrid<2> fine = planning_detail::inflatedLeafGrid<2>(tree, region, cell, inflation);
    std::size_t freeCells = 0;
    for (std::size_t i = 0; i < fine.cellCount(); ++i)
    {
        const auto c = fine.cellAt(i);
        if (fine.occupied(c))
            continue;
        ++freeCells;
        const Eigen::Vector2d lo = fine.cellMin(c), hi = lo + Eigen::Vector2d::Constant(cell);
        ASSERT_TRUE(region.contains(fine.cellCentre(c)));
        for (const Point3 &p : cloud.points)
        {
            // Distance from the point to the cell's box.
            const Eigen::Vector2d q = p.head<2>().cwiseMax(lo).cwiseMin(hi);
            ASSERT_GT((q - p.head<2>()).norm(), inflation) << "cell " << c[0] << "," << c[1];
        }
    }
    EXPECT_GT(freeCells, fine.cellCount() / 3);

    const WorldPath<2> path{Eigen::Vector2d(1, 1), Eigen::Vector2d(20, 3), Eigen::Vector2d(22, 18)};
    OccupancyGrid<2> corridor;
    planning_detail::restrictToCorridor<2>(fine, {&path}, halfWidth, corridor);
    std::size_t open = 0;
    for (std::size_t i = 0; i < corridor.cellCount(); ++i)
    {
        const auto c = corridor.cellAt(i);
        if (corridor.occupied(c))
            continue;
        ++open;
        EXPECT_TRUE(fine.free(c)) << "the corridor frees no obstacle cell";
        double nearest = 1e9;
        for (std::size_t k = 0; k + 1 < path.size(); ++k)
            nearest =
                std::min(nearest, test::bruteSegmentDistance<Eigen::Vector2d>(corridor.cellCentre(c), path[k], path[k + 1]));
        // Boxes around pieces of at most halfWidth: a centre lies within sqrt(2) (halfWidth + piece/2) plus a cell.
        EXPECT_LE(nearest, std::sqrt(2.0) * 1.5 * halfWidth + cell) << "cell " << c[0] << "," << c[1];
    }
    EXPECT_GT(open, 0u);
    EXPECT_LT(open, freeCells);
}
