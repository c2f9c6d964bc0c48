// JPS (2D: also with precomputed jumps) and A* against the published Moving AI optimal lengths, on
// tests/data's maps: whole scenario files for three 2D maps (dao, maze, street) and the small 3D
// map. Every staged map of the full set is the long suite's (tests/long/test_movingai_long.cpp).

#include "search/movingai_checks.h"
#include "test_support.h"

#include <gtest/gtest.h>

using namespace aoctomap;

TEST(MovingAiOptimal, DaoDen312dAllScenarios)
{
    test::checkMap2D(test::dataPath("movingai2d/dao/den312d.map"), 1);
}

TEST(MovingAiOptimal, MazeAllScenarios)
{
    test::checkMap2D(test::dataPath("movingai2d/maze/maze512-32-9.map"), 0);
}

TEST(MovingAiOptimal, StreetBostonAllScenarios)
{
    test::checkMap2D(test::dataPath("movingai2d/street/Boston_0_256.map"), 1);
}

TEST(MovingAiOptimal, Simple3dAllScenarios)
{
    test::checkMap3D(test::dataPath("movingai3d/Simple.3dmap"), 1, 10);
}
