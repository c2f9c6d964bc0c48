#pragma once
// Search results against the published Moving AI optimal lengths. Tolerances come from the printed
// digits (Scenario*::tolerance); every path found is checked cell by cell on a sample.

#include "aoctomap/io/movingai.h"
#include "aoctomap/search/astar.h"
#include "aoctomap/search/jps.h"
#include "aoctomap/search/movingai_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace aoctomap::test
{
    /// JPS and JPS+ on every problem of a 2D map (path: the .map, its .scen beside it), A* on every
    /// aStarEvery-th (0: none).
    inline void checkMap2D(const std::string &path, std::size_t aStarEvery)
    {
        const OccupancyGrid<2> grid = toOccupancyGrid(readMovingAiMap(path));
        const auto scenarios = readMovingAiScenarios(path + ".scen");
        ASSERT_FALSE(scenarios.empty());
        JumpPointSearch<2> jps;
        JumpPointSearch<2> precomputed({true, JumpScan::Tables});
        AStar<2> astar;
        std::size_t matches = 0;
        for (std::size_t i = 0; i < scenarios.size(); ++i)
        {
            const Scenario2D &s = scenarios[i];
            const SearchResult<2> result = jps.search(grid, {s.startX, s.startY}, {s.goalX, s.goalY});
            ASSERT_TRUE(result.found()) << path << " scenario " << i;
            EXPECT_NEAR(result.cost, s.optimalLength, s.tolerance) << path << " scenario " << i;
            matches += std::abs(result.cost - s.optimalLength) <= s.tolerance;
            const SearchResult<2> plus = precomputed.search(grid, {s.startX, s.startY}, {s.goalX, s.goalY});
            EXPECT_EQ(plus.expanded, result.expanded) << path << " scenario " << i;
            EXPECT_NEAR(plus.cost, result.cost, 1e-9) << path << " scenario " << i;
            if (aStarEvery != 0 && i % aStarEvery == 0)
            {
                const SearchResult<2> reference = astar.search(grid, {s.startX, s.startY}, {s.goalX, s.goalY});
                EXPECT_NEAR(reference.cost, s.optimalLength, s.tolerance) << path << " scenario " << i;
            }
            if (i % 97 == 0)
            {
                EXPECT_TRUE(pathValid<2>(grid, result.path)) << path << " scenario " << i;
            }
        }
        EXPECT_EQ(matches, scenarios.size()) << path;
    }

    /// JPS on every stride-th problem of a 3D map (path: the .3dmap, its .3dscen beside it), A* on
    /// every aStarEvery-th (a multiple of stride; 0: none).
    inline void checkMap3D(const std::string &path, std::size_t stride, std::size_t aStarEvery)
    {
        const OccupancyGrid<3> grid = toOccupancyGrid(readMovingAi3dMap(path));
        const auto scenarios = readMovingAi3dScenarios(path + ".3dscen");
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
            ASSERT_TRUE(result.found()) << path << " scenario " << i;
            EXPECT_NEAR(result.cost, s.optimalLength, s.tolerance) << path << " scenario " << i;
            matches += std::abs(result.cost - s.optimalLength) <= s.tolerance;
            if (aStarEvery != 0 && i % aStarEvery == 0)
            {
                const SearchResult<3> reference = astar.search(grid, start, goal);
                EXPECT_NEAR(reference.cost, s.optimalLength, s.tolerance) << path << " scenario " << i;
            }
            if (i % (stride * 37) == 0)
            {
                EXPECT_TRUE(pathValid<3>(grid, result.path)) << path << " scenario " << i;
            }
        }
        EXPECT_EQ(matches, checked) << path;
    }
}  // namespace aoctomap::test
