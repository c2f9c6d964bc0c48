// aoctomap online: the loop's outputs and JSON, determinism, replay of its own recording, and bad
// flags and folders.

#include "cli_runner.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/io/scan_sequence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

using ::testing::HasSubstr;
using namespace aoctomap;

namespace
{
    using test::jsonInteger;
    using test::lastLine;
    using test::runTool;

    /// Each line of a CSV with only the columns `keep` says yes to, joined again by commas.
    template <typename Keep>
    std::vector<std::string> csvColumns(const std::string &csv, Keep keep)
    {
        std::vector<std::string> rows;
        std::istringstream in(csv);
        for (std::string line; std::getline(in, line);)
        {
            std::stringstream fields(line);
            std::string kept;
            std::size_t k = 0;
            for (std::string field; std::getline(fields, field, ','); ++k)
                if (keep(k))
                    kept += field + ",";
            rows.push_back(kept);
        }
        return rows;
    }

    /// The rows of frames.csv without its time columns (update_ms, replan_ms, grid_ms).
    std::vector<std::string> rowsWithoutTimes(const std::string &csv)
    {
        return csvColumns(csv, [](std::size_t k) { return k < 3 || k > 5; });
    }
}  // namespace

TEST(OnlineCli, APerlinRunWritesEveryOutputAndIsDeterministic)
{
    const std::string a = test::freshTmpPath("online_a"), b = test::freshTmpPath("online_b");
    const auto run = runTool("online --scene perlin:2 --frames 60 --out " + a);
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = lastLine(run.out);
    for (const char *key : {"frames", "static_path", "reached_goal", "collisions", "obstacle_hits", "update_ms_median",
                            "grid_ms_median", "replan_ms_median", "leaf_size", "tree_bytes_first", "tree_bytes_last"})
        EXPECT_THAT(json, HasSubstr(std::string("\"") + key + "\":")) << json;
    EXPECT_EQ(jsonInteger(json, "frames"), 60);
    EXPECT_EQ(jsonInteger(json, "collisions"), 0);
    EXPECT_THAT(run.err, HasSubstr("frame 60/60"));
    const std::string csv = test::slurp(a + "/frames.csv");
    const auto rows = rowsWithoutTimes(csv);
    ASSERT_EQ(rows.size(), 61u);
    EXPECT_THAT(csv, HasSubstr("frame,t,scan_points,update_ms,replan_ms,grid_ms,status,path_length,clearance"));
    EXPECT_TRUE(std::filesystem::exists(a + "/strip.png"));
    EXPECT_TRUE(std::filesystem::exists(a + "/panels/000059.png"));
    // scripts/install-deps.sh installs ffmpeg, which makes the animation.
    EXPECT_GT(std::filesystem::file_size(a + "/animation.gif"), 1000u) << run.err;
    // The recording is a sequence a reader takes, with the frames' hits.
    const ScanSequence sequence(a + "/sequence");
    ASSERT_EQ(sequence.size(), 60u);
    EXPECT_GT(sequence.hits(10).size(), 100u);
    // The same seed gives the same run, time columns aside.
    ASSERT_EQ(runTool("online --scene perlin:2 --frames 60 --out " + b).status, 0);
    EXPECT_EQ(rowsWithoutTimes(test::slurp(b + "/frames.csv")), rows);
}

TEST(OnlineCli, ReplayingTheRecordingRetracesTheRun)
{
    const std::string live = test::freshTmpPath("online_live"), replay = test::freshTmpPath("online_replay");
    const std::string hitsOnly = test::freshTmpPath("online_replay_hits");
    ASSERT_EQ(runTool("online --scene perlin:5 --frames 40 --out " + live).status, 0);
    const auto run = runTool("online --scene perlin:5 --frames 40 --sequence " + live + "/sequence --out " + replay);
    ASSERT_EQ(run.status, 0) << run.err;
    ASSERT_TRUE(std::filesystem::is_regular_file(scanMissesPath(live + "/sequence", 10))) << "a 2D run records its misses";
    // The robot stands where the recorded sensor stood: the same clearances frame by frame. The
    // map clears along the recorded misses too, so it holds the live run's points (the stored
    // points are float32: a count may differ by a point or two). The last frame differs: the
    // recording does not say where the robot went after it.
    const auto columns = [](const std::string &dir, std::size_t column) {
        auto rows = csvColumns(test::slurp(dir + "/frames.csv"), [&](std::size_t k) { return k == column; });
        rows.pop_back();
        return rows;
    };
    const std::size_t kWorldClearance = 9, kObstacleClearance = 10, kMapPoints = 12;
    EXPECT_EQ(columns(replay, kWorldClearance), columns(live, kWorldClearance));
    EXPECT_EQ(columns(replay, kObstacleClearance), columns(live, kObstacleClearance));
    const auto counts = [&](const std::string &dir) {
        std::vector<long> out;
        for (const std::string &row : columns(dir, kMapPoints))
            out.push_back(row == "map_points," ? -1 : std::stol(row));
        return out;
    };
    const std::vector<long> recorded = counts(live), replayed = counts(replay);
    ASSERT_EQ(recorded.size(), 40u);
    ASSERT_EQ(replayed.size(), recorded.size());
    long worst = 0;
    for (std::size_t f = 0; f < recorded.size(); ++f)
        worst = std::max(worst, std::abs(replayed[f] - recorded[f]));
    EXPECT_LE(worst, 2);
    // Without the misses the replay's map keeps points the live run cleared.
    ASSERT_EQ(
        runTool("online --scene perlin:5 --frames 40 --misses off --sequence " + live + "/sequence --out " + hitsOnly).status, 0);
    const std::vector<long> withoutMisses = counts(hitsOnly);
    ASSERT_EQ(withoutMisses.size(), recorded.size());
    EXPECT_GT(withoutMisses.back(), recorded.back() + 2);
}

TEST(OnlineCli, AnObstacleThatDroveIntoTheRobotLeavesNoGhostToHoldIt)
{
    // On Perlin seed 71 obstacles drive into the robot in 45 frames, and the points they leave on
    // it lie where the short rays toward a wall beside it may clear nothing. The loop drops the map
    // points within r + 0.02 m of the robot before each update; without that the robot is still
    // short of the goal at frame 2500 (and 3000).
    const auto run = runTool("online --scene perlin:71 --frames 2500");
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = lastLine(run.out);
    EXPECT_GE(jsonInteger(json, "obstacle_hits"), 1) << json;
    EXPECT_EQ(jsonInteger(json, "collisions"), 0) << json;
    EXPECT_THAT(json, HasSubstr("\"reached_goal\":true"));
}

TEST(OnlineCli, AGhostPastTheLastWallIsClearedByTheBeamsWithoutAReturn)
{
    // On Perlin seed 35 an obstacle drives past the goal, 1.4 m from the map's edge, and leaves
    // points 0.17 m from it. Beyond the edge no beam returns, so no hit's ray passes them: only the
    // beams without a return clear them. Without those the goal stays blocked to the frame limit.
    const auto run = runTool("online --scene perlin:35 --frames 1200");
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(lastLine(run.out), HasSubstr("\"reached_goal\":true"));
    const auto hitsOnly = runTool("online --scene perlin:35 --frames 1200 --misses off");
    ASSERT_EQ(hitsOnly.status, 0) << hitsOnly.err;
    EXPECT_THAT(lastLine(hitsOnly.out), HasSubstr("\"reached_goal\":false"));
}

TEST(OnlineCli, AnObstacleCrossingTheWayToTheGoalIsWaitedFor)
{
    // On Perlin seed 4 the only way to the goal is a dead-end corridor that a moving obstacle
    // crosses. Taking the detour of over 100 m that the replan offers while the obstacle blocks
    // the corridor, the robot kept it after the obstacle had gone, and was still short of the goal
    // at frame 6000; waiting on the blocked path, it reaches the goal.
    const auto run = runTool("online --scene perlin:4 --frames 3500");
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = lastLine(run.out);
    EXPECT_THAT(json, HasSubstr("\"reached_goal\":true"));
    EXPECT_EQ(jsonInteger(json, "collisions"), 0) << json;
}

TEST(OnlineCli, RunsGiveALineEachAndTheTotals)
{
    const auto run = runTool("online --scene perlin:2 --frames 20 --runs 2");
    ASSERT_EQ(run.status, 0) << run.err;
    std::istringstream lines(run.out);
    std::vector<std::string> json;
    for (std::string line; std::getline(lines, line);)
        json.push_back(line);
    ASSERT_EQ(json.size(), 3u) << run.out;
    EXPECT_THAT(json[0], HasSubstr("\"scene\":\"perlin:2\""));
    EXPECT_THAT(json[1], HasSubstr("\"scene\":\"perlin:3\""));
    EXPECT_EQ(jsonInteger(json[2], "runs"), 2);
    EXPECT_THAT(json[2], HasSubstr("\"with_static_path\":"));
}

TEST(OnlineCli, BadFlagsAndFoldersAreRefused)
{
    for (const char *bad : {"--scene perlin", "--scene moon:1", "--scene perlin:-3", "--scene shapes:x",
                            "--scene perlin:1 --frames 0", "--scene perlin:1 --speed 0", "--scene perlin:1 --noise -1",
                            "--scene perlin:1 --obstacles -2", "--scene perlin:1 --misses yes"})
    {
        const auto run = runTool(std::string("online ") + bad);
        EXPECT_EQ(run.status, 2) << bad << ": " << run.err;
    }
    const std::string full = test::freshTmpPath("online_full");
    std::filesystem::create_directories(full);
    std::ofstream(full + "/keep.txt") << "x";
    const auto taken = runTool("online --scene perlin:1 --frames 2 --out " + full);
    EXPECT_EQ(taken.status, 2);
    EXPECT_THAT(taken.err, HasSubstr("not empty"));
    const auto missing = runTool("online --scene perlin:1 --frames 2 --sequence " + test::tmpPath("online_no_such"));
    EXPECT_EQ(missing.status, 1);
    EXPECT_THAT(missing.err, HasSubstr("poses.csv"));
}
