// `aoctomap movingai` as a user runs it: the CSV rows, the JSON summary on the last stdout line,
// and the exit codes for bad flags (2) and unreadable files (1).

#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

using ::testing::HasSubstr;

namespace
{
    using aoctomap::test::lastLine;
    using aoctomap::test::slurp;
    using aoctomap::test::ToolRun;

    /// `aoctomap movingai <arguments>`.
    ToolRun runTool(const std::string &arguments)
    {
        return aoctomap::test::runTool("movingai " + arguments);
    }

    std::vector<std::string> lines(const std::string &text)
    {
        std::vector<std::string> all;
        std::string line;
        std::istringstream in(text);
        while (std::getline(in, line))
            all.push_back(line);
        return all;
    }

    std::string mapArgs(const std::string &map, const std::string &scen)
    {
        return "--map " + aoctomap::test::dataPath(map) + " --scen " + aoctomap::test::dataPath(scen);
    }
}  // namespace

TEST(MovingAiCli, WholeScenarioFileMatchesWithBothPlanners)
{
    for (const std::string planner : {"jps", "jps+", "astar"})
    {
        const std::string csv = aoctomap::test::tmpPath("arena_" + planner + ".csv");
        const ToolRun run = runTool(mapArgs("movingai2d/dao/arena.map", "movingai2d/dao/arena.map.scen") + " --planner " +
                                    planner + " --csv " + csv);
        ASSERT_EQ(run.status, 0) << run.err;
        const std::string summary = lastLine(run.out);
        EXPECT_THAT(summary, HasSubstr("\"planner\":\"" + planner + "\""));
        EXPECT_THAT(summary, HasSubstr("\"problems\":160,\"solved\":160,\"matches\":160"));
        EXPECT_THAT(summary, HasSubstr("\"median_us\":"));
        EXPECT_THAT(summary, HasSubstr("\"p95_us\":"));
        if (planner == "jps+")
        {
            EXPECT_THAT(summary, HasSubstr("\"prep_ms\":"));
        }
        const auto rows = lines(slurp(csv));
        ASSERT_EQ(rows.size(), 161u);
        EXPECT_EQ(rows[0], "index,length,expanded,time_us");
        EXPECT_EQ(rows[1].rfind("0,", 0), 0u);
        EXPECT_EQ(rows[160].rfind("159,", 0), 0u);
    }
}

TEST(MovingAiCli, FirstAndEveryKeepFileIndices)
{
    const std::string csv = aoctomap::test::tmpPath("simple_subset.csv");
    const ToolRun run =
        runTool(mapArgs("movingai3d/Simple.3dmap", "movingai3d/Simple.3dmap.3dscen") + " --first 50 --every 10 --csv " + csv);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(lastLine(run.out), HasSubstr("\"problems\":5,\"solved\":5,\"matches\":5"));
    const auto rows = lines(slurp(csv));
    ASSERT_EQ(rows.size(), 6u);
    EXPECT_EQ(rows[2].rfind("10,", 0), 0u);
    EXPECT_EQ(rows[5].rfind("40,", 0), 0u);
}

TEST(MovingAiCli, BadFlagsAreUsageErrors)
{
    EXPECT_EQ(runTool("--map " + aoctomap::test::dataPath("movingai2d/dao/arena.map")).status, 2);
    EXPECT_EQ(runTool(mapArgs("movingai2d/dao/arena.map", "movingai2d/dao/arena.map.scen") + " --planner rrt").status, 2);
    EXPECT_EQ(runTool(mapArgs("movingai2d/dao/arena.map", "movingai2d/dao/arena.map.scen") + " --every 0").status, 2);
    const ToolRun plus3d = runTool(mapArgs("movingai3d/Simple.3dmap", "movingai3d/Simple.3dmap.3dscen") + " --planner jps+");
    EXPECT_EQ(plus3d.status, 2);
    EXPECT_THAT(plus3d.err, HasSubstr("2D only"));
    const ToolRun mixed = runTool(mapArgs("movingai2d/dao/arena.map", "movingai3d/Simple.3dmap.3dscen"));
    EXPECT_EQ(mixed.status, 2);
    EXPECT_THAT(mixed.err, HasSubstr("does not go with"));
}

TEST(MovingAiCli, MissingFileIsARuntimeError)
{
    const ToolRun run = runTool("--map /nonexistent/x.map --scen /nonexistent/x.map.scen");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.err, HasSubstr("error"));
}
