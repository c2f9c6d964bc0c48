// The claims of the README, checked on the full data set (ctest label `long`): JPS and JPS+ match
// the published optimal length of every staged 2D Moving AI problem (A* on every 10th), and JPS
// matches it on every 10th problem of each Warframe map and of Simple (A* on every 500th).

#include "io/staged_movingai_maps.h"
#include "search/movingai_checks.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <string>

using namespace aoctomap;

namespace
{
    class MovingAiOptimal2dLong : public ::testing::TestWithParam<test::Map2dCase>
    {
    };

    TEST_P(MovingAiOptimal2dLong, JpsAndJpsPlusOnEveryProblem)
    {
        const std::string relative = std::string("movingai2d/") + GetParam().family + "/" + GetParam().file;
        AOCTOMAP_REQUIRE_STAGED(relative);
        test::checkMap2D(test::stagedPath(relative), 10);
    }

    INSTANTIATE_TEST_SUITE_P(Staged, MovingAiOptimal2dLong, ::testing::ValuesIn(test::kMaps2d),
                             [](const auto &param) { return test::caseName(param.param.file); });

    class MovingAiOptimal3dLong : public ::testing::TestWithParam<test::Map3dCase>
    {
    };

    TEST_P(MovingAiOptimal3dLong, JpsOnEveryTenthProblem)
    {
        const std::string relative = std::string("movingai3d/") + GetParam().file;
        AOCTOMAP_REQUIRE_STAGED(relative);
        test::checkMap3D(test::stagedPath(relative), 10, 500);
    }

    INSTANTIATE_TEST_SUITE_P(Staged, MovingAiOptimal3dLong, ::testing::ValuesIn(test::kMaps3d),
                             [](const auto &param) { return test::caseName(param.param.file); });
}  // namespace
