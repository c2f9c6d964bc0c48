// Moving AI benchmark readers: the street maps' line ends, malformed inputs with their exact line
// numbers, and the tolerance rule (the staged files against their sources: test_staged_movingai.cpp).

#include "aoctomap/io/movingai.h"

#include "aoctomap/error.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace aoctomap
{
    namespace
    {
        using ::testing::HasSubstr;
        using ::testing::StartsWith;

        struct Failure
        {
            bool thrown = false;
            ParseError::Unit unit = ParseError::Unit::None;
            std::size_t position = 0;
            std::string what;
        };

        template <typename F>
        Failure failureOf(F &&parse)
        {
            try
            {
                parse();
            }
            catch (const ParseError &e)
            {
                return {true, e.unit(), e.position(), e.what()};
            }
            return {};
        }

// Expects `expr` to throw ParseError at 1-based `line` with `phrase` in its message.
#define EXPECT_PARSE_ERROR(expr, line, phrase)                                                                                   \
    do                                                                                                                           \
    {                                                                                                                            \
        const Failure failure_ = failureOf([&] { (void)(expr); });                                                               \
        ASSERT_TRUE(failure_.thrown) << #expr " did not throw ParseError";                                                       \
        EXPECT_EQ(failure_.unit, ParseError::Unit::Line) << failure_.what;                                                       \
        EXPECT_EQ(failure_.position, std::size_t{line}) << failure_.what;                                                        \
        EXPECT_THAT(failure_.what, HasSubstr(phrase));                                                                           \
    } while (0)

        // The street maps end every line with CRLF and Berlin's last row has no line end at all.
        TEST(MovingAiData, StreetMapsWithCrlf)
        {
            const std::string boston = test::slurp(test::dataPath("movingai2d/street/Boston_0_256.map"));
            ASSERT_THAT(boston, StartsWith("type octile\r\nheight 256\r\n"));
            const GridMap2D map = parseMovingAiMap(boston, "Boston_0_256.map");
            EXPECT_EQ(map.width, 256);
            EXPECT_EQ(map.height, 256);
            // First row: 21 cells of '.', then '@'.
            for (int x = 0; x < 21; ++x)
                EXPECT_FALSE(map.isBlocked(x, 0)) << x;
            EXPECT_TRUE(map.isBlocked(21, 0));

            const std::string berlin = test::slurp(test::dataPath("movingai2d/street/Berlin_0_512.map"));
            ASSERT_NE(berlin.find("\r\n"), std::string::npos);
            ASSERT_NE(berlin.back(), '\n');
            EXPECT_EQ(parseMovingAiMap(berlin, "Berlin_0_512.map").passableCount(), 196667u);
        }

        // ---------------------------------------------------------------------------------------
        // .map

        const std::string kHeader = "type octile\nheight 3\nwidth 4\nmap\n";

        TEST(MovingAiMap, OrientationAndTerrain)
        {
            const GridMap2D map = parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n", "t.map");
            ASSERT_EQ(map.width, 3);
            ASSERT_EQ(map.height, 2);
            // x is the column, y the row, (0, 0) the upper-left corner.
            EXPECT_FALSE(map.isBlocked(0, 0));
            EXPECT_TRUE(map.isBlocked(1, 0));
            EXPECT_TRUE(map.isBlocked(2, 0));
            EXPECT_FALSE(map.isBlocked(0, 1));  // G
            EXPECT_FALSE(map.isBlocked(1, 1));  // S
            EXPECT_TRUE(map.isBlocked(2, 1));   // W
            EXPECT_EQ(map.blocked, (std::vector<std::uint8_t>{0, 1, 1, 0, 0, 1}));
            EXPECT_EQ(map.passableCount(), 3u);
            // Outside the map counts as blocked.
            EXPECT_TRUE(map.isBlocked(-1, 0));
            EXPECT_TRUE(map.isBlocked(3, 0));
            EXPECT_TRUE(map.isBlocked(0, 2));
            EXPECT_TRUE(map.isBlocked(0, -1));

            EXPECT_TRUE(parseMovingAiMap("type octile\nheight 1\nwidth 1\nmap\nO\n", "t.map").isBlocked(0, 0));
        }

        TEST(MovingAiMap, HeaderOrderAndLineEnds)
        {
            const GridMap2D crlf = parseMovingAiMap("type octile\r\nwidth 3\r\nheight 2\r\nmap\r\n..@\r\n@..", "t.map");
            EXPECT_EQ(crlf.width, 3);
            EXPECT_EQ(crlf.height, 2);
            EXPECT_EQ(crlf.blocked, (std::vector<std::uint8_t>{0, 0, 1, 1, 0, 0}));
            // Blank lines after the grid are harmless.
            EXPECT_EQ(parseMovingAiMap(kHeader + "....\n....\n....\n\n\n", "t.map").passableCount(), 12u);
        }

        TEST(MovingAiMap, MalformedHeader)
        {
            EXPECT_PARSE_ERROR(parseMovingAiMap("", "e.map"), 1, "e.map:1: file is empty");
            EXPECT_PARSE_ERROR(parseMovingAiMap("....\n....\n", "m.map"), 1, "expected a header line");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type hex\nheight 3\nwidth 4\nmap\n", "m.map"), 1,
                               "expected 'type octile', found 'type hex'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight -3\nwidth 4\nmap\n", "m.map"), 2,
                               "height: expected an integer between 1 and 1048576, found '-3'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight abc\nwidth 4\nmap\n", "m.map"), 2,
                               "height: expected an integer, found 'abc'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 3\nwidth 0\nmap\n", "m.map"), 3,
                               "width: expected an integer between 1 and 1048576, found '0'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 3 4\nwidth 4\nmap\n", "m.map"), 2,
                               "expected 'height <number>'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 3\nheight 3\nwidth 4\nmap\n", "m.map"), 3,
                               "second 'height' line");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 2\nmap\n..\n..\n", "m.map"), 3,
                               "no 'width <W>' line before 'map'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("height 1\nwidth 2\nmap\n..\n", "m.map"), 3,
                               "no 'type octile' line before 'map'");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 4\n", "m.map"), 2, "file ends before the 'map' line");
        }

        TEST(MovingAiMap, MalformedRows)
        {
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + "....\n....\n...\n", "foo.map"), 7,
                               "foo.map:7: row 3 has 3 cells, expected width 4");
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + ".....\n....\n....\n", "m.map"), 5,
                               "row 1 has 5 cells, expected width 4");
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + "....\n.x..\n....\n", "m.map"), 6,
                               "row 2, column 2: unexpected character 'x'");
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + "....\n....\n..\t.\n", "m.map"), 7,
                               "row 3, column 3: unexpected character byte 0x09");
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + "....\n....\n", "m.map"), 6, "file ends after 2 of 3 rows");
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader, "m.map"), 4, "file ends after 0 of 3 rows");
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + "....\n....\n....\n....\n", "m.map"), 8,
                               "expected the end of the file after row 3");
            // A blank line inside the grid is a row of 0 cells, not something to skip.
            EXPECT_PARSE_ERROR(parseMovingAiMap(kHeader + "....\n\n....\n....\n", "m.map"), 6,
                               "row 2 has 0 cells, expected width 4");
        }

        // A header may claim any size up to 2^20 x 2^20; nothing is allocated for cells the text
        // does not hold (a 2^40-cell allocation would throw bad_alloc, not ParseError).
        TEST(MovingAiMap, HugeDeclaredSizeWithoutData)
        {
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 1048576\nwidth 1048576\nmap\n....\n", "h.map"), 5,
                               "row 1 has 4 cells, expected width 1048576");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 1048576\nwidth 4\nmap\n....\n", "h.map"), 5,
                               "file ends after 1 of 1048576 rows");
            EXPECT_PARSE_ERROR(parseMovingAiMap("type octile\nheight 1048577\nwidth 4\nmap\n", "h.map"), 2,
                               "between 1 and 1048576");
        }

        TEST(MovingAiMap, MissingFile)
        {
            const Failure f = failureOf([] { readMovingAiMap(test::tmpPath("no_such_file.map")); });
            ASSERT_TRUE(f.thrown);
            EXPECT_THAT(f.what, HasSubstr("no_such_file.map"));
            EXPECT_THAT(f.what, HasSubstr("cannot open"));
        }

        // ---------------------------------------------------------------------------------------
        // .map.scen

        const std::string kProblem = "0\tmaps/dao/arena.map\t49\t49\t1\t11\t1\t12\t1\n";

        TEST(MovingAiScenarios, ParsesFieldsWithTabsSpacesAndBlankLines)
        {
            const std::vector<Scenario2D> s =
                parseMovingAiScenarios("version 1.0\n\n3 maps/bgmaps/AR0011SR.map 512 512 210 395 87 201 244.95\r\n\n" +
                                           kProblem + "7\tarena2.map\t281\t209\t99\t159\t101\t162\t3.82842712\n\n",
                                       "s.scen");
            ASSERT_EQ(s.size(), 3u);
            EXPECT_EQ(s[0].bucket, 3);
            EXPECT_EQ(s[0].map, "maps/bgmaps/AR0011SR.map");
            EXPECT_EQ(s[0].mapWidth, 512);
            EXPECT_EQ(s[0].mapHeight, 512);
            EXPECT_EQ(s[0].startX, 210);
            EXPECT_EQ(s[0].startY, 395);
            EXPECT_EQ(s[0].goalX, 87);
            EXPECT_EQ(s[0].goalY, 201);
            EXPECT_DOUBLE_EQ(s[0].optimalLength, 244.95);
            EXPECT_NEAR(s[0].tolerance, 0.006 + 244.95e-8, 1e-15);
            EXPECT_EQ(s[1].map, "maps/dao/arena.map");
            EXPECT_DOUBLE_EQ(s[1].optimalLength, 1.0);
            EXPECT_EQ(s[2].bucket, 7);
            EXPECT_EQ(s[2].goalY, 162);
            EXPECT_NEAR(s[2].tolerance, 6e-9 + 3.82842712e-8, 1e-18);

            EXPECT_EQ(parseMovingAiScenarios("version 1\n" + kProblem, "s.scen").size(), 1u);
            EXPECT_TRUE(parseMovingAiScenarios("version 1\n", "s.scen").empty());
            // Files from before the version line start with the first problem.
            EXPECT_EQ(parseMovingAiScenarios(kProblem + kProblem, "s.scen").size(), 2u);
        }

        TEST(MovingAiScenarios, Malformed)
        {
            const std::string v = "version 1\n";
            EXPECT_PARSE_ERROR(parseMovingAiScenarios("", "x.scen"), 1, "file is empty");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios("hello world\n" + kProblem, "x.scen"), 1,
                               "expected the header 'version 1', found 'hello world'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios("version 2\n" + kProblem, "x.scen"), 1,
                               "expected 'version 1' or 'version 1.0', found 'version 2'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + kProblem + "0\tarena.map\t49\t49\t1\t11\t1\n", "x.scen"), 3,
                               "x.scen:3: expected 9 fields, found 7");
            // Skipped blank lines still count for the line number.
            EXPECT_PARSE_ERROR(
                parseMovingAiScenarios(v + "\n" + kProblem + "\n\n" + kProblem + "0 a 49 49 1 1 1 1 1 9\n", "x.scen"), 7,
                "expected 9 fields, found 10");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\ta\t1\t12\t1\n", "x.scen"), 2,
                               "start y: expected an integer, found 'a'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\t11\t1.5\t12\t1\n", "x.scen"), 2,
                               "goal x: expected an integer, found '1.5'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "b\tarena.map\t49\t49\t1\t11\t1\t12\t1\n", "x.scen"), 2,
                               "bucket: expected an integer, found 'b'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t0\t49\t1\t11\t1\t12\t1\n", "x.scen"), 2,
                               "map width: expected an integer between 1 and 1048576, found '0'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\t11\t49\t12\t1\n", "x.scen"), 2,
                               "goal (49, 12) lies outside the 49 x 49 map");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t40\t49\t-1\t11\t1\t12\t1\n", "x.scen"), 2,
                               "start (-1, 11) lies outside the 40 x 49 map");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t30\t1\t30\t1\t12\t1\n", "x.scen"), 2,
                               "start (1, 30) lies outside the 49 x 30 map");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\t11\t1\t12\tnan\n", "x.scen"), 2,
                               "optimal length: expected a finite number >= 0, found 'nan'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\t11\t1\t12\tinf\n", "x.scen"), 2,
                               "optimal length: expected a finite number >= 0, found 'inf'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\t11\t1\t12\t-2.5\n", "x.scen"), 2,
                               "optimal length: expected a finite number >= 0, found '-2.5'");
            EXPECT_PARSE_ERROR(parseMovingAiScenarios(v + "0\tarena.map\t49\t49\t1\t11\t1\t12\t1.2.3\n", "x.scen"), 2,
                               "optimal length: expected a number, found '1.2.3'");
        }

        // ---------------------------------------------------------------------------------------
        // .3dmap

        TEST(MovingAi3dMap, SparseVoxelsAndLookup)
        {
            const VoxelMap3D map = parseMovingAi3dMap("voxel 4 3 2\n0 0 0\n3 2 1\n\n1 1 1\n", "t.3dmap");
            EXPECT_EQ(map.sizeX, 4);
            EXPECT_EQ(map.sizeY, 3);
            EXPECT_EQ(map.sizeZ, 2);
            ASSERT_EQ(map.blockedVoxels.size(), 3u);
            EXPECT_EQ(map.blockedVoxels[1], (std::array<int, 3>{3, 2, 1}));
            int blocked = 0;
            for (int z = 0; z < 2; ++z)
                for (int y = 0; y < 3; ++y)
                    for (int x = 0; x < 4; ++x)
                        blocked += map.isBlocked(x, y, z) ? 1 : 0;
            EXPECT_EQ(blocked, 3);
            EXPECT_TRUE(map.isBlocked(3, 2, 1));
            EXPECT_FALSE(map.isBlocked(2, 2, 1));
            EXPECT_TRUE(map.isBlocked(4, 0, 0));   // outside
            EXPECT_TRUE(map.isBlocked(0, 0, -1));  // outside

            const VoxelMap3D twice = parseMovingAi3dMap("voxel 2 2 2\n1 0 1\n1 0 1\n", "t.3dmap");
            EXPECT_EQ(twice.blockedVoxels.size(), 2u);
            EXPECT_EQ(twice.blockedCount(), 1u);

            EXPECT_EQ(parseMovingAi3dMap("voxel 5 5 5\n", "t.3dmap").blockedCount(), 0u);
        }

        // The largest accepted grid (2^60 voxels) stays a list of the voxels the file names.
        TEST(MovingAi3dMap, LargestGridStaysSparse)
        {
            const VoxelMap3D map =
                parseMovingAi3dMap("voxel 1048576 1048576 1048576\n1048575 1048575 1048575\n0 0 7\n", "big.3dmap");
            EXPECT_EQ(map.blockedCount(), 2u);
            EXPECT_TRUE(map.isBlocked(1048575, 1048575, 1048575));
            EXPECT_TRUE(map.isBlocked(0, 0, 7));
            EXPECT_FALSE(map.isBlocked(1048575, 1048575, 1048574));
            EXPECT_FALSE(map.isBlocked(7, 0, 0));
        }

        TEST(MovingAi3dMap, Malformed)
        {
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("", "x.3dmap"), 1, "file is empty");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 100000000 100000000 100000000\n0 0 0\n", "x.3dmap"), 1,
                               "grid size must be between 1 and 1048576 voxels per axis, found 100000000 x "
                               "100000000 x 100000000");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 10 0 10\n", "x.3dmap"), 1, "found 10 x 0 x 10");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 10 10\n", "x.3dmap"), 1,
                               "expected the header 'voxel <X> <Y> <Z>', found 'voxel 10 10'");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("1 2 3\n", "x.3dmap"), 1, "expected the header 'voxel <X> <Y> <Z>'");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 10 ten 10\n", "x.3dmap"), 1,
                               "grid size y: expected an integer, found 'ten'");

            const Failure f =
                failureOf([] { parseMovingAi3dMap("voxel 256 256 128\n1 2 3\n\n4 5 6\n12 3 400\n7 7 7\n", "x.3dmap"); });
            ASSERT_TRUE(f.thrown);
            EXPECT_EQ(f.position, 5u);
            EXPECT_EQ(f.what, "x.3dmap:5: voxel (12, 3, 400) outside the 256 x 256 x 128 grid");

            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 8 8\n-1 0 0\n", "x.3dmap"), 2,
                               "voxel (-1, 0, 0) outside the 8 x 8 x 8 grid");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 9 10\n7 8 9\n8 0 0\n", "x.3dmap"), 3,
                               "voxel (8, 0, 0) outside the 8 x 9 x 10 grid");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 9 10\n0 9 0\n", "x.3dmap"), 2, "voxel (0, 9, 0) outside");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 9 10\n0 0 10\n", "x.3dmap"), 2, "voxel (0, 0, 10) outside");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 8 8\n1 2 3\n1 2\n", "x.3dmap"), 3,
                               "expected a blocked voxel 'x y z', found 2 fields");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 8 8\n1 2 3 4\n", "x.3dmap"), 2,
                               "expected a blocked voxel 'x y z', found 4 fields");
            EXPECT_PARSE_ERROR(parseMovingAi3dMap("voxel 8 8 8\n1 2 q\n", "x.3dmap"), 2,
                               "voxel z: expected an integer, found 'q'");
        }

        TEST(MovingAi3dMap, RebuildIndexRejectsInconsistentMaps)
        {
            VoxelMap3D map;
            map.sizeX = map.sizeY = map.sizeZ = 4;
            map.blockedVoxels = {{1, 2, 3}};
            map.rebuildIndex();
            EXPECT_TRUE(map.isBlocked(1, 2, 3));
            map.blockedVoxels.push_back({4, 0, 0});
            EXPECT_THROW(map.rebuildIndex(), InvalidArgument);
            map.blockedVoxels.pop_back();
            map.sizeZ = 0;
            EXPECT_THROW(map.rebuildIndex(), InvalidArgument);
        }

        // ---------------------------------------------------------------------------------------
        // .3dmap.3dscen

        const std::string kProblem3d = "56 76 52 48 85 45 15.31710829 1.054\n";

        TEST(MovingAi3dScenarios, ParsesFields)
        {
            const std::vector<Scenario3D> s = parseMovingAi3dScenarios(
                "version 1\nSimple.3dmap\n" + kProblem3d + "\n59 57 55 52 55 17 12.04915910 1.042\n", "t.3dscen");
            ASSERT_EQ(s.size(), 2u);
            EXPECT_EQ(s[0].map, "Simple.3dmap");
            EXPECT_EQ(s[0].startX, 56);
            EXPECT_EQ(s[0].startY, 76);
            EXPECT_EQ(s[0].startZ, 52);
            EXPECT_EQ(s[0].goalX, 48);
            EXPECT_EQ(s[0].goalY, 85);
            EXPECT_EQ(s[0].goalZ, 45);
            EXPECT_DOUBLE_EQ(s[0].optimalLength, 15.31710829);
            EXPECT_DOUBLE_EQ(s[0].ratio, 1.054);
            EXPECT_NEAR(s[0].tolerance, 6e-9 + 15.31710829e-8, 1e-18);
            EXPECT_EQ(s[1].map, "Simple.3dmap");
            EXPECT_EQ(s[1].goalZ, 17);

            EXPECT_TRUE(parseMovingAi3dScenarios("version 1\r\nA1.3dmap\r\n", "t.3dscen").empty());
        }

        TEST(MovingAi3dScenarios, Malformed)
        {
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios("", "x.3dscen"), 1, "file is empty, expected 'version 1'");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios("Simple.3dmap\n" + kProblem3d, "x.3dscen"), 1,
                               "expected 'version 1', found 'Simple.3dmap'");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios("version 1\n" + kProblem3d, "x.3dscen"), 2,
                               "expected the map file name after the version line, found 8 fields");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios("version 1\n", "x.3dscen"), 1, "file ends before the map file name line");

            const std::string head = "version 1\nSimple.3dmap\n";
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios(head + kProblem3d + "56 76 52 48 85 45 15.3\n", "x.3dscen"), 4,
                               "x.3dscen:4: expected 8 fields, found 7");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios(head + "56 76 -1 48 85 45 15.31710829 1.054\n", "x.3dscen"), 3,
                               "start z: expected an integer between 0 and 1048575, found '-1'");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios(head + "56 76 52 4x 85 45 15.31710829 1.054\n", "x.3dscen"), 3,
                               "goal x: expected an integer, found '4x'");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios(head + "56 76 52 48 85 45 NaN 1.054\n", "x.3dscen"), 3,
                               "optimal length: expected a finite number >= 0, found 'NaN'");
            EXPECT_PARSE_ERROR(parseMovingAi3dScenarios(head + "56 76 52 48 85 45 15.31710829 -inf\n", "x.3dscen"), 3,
                               "ratio: expected a finite number >= 0, found '-inf'");
        }

        // ---------------------------------------------------------------------------------------
        // scenarioTolerance

        void expectTolerance(const char *token, double length, double expected)
        {
            EXPECT_NEAR(scenarioTolerance(token, length), expected, expected * 1e-12) << token;
        }

        TEST(MovingAiTolerance, FollowsPrintedPrecision)
        {
            // bg512: 2 decimals.
            expectTolerance("244.95", 244.95, 0.006 + 244.95e-8);
            // Older files: 6 significant digits, trailing zeros dropped.
            expectTolerance("1012.34", 1012.34, 0.006 + 1012.34e-8);
            expectTolerance("3.41421", 3.41421, 6e-6 + 3.41421e-8);
            expectTolerance("127.87", 127.87, 0.006 + 127.87e-8);
            // Newer files: 8 decimals.
            expectTolerance("3.41421356", 3.41421356, 6e-9 + 3.41421356e-8);
            // Integers only come from the 6-significant-digit files: "6" is 6.00000.
            expectTolerance("6", 6.0, 6e-6 + 6e-8);
            expectTolerance("1393", 1393.0, 0.006 + 1393e-8);
            expectTolerance("0", 0.0, 6e-6);
            expectTolerance("1234567", 1234567.0, 0.6 + 1234567e-8);
            // %g switches to an exponent for large values.
            expectTolerance("1.23457e+06", 1.23457e6, 6.0 + 1.23457e6 * 1e-8);
            expectTolerance("1e+06", 1e6, 6.0 + 1e6 * 1e-8);
        }

        TEST(MovingAiTolerance, AcceptsRoundingRejectsCornerCutting)
        {
            const auto within = [](const char *token, double exact) {
                double printed = std::stod(token);
                return std::abs(exact - printed) <= scenarioTolerance(token, printed);
            };
            const double r2 = std::sqrt(2.0);
            EXPECT_TRUE(within("3.41421", 2.0 + r2));
            EXPECT_TRUE(within("3.41421356", 2.0 + r2));
            EXPECT_TRUE(within("244.25", 100.0 + 102.0 * r2));  // 244.24978
            // 83 + 114 sqrt(2) = 244.22034 is another path cost 0.03 away: not a rounding of 244.25.
            EXPECT_FALSE(within("244.25", 83.0 + 114.0 * r2));
            // The 8-decimal files were computed as if sqrt(2) were 1.41421356: 1000 diagonal
            // moves come out 2.4e-6 short, which only the relative part absorbs.
            EXPECT_TRUE(within("1424.21356000", 10.0 + 1000.0 * r2));
            EXPECT_GT(std::abs(1424.21356 - (10.0 + 1000.0 * r2)), 6e-9);
            // Cutting one corner turns 2 straight moves into one diagonal.
            EXPECT_FALSE(within("2", r2));
            EXPECT_FALSE(within("2.00000000", r2));
            EXPECT_FALSE(within("6", 4.0 + r2));
        }

        TEST(MovingAiTolerance, RejectsNonNumbers)
        {
            EXPECT_THROW(scenarioTolerance("abc", 1.0), InvalidArgument);
            EXPECT_THROW(scenarioTolerance("", 1.0), InvalidArgument);
            EXPECT_THROW(scenarioTolerance("nan", 1.0), InvalidArgument);
        }
    }  // namespace
}  // namespace aoctomap
