#include "aoctomap/grid/occupancy_grid.h"

#include "aoctomap/error.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace aoctomap;

TEST(OccupancyGrid, SetGetAgainstASetOfCells3D)
{
    const OccupancyGrid<3>::Cell dims{70, 5, 3};
    OccupancyGrid<3> grid(dims, 0.5, Eigen::Vector3d(-1, 2, 0));
    std::set<std::array<int, 3>> reference;
    std::mt19937 rng(3);
    for (int i = 0; i < 400; ++i)
    {
        const std::array<int, 3> c{int(rng() % 70), int(rng() % 5), int(rng() % 3)};
        const bool value = rng() % 3 != 0;
        grid.setOccupied(c, value);
        if (value)
            reference.insert(c);
        else
            reference.erase(c);
    }
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 70; ++x)
                ASSERT_EQ(grid.occupied({x, y, z}), reference.count({x, y, z}) > 0);
    EXPECT_EQ(grid.occupiedCount(), reference.size());
    EXPECT_TRUE(grid.occupied({-1, 0, 0}));
    EXPECT_TRUE(grid.occupied({70, 0, 0}));
    EXPECT_TRUE(grid.occupied({0, 0, 3}));
}

TEST(OccupancyGrid, RowsArePaddedWithOccupiedBits)
{
    OccupancyGrid<2> grid({70, 2}, 1.0, Eigen::Vector2d::Zero());
    EXPECT_EQ(grid.wordsPerRow(), 2u);
    const std::uint64_t *row = grid.rowWords({0, 1});
    EXPECT_EQ(row[0], 0u);
    EXPECT_EQ(row[1], ~std::uint64_t{0} << 6);
    EXPECT_EQ(grid.occupiedCount(), 0u);
}

TEST(OccupancyGrid, CoordinatesAndIndices)
{
    OccupancyGrid<2> grid({10, 4}, 0.25, Eigen::Vector2d(1, -1));
    EXPECT_EQ(grid.cellOf(Eigen::Vector2d(1.0, -1.0)), (OccupancyGrid<2>::Cell{0, 0}));
    EXPECT_EQ(grid.cellOf(Eigen::Vector2d(1.99, -0.01)), (OccupancyGrid<2>::Cell{3, 3}));
    EXPECT_EQ(grid.cellOf(Eigen::Vector2d(0.9, 0)), (OccupancyGrid<2>::Cell{-1, 4}));
    EXPECT_TRUE(grid.cellCentre({1, 2}).isApprox(Eigen::Vector2d(1.375, -0.375)));
    for (std::size_t i = 0; i < grid.cellCount(); ++i)
        ASSERT_EQ(grid.linearIndex(grid.cellAt(i)), i);
    grid.fillBox({-3, 1}, {2, 2});
    EXPECT_EQ(grid.occupiedCount(), 6u);
}

TEST(OccupancyGrid, RejectsBadSizes)
{
    EXPECT_THROW(OccupancyGrid<2>({0, 3}, 1.0, Eigen::Vector2d::Zero()), InvalidArgument);
    EXPECT_THROW(OccupancyGrid<2>({3, 3}, 0.0, Eigen::Vector2d::Zero()), InvalidArgument);
    EXPECT_THROW(OccupancyGrid<2>({3, 3}, std::nan(""), Eigen::Vector2d::Zero()), InvalidArgument);
    EXPECT_THROW(OccupancyGrid<3>({100000, 100000, 100000}, 1.0, Eigen::Vector3d::Zero()), InvalidArgument);
}
