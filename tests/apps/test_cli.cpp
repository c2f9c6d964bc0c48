// The aoctomap command-line tool as a user runs it: exit codes (0 ok, 1 runtime error, 2 usage),
// messages, and `info --json` on every real cloud of the shared data set.

#include "aoctomap/io/point_cloud_io.h"

#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using ::testing::HasSubstr;

namespace
{
    using aoctomap::test::jsonInteger;
    using aoctomap::test::lastLine;
    using aoctomap::test::runTool;
    using aoctomap::test::ToolRun;
}  // namespace

TEST(Cli, UsageErrorsExitTwo)
{
    EXPECT_EQ(runTool("").status, 2);
    const ToolRun unknown = runTool("frobnicate");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_THAT(unknown.err, HasSubstr("unknown subcommand 'frobnicate'"));
    const ToolRun missing = runTool("info");
    EXPECT_EQ(missing.status, 2);
    EXPECT_THAT(missing.err, HasSubstr("'--file' is required"));
    const ToolRun flag = runTool("info x.pcd --colour red");
    EXPECT_EQ(flag.status, 2);
    EXPECT_THAT(flag.err, HasSubstr("unrecognised option '--colour'"));
    const ToolRun encoding = runTool("convert a.pcd b.ply --encoding zip");
    EXPECT_EQ(encoding.status, 2);
    EXPECT_THAT(encoding.err, HasSubstr("--encoding 'zip'"));
    const ToolRun number = runTool("perlin --seed abc --out x.xyz");
    EXPECT_EQ(number.status, 2);
    EXPECT_THAT(number.err, HasSubstr("seed"));
}

TEST(Cli, HelpExitsZero)
{
    const ToolRun top = runTool("--help");
    EXPECT_EQ(top.status, 0);
    for (const char *command : {"info", "convert", "perlin", "shapes"})
    {
        EXPECT_THAT(top.out, HasSubstr(command));
        const ToolRun help = runTool(std::string(command) + " --help");
        EXPECT_EQ(help.status, 0) << command;
        EXPECT_THAT(help.out, HasSubstr(std::string("usage: aoctomap ") + command));
    }
}

TEST(Cli, RuntimeErrorsExitOneWithTheFileInTheMessage)
{
    const ToolRun absent = runTool("info /no/such/cloud.pcd");
    EXPECT_EQ(absent.status, 1);
    EXPECT_THAT(absent.err, HasSubstr("/no/such/cloud.pcd: cannot open file for reading"));

    const std::string bad = aoctomap::test::tmpPath("cli_bad.xyz");
    std::ofstream(bad) << "1 2 3\n4 five 6\n";
    const ToolRun malformed = runTool("info " + bad);
    EXPECT_EQ(malformed.status, 1);
    EXPECT_THAT(malformed.err, HasSubstr(bad + ":2: column 2: expected a number, found 'five'"));
    EXPECT_EQ(malformed.out, "");
}

TEST(Cli, InfoJsonCountsEveryCloudInTheRepository)
{
    const std::map<std::string, long long> expected{{"frag_115.ply", 64365}, {"geb079.bt", 185673}, {"room_scan1.pcd", 112586}};
    std::size_t seen = 0;
    for (const auto &entry : std::filesystem::directory_iterator(aoctomap::test::dataPath("pointclouds")))
    {
        const std::string name = entry.path().filename().string();
        ASSERT_TRUE(expected.count(name)) << "no expected count for " << name;
        const ToolRun run = runTool("info --json " + entry.path().string());
        ASSERT_EQ(run.status, 0) << name << ": " << run.err;
        const std::string json = lastLine(run.out);
        EXPECT_EQ(jsonInteger(json, "points"), expected.at(name)) << json;
        EXPECT_THAT(json, ::testing::MatchesRegex(R"(\{"format":"[a-z]+","points":[0-9]+,"min":\[.*\],"max":\[.*\]\})"));
        ++seen;
    }
    EXPECT_EQ(seen, expected.size());
}

TEST(Cli, ConvertKeepsEveryPoint)
{
    const std::string in = aoctomap::test::dataPath("pointclouds/room_scan1.pcd");
    const std::string ply = aoctomap::test::tmpPath("cli_room.ply"), xyz = aoctomap::test::tmpPath("cli_room.xyz");
    ASSERT_EQ(runTool("convert " + in + " " + ply + " --encoding binary_big_endian").status, 0);
    ASSERT_EQ(runTool("convert " + ply + " " + xyz).status, 0);
    EXPECT_EQ(aoctomap::readPointCloud(xyz).points, aoctomap::readPointCloud(in).points);
    EXPECT_EQ(runTool("convert " + in + " " + aoctomap::test::tmpPath("x.bt")).status, 2);
}

TEST(Cli, PerlinAndShapesWriteCloudsAndPictures)
{
    const std::string cloud = aoctomap::test::tmpPath("cli_perlin.pcd"), image = aoctomap::test::tmpPath("cli_perlin.png");
    std::filesystem::remove(image);
    const ToolRun perlin = runTool("perlin --seed 4 --points 35000 --out " + cloud + " --image " + image);
    ASSERT_EQ(perlin.status, 0) << perlin.err;
    EXPECT_TRUE(std::filesystem::exists(image));
    const long long points = jsonInteger(lastLine(perlin.out), "points");
    EXPECT_EQ(static_cast<long long>(aoctomap::readPointCloud(cloud).size()), points);
    EXPECT_NEAR(static_cast<double>(points), 35000.0, 350.0);

    const std::string shapes = aoctomap::test::tmpPath("cli_shapes.ply");
    const ToolRun run = runTool("shapes --seed 2 --out " + shapes);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(static_cast<long long>(aoctomap::readPointCloud(shapes).size()), jsonInteger(lastLine(run.out), "points"));

    EXPECT_EQ(runTool("perlin --seed 1 --width -5 --out " + cloud).status, 1);
}

TEST(Cli, TreeReportsItsShapeAndExportsBt)
{
    const std::string in = aoctomap::test::dataPath("pointclouds/room_scan1.pcd");
    const std::string bt = aoctomap::test::tmpPath("cli_room.bt");
    const ToolRun run = runTool("tree --in " + in + " --leaf 0.2 --out " + bt);
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = lastLine(run.out);
    EXPECT_EQ(jsonInteger(json, "points"), 112586);
    for (const char *key : {"depth", "leaf_size", "leaves", "nodes", "build_ms", "bytes"})
        EXPECT_THAT(json, HasSubstr(std::string("\"") + key + "\":")) << key;
    EXPECT_EQ(static_cast<long long>(aoctomap::readPointCloud(bt).size()), jsonInteger(json, "leaves"));

    EXPECT_EQ(runTool("tree --in " + in).status, 2);
    EXPECT_EQ(runTool("tree --in " + in + " --depth 3 --leaf 1").status, 2);
    EXPECT_EQ(runTool("tree --in " + in + " --depth 3 --dim 4").status, 2);
    const ToolRun serial = runTool("tree --in " + in + " --leaf 0.2 --threads 1");
    ASSERT_EQ(serial.status, 0) << serial.err;
    EXPECT_EQ(jsonInteger(lastLine(serial.out), "leaves"), jsonInteger(json, "leaves"));
    EXPECT_EQ(jsonInteger(lastLine(serial.out), "nodes"), jsonInteger(json, "nodes"));
    const ToolRun negative = runTool("tree --in " + in + " --depth 3 --threads -1");
    EXPECT_EQ(negative.status, 2);
    EXPECT_THAT(negative.err, HasSubstr("--threads -1"));
    const ToolRun deep = runTool("tree --in " + in + " --depth 22");
    EXPECT_EQ(deep.status, 2);
    EXPECT_THAT(deep.err, HasSubstr("--depth must lie in 0..21 for --dim 3, not 22"));
}

TEST(Cli, OutputsAreWholeOrAbsentAndNoDataIsDroppedSilently)
{
    namespace fs = std::filesystem;
    // A cloud far from the origin (UTM-like coordinates): OctoMap's keys cannot hold it, so the
    // .bt export fails and writes nothing (it wrote a .bt of 0 nodes and exited 0).
    aoctomap::PointCloud near, far;
    for (int i = 0; i < 400; ++i)
    {
        const aoctomap::Point3 p(0.05 * (i % 20), 0.05 * (i / 20), 0.1 * (i % 7));
        near.points.push_back(p);
        far.points.push_back(p + aoctomap::Point3(500000, 4000000, 0));
    }
    const std::string nearPath = aoctomap::test::tmpPath("cli_near.xyz"), farPath = aoctomap::test::tmpPath("cli_far.xyz");
    aoctomap::writePointCloud(nearPath, near);
    aoctomap::writePointCloud(farPath, far);
    const std::string bt = aoctomap::test::tmpPath("cli_far.bt");
    fs::remove(bt);
    const ToolRun farRun = runTool("tree --in " + farPath + " --leaf 0.1 --out " + bt);
    EXPECT_EQ(farRun.status, 1);
    EXPECT_THAT(farRun.err, HasSubstr("outside OctoMap's key range"));
    EXPECT_FALSE(fs::exists(bt));
    EXPECT_THAT(farRun.err, ::testing::Not(HasSubstr("done.")));
    // A second output that cannot be written: neither output appears.
    const std::string nearBt = aoctomap::test::tmpPath("cli_near.bt");
    fs::remove(nearBt);
    const ToolRun badImage = runTool("tree --in " + nearPath + " --leaf 0.1 --out " + nearBt + " --image /nonexistent/x.png");
    EXPECT_EQ(badImage.status, 1);
    EXPECT_THAT(badImage.err, HasSubstr("/nonexistent/x.png: cannot write: the folder /nonexistent does not exist"));
    EXPECT_FALSE(fs::exists(nearBt));
    const ToolRun good = runTool("tree --in " + nearPath + " --leaf 0.1 --out " + nearBt);
    EXPECT_EQ(good.status, 0) << good.err;
    EXPECT_TRUE(fs::exists(nearBt));
    EXPECT_EQ(good.err, "") << "nothing on stderr after a good export";
    // Only this test's names: other tests stage their own outputs in the same folder at the same time.
    for (const auto &entry : fs::directory_iterator(fs::path(nearBt).parent_path()))
        EXPECT_EQ(entry.path().filename().string().rfind(".staged-cli_near", 0), std::string::npos) << entry.path();
    // An OctoMap export under another name is refused before the work.
    const ToolRun ply = runTool("tree --in " + nearPath + " --leaf 0.1 --out " + aoctomap::test::tmpPath("cli_tree.ply"));
    EXPECT_EQ(ply.status, 2);
    EXPECT_THAT(ply.err, HasSubstr("expected a file name ending in .bt"));
    // A folder as input is an error naming it (it read as an empty cloud).
    const std::string folder = aoctomap::test::tmpPath("cli_folder.xyz");
    fs::create_directories(folder);
    const ToolRun dir = runTool("info " + folder);
    EXPECT_EQ(dir.status, 1);
    EXPECT_THAT(dir.err, HasSubstr(folder + ": is a directory, expected a file"));
    // Counts refuse a sign (Boost reads -1 as 2^64 - 1).
    const ToolRun maps = runTool("experiment --maps -1");
    EXPECT_EQ(maps.status, 2);
    EXPECT_THAT(maps.err, HasSubstr("--maps must be a count >= 0, not -1"));
    const ToolRun points = runTool("perlin --seed 1 --points -5 --out " + aoctomap::test::tmpPath("cli_p.xyz"));
    EXPECT_EQ(points.status, 2);
    EXPECT_THAT(points.err, HasSubstr("--points must be a count >= 0, not -5"));
    // An empty .pcd is reported on line 1.
    const std::string empty = aoctomap::test::tmpPath("cli_empty.pcd");
    std::ofstream(empty).close();
    EXPECT_THAT(runTool("info " + empty).err, HasSubstr(empty + ":1: empty file"));
}
