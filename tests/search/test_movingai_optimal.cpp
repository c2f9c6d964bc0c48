// JPS (2D: also with precomputed jumps) and A* against the published Moving AI optimal lengths (../shared/data; skipped without
// it). Tolerances come from the printed digits (Scenario*::tolerance). Whole scenario files for
// three 2D maps (dao, maze, street) and the small 3D map; every 1000th problem of a Warframe map
// (its hard problems take seconds each on an 89-million-voxel grid), the rest through the CLI
// (aoctomap movingai --every K).

#include "aoctomap/search/astar.h"
#include "aoctomap/search/jps.h"
#include "aoctomap/search/movingai_grid.h"

#include "test_support.h"

#include <gtest/gtest.h>

using namespace aoctomap;

namespace
{
    void checkMap2D(const std::string &name, bool withAStar)
    {
        const OccupancyGrid<2> grid = toOccupancyGrid(readMovingAiMap(test::dataPath(name)));
        const auto scenarios = readMovingAiScenarios(test::dataPath(name + ".scen"));
        ASSERT_FALSE(scenarios.empty());
        JumpPointSearch<2> jps;
        JumpPointSearch<2> precomputed;
        precomputed.setPrecomputedJumps(true);
        AStar<2> astar;
        std::size_t matches = 0;
        for (std::size_t i = 0; i < scenarios.size(); ++i)
        {
            const Scenario2D &s = scenarios[i];
            const SearchResult<2> result = jps.search(grid, {s.startX, s.startY}, {s.goalX, s.goalY});
            ASSERT_TRUE(result.found()) << name << " scenario " << i;
            EXPECT_NEAR(result.cost, s.optimalLength, s.tolerance) << name << " scenario " << i;
            matches += std::abs(result.cost - s.optimalLength) <= s.tolerance;
            const SearchResult<2> plus = precomputed.search(grid, {s.startX, s.startY}, {s.goalX, s.goalY});
            EXPECT_EQ(plus.expanded, result.expanded) << name << " scenario " << i;
            EXPECT_NEAR(plus.cost, result.cost, 1e-9) << name << " scenario " << i;
            if (withAStar)
            {
                const SearchResult<2> reference = astar.search(grid, {s.startX, s.startY}, {s.goalX, s.goalY});
                EXPECT_NEAR(reference.cost, s.optimalLength, s.tolerance) << name << " scenario " << i;
            }
            if (i % 97 == 0)
            {
                EXPECT_TRUE(pathValid<2>(grid, result.path)) << name << " scenario " << i;
            }
        }
        EXPECT_EQ(matches, scenarios.size()) << name;
    }

    void checkMap3D(const std::string &name, std::size_t stride, bool withAStar)
    {
        const OccupancyGrid<3> grid = toOccupancyGrid(readMovingAi3dMap(test::dataPath(name)));
        const auto scenarios = readMovingAi3dScenarios(test::dataPath(name + ".3dscen"));
        ASSERT_FALSE(scenarios.empty());
        JumpPointSearch<3> jps;
        AStar<3> astar;
        std::size_t checked = 0;
        std::size_t matches = 0;
        for (std::size_t i = 0; i < scenarios.size(); i += stride)
        {
            const Scenario3D &s = scenarios[i];
            const std::array<int, 3> start{s.startX, s.startY, s.startZ};
            const std::array<int, 3> goal{s.goalX, s.goalY, s.goalZ};
            const SearchResult<3> result = jps.search(grid, start, goal);
            ++checked;
            ASSERT_TRUE(result.found()) << name << " scenario " << i;
            EXPECT_NEAR(result.cost, s.optimalLength, s.tolerance) << name << " scenario " << i;
            matches += std::abs(result.cost - s.optimalLength) <= s.tolerance;
            if (withAStar && i % (stride * 10) == 0)
            {
                const SearchResult<3> reference = astar.search(grid, start, goal);
                EXPECT_NEAR(reference.cost, s.optimalLength, s.tolerance) << name << " scenario " << i;
            }
            if (i % (stride * 37) == 0)
            {
                EXPECT_TRUE(pathValid<3>(grid, result.path)) << name << " scenario " << i;
            }
        }
        EXPECT_EQ(matches, checked) << name;
    }
}  // namespace

TEST(MovingAiOptimal, DaoDen312dAllScenarios)
{
    AOCTOMAP_REQUIRE_DATA("movingai2d/dao/den312d.map");
    checkMap2D("movingai2d/dao/den312d.map", true);
}

TEST(MovingAiOptimal, MazeAllScenarios)
{
    AOCTOMAP_REQUIRE_DATA("movingai2d/maze/maze512-32-9.map");
    checkMap2D("movingai2d/maze/maze512-32-9.map", false);
}

TEST(MovingAiOptimal, StreetBostonAllScenarios)
{
    AOCTOMAP_REQUIRE_DATA("movingai2d/street/Boston_0_256.map");
    checkMap2D("movingai2d/street/Boston_0_256.map", true);
}

TEST(MovingAiOptimal, Simple3dAllScenarios)
{
    AOCTOMAP_REQUIRE_DATA("movingai3d/Simple.3dmap");
    checkMap3D("movingai3d/Simple.3dmap", 1, true);
}

TEST(MovingAiOptimal, WarframeA1EvenlySpacedScenarios)
{
    AOCTOMAP_REQUIRE_DATA("movingai3d/A1.3dmap");
    checkMap3D("movingai3d/A1.3dmap", 1000, true);
}
