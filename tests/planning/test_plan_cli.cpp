// `aoctomap plan` and `aoctomap experiment` as a user runs them: paths written as CSV that pass the
// brute-force check against the scene's points, the JSON summary, and the answers to bad flags.

#include "../cli_runner.h"
#include "planning_support.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/perlin_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

using namespace aoctomap;
using ::testing::HasSubstr;

namespace
{
    /// The waypoints of a path CSV with the given header.
    template <int D>
    std::vector<Eigen::Matrix<double, D, 1>> readPathCsv(const std::string &path, const std::string &header)
    {
        std::istringstream in(test::slurp(path));
        std::string line;
        std::getline(in, line);
        EXPECT_EQ(line, header);
        std::vector<Eigen::Matrix<double, D, 1>> vertices;
        while (std::getline(in, line))
        {
            std::replace(line.begin(), line.end(), ',', ' ');
            std::istringstream row(line);
            Eigen::Matrix<double, D, 1> v;
            for (int a = 0; a < D; ++a)
                row >> v[a];
            EXPECT_TRUE(row) << line;
            vertices.push_back(v);
        }
        return vertices;
    }
}  // namespace

TEST(PlanCli, PerlinPathIsWrittenAndClearOfThePoints)
{
    const std::string csv = test::tmpPath("plan_perlin3.csv"), png = test::tmpPath("plan_perlin3.png");
    const test::ToolRun run = test::runTool("plan --scene perlin:3 --cell 3 --path " + csv + " --image " + png);
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = test::lastLine(run.out);
    EXPECT_THAT(json, HasSubstr("\"status\":\"exact\""));
    EXPECT_THAT(json, HasSubstr("\"grid_length\":"));
    const auto path = readPathCsv<2>(csv, "x,y");
    ASSERT_GE(path.size(), 2u);
    PerlinMapOptions options;
    options.seed = 3;
    const PerlinMap map(options);
    EXPECT_EQ(path.front(), map.start().head<2>());
    EXPECT_EQ(path.back(), map.goal().head<2>());
    const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d(200, 150));
    EXPECT_EQ(test::brutePathProblem<2>(map.samplePoints(), path, 0.2, region), "");
    EXPECT_GT(test::slurp(png).size(), 1000u);

    const test::ToolRun straight = test::runTool("plan --scene perlin:3 --cell 3 --no-shortcut --path " + csv);
    ASSERT_EQ(straight.status, 0) << straight.err;
    EXPECT_GT(readPathCsv<2>(csv, "x,y").size(), path.size());
}

TEST(PlanCli, RoomScanIn3dWithARobotRadius)
{
    const std::string cloud = test::dataPath("pointclouds/room_scan1.pcd"), csv = test::tmpPath("plan_room.csv");
    const test::ToolRun run =
        test::runTool("plan --cloud " + cloud + " --start -1,0,0 --goal 6,-5.5,0 --cell 0.8 --radius 0.3 --path " + csv);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(test::lastLine(run.out), HasSubstr("\"status\":\"exact\""));
    const PointCloud points = readPointCloud(cloud);
    const Box3 b = points.bounds();
    EXPECT_EQ(test::brutePathProblem<3>(points, readPathCsv<3>(csv, "x,y,z"), 0.3, Eigen::AlignedBox3d(b.min, b.max)), "");
}

TEST(PlanCli, ADetourTolerancePassesABlobWithoutASearch)
{
    // A cube of points 0.4 m across (0.1 m apart: some 60 within the radius of the line, under
    // the detour's limit of 128) on the line from (1, 5, 5) to (19, 5, 5), two corner points for
    // the map's box: with --detour-tolerance the answer is one waypoint, without it a search.
    PointCloud blob;
    for (double x = 9.8; x <= 10.25; x += 0.1)
        for (double y = 4.8; y <= 5.25; y += 0.1)
            for (double z = 4.8; z <= 5.25; z += 0.1)
                blob.points.emplace_back(x, y, z);
    blob.points.emplace_back(0, 0, 0);
    blob.points.emplace_back(20, 10, 10);
    const std::string cloud = test::tmpPath("plan_blob.xyz"), csv = test::tmpPath("plan_blob.csv");
    writePointCloud(cloud, blob);
    const std::string query = "plan --cloud " + cloud + " --start 1,5,5 --goal 19,5,5 --cell 0.625 --radius 0.2 --path " + csv;
    const test::ToolRun detour = test::runTool(query + " --detour-tolerance 0.02");
    ASSERT_EQ(detour.status, 0) << detour.err;
    EXPECT_THAT(test::lastLine(detour.out), HasSubstr("\"detour\":true"));
    EXPECT_THAT(test::lastLine(detour.out), HasSubstr("\"expanded\":0"));
    const auto path = readPathCsv<3>(csv, "x,y,z");
    EXPECT_EQ(path.size(), 3u);
    const Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d(20, 10, 10));
    EXPECT_EQ(test::brutePathProblem<3>(blob, path, 0.2, box), "");
    const test::ToolRun searched = test::runTool(query);
    ASSERT_EQ(searched.status, 0) << searched.err;
    EXPECT_THAT(test::lastLine(searched.out), HasSubstr("\"detour\":false"));
}

TEST(PlanCli, QueriesThePlannerCannotAnswerAreStatuses)
{
    // Start on the obstacle band of the map: a status, not an error.
    PerlinMapOptions options;
    options.seed = 3;
    const Point3 onPoint = PerlinMap(options).samplePoints().points[1000];
    std::ostringstream start;
    start << onPoint.x() << "," << onPoint.y();
    const test::ToolRun run = test::runTool("plan --scene perlin:3 --cell 3 --start " + start.str() + " --goal 195,75");
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(test::lastLine(run.out), HasSubstr("\"status\":\"invalid_start\""));
    EXPECT_THAT(test::lastLine(run.out), HasSubstr("\"length\":null"));
}

TEST(PlanCli, CorridorInfPolishesOnTheWholeFineGrid)
{
    // Perlin map 19 at 1.5 m: the shortest route passes a neck the coarse grid closes, away from
    // the 2-cell corridor; the whole fine grid reaches it (about 214 -> 206 m).
    const std::string csv = test::tmpPath("plan_perlin19.csv");
    const test::ToolRun corridor = test::runTool("plan --scene perlin:19 --cell 1.5");
    const test::ToolRun whole = test::runTool("plan --scene perlin:19 --cell 1.5 --corridor inf --path " + csv);
    ASSERT_EQ(corridor.status, 0) << corridor.err;
    ASSERT_EQ(whole.status, 0) << whole.err;
    const double corridorLength = test::jsonNumber(test::lastLine(corridor.out), "length");
    const double wholeLength = test::jsonNumber(test::lastLine(whole.out), "length");
    ASSERT_GT(corridorLength, 0) << corridor.out;
    EXPECT_LT(wholeLength, 0.98 * corridorLength);
    PerlinMapOptions options;
    options.seed = 19;
    const PerlinMap map(options);
    const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d(200, 150));
    EXPECT_EQ(test::brutePathProblem<2>(map.samplePoints(), readPathCsv<2>(csv, "x,y"), 0.2, region), "");
}

TEST(PlanCli, BadFlagsAreUsageErrors)
{
    for (const std::string &args :
         {std::string("plan --scene perlin:1 --cell 0"), std::string("plan --scene perlin:x --cell 3"),
          std::string("plan --scene moon:1 --cell 3"), std::string("plan --scene perlin:1 --cell 3 --start 1,2,3 --goal 4,5,6"),
          std::string("plan --scene shapes:1 --cell 1"), std::string("plan --scene perlin:1 --cell 3 --mapping foo"),
          std::string("plan --scene perlin:1 --cell 3 --mcr 1"), std::string("plan --scene perlin:1"),
          std::string("plan --scene perlin:1 --cell 3 --start 1,2"), std::string("plan --scene perlin:1 --cell 3 --radius -1"),
          std::string("plan --scene perlin:1 --cell 3 --time-limit 0"),
          std::string("plan --scene perlin:1 --cell 3 --corridor -1"),
          std::string("plan --scene perlin:1 --cell 3 --corridor nan"), std::string("experiment moon"),
          std::string("experiment perlin --maps 1 --cells 3,x"), std::string("experiment perlin --maps 0")})
    {
        const test::ToolRun run = test::runTool(args);
        EXPECT_EQ(run.status, 2) << args << "\n" << run.err;
        EXPECT_FALSE(run.err.empty()) << args;
    }
    const test::ToolRun missing = test::runTool("plan --cloud /nonexistent/room.pcd --cell 1 --start 0,0,0 --goal 1,1,1");
    EXPECT_EQ(missing.status, 1);
    EXPECT_THAT(missing.err, HasSubstr("/nonexistent/room.pcd"));
}

TEST(ExperimentCli, ShortRunWritesTheTableAndOneCsvRowPerMapCellAndMethod)
{
    const std::string csv = test::tmpPath("experiment.csv"), plot = test::tmpPath("experiment.png");
    const test::ToolRun run = test::runTool("experiment perlin --maps 2 --cells 3 --threads 1 --csv " + csv + " --plot " + plot);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(run.out, HasSubstr("| 3 |"));
    EXPECT_THAT(test::lastLine(run.out), HasSubstr("\"maps\":2"));
    std::istringstream in(test::slurp(csv));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "seed,cell,method,found,length,grid_length,time_ms,grid_ms,cells,refinements,expanded");
    int rows = 0;
    while (std::getline(in, line))
        ++rows;
    EXPECT_EQ(rows, 2 * (7 + 1));  // 7 methods at s = 3 and the 0.25 m reference, per map
    EXPECT_GT(test::slurp(plot).size(), 1000u);
}

TEST(PlanCli, SettingsThatWouldBlowUpEndAtOnceWithAMessage)
{
    // A radius larger than the room: the start is within it of a point, answered before any grid
    // (this ran for a minute, marking points x cells of the ball).
    const test::ToolRun huge = test::runTool("plan --scene shapes:1 --start 5,5,5 --goal 30,30,5 --cell 0.5 --radius 100");
    ASSERT_EQ(huge.status, 0) << huge.err;
    EXPECT_THAT(test::lastLine(huge.out), HasSubstr("\"status\":\"invalid_start\""));
    EXPECT_THAT(test::lastLine(huge.out), HasSubstr("\"grid_ms\":0"));
    // Cells far too fine for the scene: refused by the cell budget before the grid is made.
    const test::ToolRun fine = test::runTool("plan --scene shapes:1 --start 1,1,1 --goal 30,30,5 --cell 0.05 --radius 0.2");
    EXPECT_NE(fine.status, 0);
    EXPECT_THAT(fine.err, HasSubstr("over the budget"));
    EXPECT_THAT(fine.err, HasSubstr("cells of 0.05"));
    // The same scene within a budget the user raised is planned.
    const test::ToolRun coarse =
        test::runTool("plan --scene shapes:1 --start 1,1,1 --goal 30,30,5 --cell 1 --radius 0.2 --max-cells 5e6 --time-limit 5");
    EXPECT_EQ(coarse.status, 0) << coarse.err;
    EXPECT_THAT(test::runTool("plan --scene shapes:1 --cell 1 --max-cells 0").err, HasSubstr("--max-cells"));
    const auto weight = test::runTool("plan --scene shapes:1 --cell 1 --heuristic-weight 0.5");
    EXPECT_EQ(weight.status, 2);
    EXPECT_THAT(weight.err, HasSubstr("--heuristic-weight must be finite and >= 1"));
    const auto detour = test::runTool("plan --scene shapes:1 --cell 1 --detour-tolerance -0.1");
    EXPECT_EQ(detour.status, 2);
    EXPECT_THAT(detour.err, HasSubstr("--detour-tolerance must be finite and >= 0"));
}

TEST(PlanCli, NoAbbreviatedFlagsAndARadiusZeroWarning)
{
    const test::ToolRun abbreviated = test::runTool("plan --in x --scene shapes:1 --cell 1");
    EXPECT_EQ(abbreviated.status, 2);
    EXPECT_THAT(abbreviated.err, HasSubstr("unrecognised option '--in'"));
    const test::ToolRun noRadius = test::runTool("plan --scene shapes:1 --start 1,1,1 --goal 30,30,5 --cell 1");
    EXPECT_THAT(noRadius.err, HasSubstr("warning: no --radius given"));
}

TEST(PlanCli, AMapWithNoPathEndsAtTheTimeLimit)
{
    // Perlin map 1 at 0.4 m cells has no path; the partition would refine for minutes. The limit
    // counts from the tree's build and ends the query with a status.
    const test::ToolRun run = test::runTool("plan --scene perlin:1 --cell 0.4 --time-limit 1");
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = test::lastLine(run.out);
    EXPECT_THAT(json, ::testing::AnyOf(HasSubstr("\"status\":\"timeout\""), HasSubstr("\"status\":\"no_path\"")));
    EXPECT_LT(test::jsonNumber(json, "time_ms"), 1000.0);
}
