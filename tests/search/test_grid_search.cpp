// The shared search vocabulary: heuristic, step rules, endpoint statuses and the stop callback.

#include "aoctomap/search/astar.h"
#include "aoctomap/search/jps.h"

#include "aoctomap/error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace aoctomap;

TEST(GridSearch, OctileDistance)
{
    EXPECT_DOUBLE_EQ((octileDistance<2>({0, 0}, {3, 1})), 2 + std::sqrt(2.0));
    EXPECT_DOUBLE_EQ((octileDistance<3>({0, 0, 0}, {3, 2, 1})), std::sqrt(3.0) + std::sqrt(2.0) + 1);
    EXPECT_DOUBLE_EQ((octileDistance<3>({5, 5, 5}, {5, 5, 5})), 0.0);
}

TEST(GridSearch, DiagonalNeedsBothSideCellsFree2D)
{
    OccupancyGrid<2> grid({3, 3}, 1.0, Eigen::Vector2d::Zero());
    EXPECT_TRUE((stepAllowed<2>(grid, {0, 0}, {1, 1})));
    grid.setOccupied({1, 0});
    EXPECT_FALSE((stepAllowed<2>(grid, {0, 0}, {1, 1})));
    EXPECT_TRUE((stepAllowed<2>(grid, {0, 0}, {0, 1})));
    EXPECT_FALSE((stepAllowed<2>(grid, {0, 0}, {2, 0})));
    EXPECT_FALSE((stepAllowed<2>(grid, {0, 0}, {0, 0})));
    EXPECT_FALSE((stepAllowed<2>(grid, {0, 0}, {-1, 0})));
}

TEST(GridSearch, CornerStepNeedsWholeBoxFree3D)
{
    OccupancyGrid<3> grid({3, 3, 3}, 1.0, Eigen::Vector3d::Zero());
    EXPECT_TRUE((stepAllowed<3>(grid, {0, 0, 0}, {1, 1, 1})));
    grid.setOccupied({0, 1, 1});
    EXPECT_FALSE((stepAllowed<3>(grid, {0, 0, 0}, {1, 1, 1})));
    EXPECT_TRUE((stepAllowed<3>(grid, {0, 0, 0}, {1, 1, 0})));
    EXPECT_FALSE((stepAllowed<3>(grid, {0, 0, 0}, {0, 1, 1})));
}

TEST(GridSearch, NoCornerCuttingDecidesTheCost)
{
    // A wall with its end touching a free diagonal: the path must go round, not through.
    OccupancyGrid<2> grid({3, 2}, 1.0, Eigen::Vector2d::Zero());
    grid.setOccupied({1, 0});
    for (const auto &result : {astarSearch<2>(grid, {0, 0}, {2, 0}), jpsSearch<2>(grid, {0, 0}, {2, 0})})
    {
        ASSERT_TRUE(result.found());
        EXPECT_DOUBLE_EQ(result.cost, 4.0);
        EXPECT_EQ(result.path.size(), 5u);
    }
}

TEST(GridSearch, EndpointStatuses)
{
    OccupancyGrid<2> grid({4, 4}, 1.0, Eigen::Vector2d::Zero());
    grid.setOccupied({1, 1});
    grid.fillBox({2, 0}, {2, 3});
    JumpPointSearch<2> jps;
    AStar<2> astar;
    EXPECT_EQ(jps.search(grid, {-1, 0}, {0, 0}).status, SearchStatus::OutOfBounds);
    EXPECT_EQ(astar.search(grid, {0, 0}, {0, 4}).status, SearchStatus::OutOfBounds);
    EXPECT_EQ(jps.search(grid, {1, 1}, {0, 0}).status, SearchStatus::StartBlocked);
    EXPECT_EQ(astar.search(grid, {0, 0}, {1, 1}).status, SearchStatus::GoalBlocked);
    EXPECT_EQ(jps.search(grid, {0, 0}, {3, 3}).status, SearchStatus::NoPath);
    EXPECT_EQ(astar.search(grid, {0, 0}, {3, 3}).status, SearchStatus::NoPath);
    const SearchResult<2> same = jps.search(grid, {0, 0}, {0, 0});
    ASSERT_TRUE(same.found());
    EXPECT_EQ(same.cost, 0.0);
    EXPECT_EQ(same.path.size(), 1u);
    EXPECT_STREQ(searchStatusName(SearchStatus::GoalBlocked), "goal blocked");
}

TEST(GridSearch, StopCallbackEndsTheSearch)
{
    OccupancyGrid<2> grid({200, 200}, 1.0, Eigen::Vector2d::Zero());
    for (int x = 0; x < 199; x += 2)
        grid.fillBox({x + 1, x % 4 == 0 ? 0 : 1}, {x + 1, x % 4 == 0 ? 198 : 199});
    int polls = 0;
    SearchOptions options;
    options.stopInterval = 4;
    options.stop = [&] {
        return ++polls >= 3;
    };
    EXPECT_EQ(astarSearch<2>(grid, {0, 0}, {198, 199}, options).status, SearchStatus::Stopped);
    EXPECT_EQ(polls, 3);
    polls = 0;
    EXPECT_EQ(jpsSearch<2>(grid, {0, 0}, {198, 199}, options).status, SearchStatus::Stopped);
    EXPECT_EQ(polls, 3);
    options.stop = [] {
        return false;
    };
    EXPECT_TRUE(jpsSearch<2>(grid, {0, 0}, {198, 199}, options).found());
}

TEST(GridSearch, ReusedSearcherAcrossGridSizes)
{
    JumpPointSearch<3> jps;
    AStar<3> astar;
    for (int size = 3; size < 9; ++size)
    {
        OccupancyGrid<3> grid({size, size + 1, size + 2}, 1.0, Eigen::Vector3d::Zero());
        const std::array<int, 3> goal{size - 1, size, size + 1};
        EXPECT_NEAR(jps.search(grid, {0, 0, 0}, goal).cost, octileDistance<3>({0, 0, 0}, goal), 1e-12);
        EXPECT_NEAR(astar.search(grid, {0, 0, 0}, goal).cost, octileDistance<3>({0, 0, 0}, goal), 1e-12);
    }
}

TEST(GridSearch, ExpandJumpPointsRejectsBentSegments)
{
    EXPECT_EQ((expandJumpPoints<2>({{0, 0}, {3, 3}, {3, 5}})).size(), 6u);
    EXPECT_THROW((expandJumpPoints<2>({{0, 0}, {3, 1}})), InvalidArgument);
}
