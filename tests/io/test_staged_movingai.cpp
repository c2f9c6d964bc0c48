// The staged Moving AI files against the counts in the data's SOURCES.md: tests/data's copies in
// the default suite, every staged map of the full set in the long suite (test_support.h).

#include "aoctomap/io/movingai.h"

#include "io/staged_movingai_maps.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace aoctomap
{
    namespace
    {
        using test::kMaps2d;
        using test::kMaps3d;
        using test::kProblems3d;
        using test::Map2dCase;
        using test::Map3dCase;

        bool endsWith(const std::string &s, const std::string &suffix)
        {
            return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
        }

        /// Lower bound of any 8-connected path cost (the octile distance).
        double octile2d(int dx, int dy)
        {
            const double a = std::abs(dx);
            const double b = std::abs(dy);
            return std::max(a, b) + (std::sqrt(2.0) - 1.0) * std::min(a, b);
        }

        /// 26-connected analogue: corner moves sqrt(3), edge moves sqrt(2), face moves 1.
        double octile3d(int dx, int dy, int dz)
        {
            std::array<double, 3> d{double(std::abs(dx)), double(std::abs(dy)), double(std::abs(dz))};
            std::sort(d.begin(), d.end(), std::greater<>());
            return (d[0] - d[1]) + std::sqrt(2.0) * (d[1] - d[2]) + std::sqrt(3.0) * d[2];
        }

        class MovingAi2dDataTest : public ::testing::TestWithParam<Map2dCase>
        {
        };

        TEST_P(MovingAi2dDataTest, MapAndScenariosMatchSources)
        {
            const Map2dCase &c = GetParam();
            const std::string relative = std::string("movingai2d/") + c.family + "/" + c.file;
            AOCTOMAP_REQUIRE_STAGED(relative);

            const GridMap2D map = readMovingAiMap(test::stagedPath(relative));
            EXPECT_EQ(map.width, c.width);
            EXPECT_EQ(map.height, c.height);
            ASSERT_EQ(map.blocked.size(), std::size_t(c.width) * std::size_t(c.height));
            EXPECT_EQ(map.passableCount(), c.passable);

            const std::vector<Scenario2D> scenarios = readMovingAiScenarios(test::stagedPath(relative + ".scen"));
            ASSERT_EQ(scenarios.size(), c.problems);

            int minBucket = scenarios.front().bucket;
            int maxBucket = scenarios.front().bucket;
            double minAbsolute = 1.0;
            double maxAbsolute = 0.0;
            std::size_t bad = 0;
            for (std::size_t i = 0; i < scenarios.size(); ++i)
            {
                const Scenario2D &s = scenarios[i];
                minBucket = std::min(minBucket, s.bucket);
                maxBucket = std::max(maxBucket, s.bucket);
                const double absolute = s.tolerance - 1e-8 * s.optimalLength;
                minAbsolute = std::min(minAbsolute, absolute);
                maxAbsolute = std::max(maxAbsolute, absolute);

                const bool sameCell = s.startX == s.goalX && s.startY == s.goalY;
                const bool ok = s.mapWidth == map.width && s.mapHeight == map.height && endsWith(s.map, c.file) &&
                                !map.isBlocked(s.startX, s.startY) && !map.isBlocked(s.goalX, s.goalY) &&
                                s.optimalLength + s.tolerance >= octile2d(s.goalX - s.startX, s.goalY - s.startY) &&
                                sameCell == (s.optimalLength <= s.tolerance) && s.tolerance > 0.0;
                if (!ok && bad++ == 0)
                    ADD_FAILURE() << relative << ".scen problem " << i << ": map " << s.map << " " << s.mapWidth << "x"
                                  << s.mapHeight << ", (" << s.startX << ", " << s.startY << ") -> (" << s.goalX << ", "
                                  << s.goalY << "), length " << s.optimalLength;
            }
            EXPECT_EQ(bad, 0u);
            EXPECT_EQ(minBucket, c.minBucket);
            EXPECT_EQ(maxBucket, c.maxBucket);

            // The tolerance follows the printed precision: the finest digit in the file is the
            // documented one, and fixed-point files use the same digit on every line.
            const double finest = 0.6 * std::pow(10.0, -c.decimals);
            EXPECT_NEAR(minAbsolute, finest, finest * 1e-6);
            if (c.fixedPoint)
            {
                EXPECT_NEAR(maxAbsolute, finest, finest * 1e-6);
            }
        }

        INSTANTIATE_TEST_SUITE_P(Staged, MovingAi2dDataTest, ::testing::ValuesIn(test::stagedCases(kMaps2d)),
                                 [](const auto &param) { return test::caseName(param.param.file); });

        class MovingAi3dDataTest : public ::testing::TestWithParam<Map3dCase>
        {
        };

        TEST_P(MovingAi3dDataTest, MapAndScenariosMatchSources)
        {
            const Map3dCase &c = GetParam();
            const std::string relative = std::string("movingai3d/") + c.file;
            AOCTOMAP_REQUIRE_STAGED(relative);

            const VoxelMap3D map = readMovingAi3dMap(test::stagedPath(relative));
            EXPECT_EQ(map.sizeX, c.sizeX);
            EXPECT_EQ(map.sizeY, c.sizeY);
            EXPECT_EQ(map.sizeZ, c.sizeZ);
            EXPECT_EQ(map.blockedVoxels.size(), c.blocked);
            EXPECT_EQ(map.blockedCount(), c.blocked);  // no voxel is listed twice
            std::size_t unindexed = 0;
            for (const auto &v : map.blockedVoxels)
                unindexed += map.isBlocked(v[0], v[1], v[2]) ? 0 : 1;
            EXPECT_EQ(unindexed, 0u);

            const std::vector<Scenario3D> scenarios = readMovingAi3dScenarios(test::stagedPath(relative + ".3dscen"));
            ASSERT_EQ(scenarios.size(), kProblems3d);
            std::size_t bad = 0;
            for (std::size_t i = 0; i < scenarios.size(); ++i)
            {
                const Scenario3D &s = scenarios[i];
                const double h = octile3d(s.goalX - s.startX, s.goalY - s.startY, s.goalZ - s.startZ);
                // ratio is printed with 3 decimals, so it matches length / h to within 0.0005.
                const bool ok = s.map == c.file && map.inside(s.startX, s.startY, s.startZ) &&
                                map.inside(s.goalX, s.goalY, s.goalZ) && !map.isBlocked(s.startX, s.startY, s.startZ) &&
                                !map.isBlocked(s.goalX, s.goalY, s.goalZ) && h > 0.0 && s.optimalLength + s.tolerance >= h &&
                                std::abs(s.optimalLength / h - s.ratio) <= 0.0005 + 1e-9 &&
                                std::abs(s.tolerance - (6e-9 + 1e-8 * s.optimalLength)) < 1e-15;
                if (!ok && bad++ == 0)
                    ADD_FAILURE() << relative << ".3dscen problem " << i << ": (" << s.startX << ", " << s.startY << ", "
                                  << s.startZ << ") -> (" << s.goalX << ", " << s.goalY << ", " << s.goalZ << "), length "
                                  << s.optimalLength << ", ratio " << s.ratio;
            }
            EXPECT_EQ(bad, 0u);
        }

        INSTANTIATE_TEST_SUITE_P(Staged, MovingAi3dDataTest, ::testing::ValuesIn(test::stagedCases(kMaps3d)),
                                 [](const auto &param) { return test::caseName(param.param.file); });

        // A file staged later without an entry above would otherwise go untested.
        TEST(MovingAiData, EveryStagedFileIsListed)
        {
            AOCTOMAP_REQUIRE_STAGED("movingai2d");
            std::set<std::string> expected;
            for (const Map2dCase &c : test::stagedCases(kMaps2d))
            {
                expected.insert(std::string("movingai2d/") + c.family + "/" + c.file);
                expected.insert(std::string("movingai2d/") + c.family + "/" + c.file + ".scen");
            }
            for (const Map3dCase &c : test::stagedCases(kMaps3d))
            {
                expected.insert(std::string("movingai3d/") + c.file);
                expected.insert(std::string("movingai3d/") + c.file + ".3dscen");
            }
            std::set<std::string> found;
            namespace fs = std::filesystem;
            const fs::path root = fs::path(test::stagedPath("movingai2d")).parent_path();
            for (const char *folder : {"movingai2d", "movingai3d"})
                for (const auto &entry : fs::recursive_directory_iterator(root / folder))
                    if (entry.is_regular_file())
                        found.insert(entry.path().lexically_relative(root).generic_string());
            EXPECT_EQ(found, expected);
        }
    }  // namespace
}  // namespace aoctomap
