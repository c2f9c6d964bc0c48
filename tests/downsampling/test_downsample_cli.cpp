// `aoctomap downsample` as a user runs it on a real scan: the output cloud is the library's result
// (every point an input point, the count the JSON reports), the mesh file parses, and bad flags or
// files get a clear message and leave no output behind.

#include "../cli_runner.h"

#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/io/mesh_io.h"
#include "aoctomap/io/point_cloud_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <tuple>

using namespace aoctomap;
using ::testing::HasSubstr;

namespace
{
    std::set<std::tuple<double, double, double>> asSet(const PointCloud &cloud)
    {
        std::set<std::tuple<double, double, double>> points;
        for (const Point3 &p : cloud.points)
            points.insert({p.x(), p.y(), p.z()});
        return points;
    }
}  // namespace

TEST(DownsampleCli, HullOnARealScanKeepsInputPointsAndWritesAMesh)
{
    const std::string in = test::dataPath("pointclouds/room_scan1.pcd");
    const std::string out = test::tmpPath("room_hull.xyz"), mesh = test::tmpPath("room_hull.off");
    const test::ToolRun run = test::runTool("downsample --in " + in + " --out " + out + " --mesh " + mesh + " --threads 2");
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string json = test::lastLine(run.out);
    EXPECT_THAT(json, HasSubstr("\"method\":\"hull\""));
    EXPECT_THAT(json, HasSubstr("\"in\":112586"));
    EXPECT_THAT(json, HasSubstr("\"depth\":7"));

    const PointCloud original = readPointCloud(in);
    const PointCloud kept = readPointCloud(out);
    const AdaptiveTree<3> tree(original, TreeResolution::depth(7));
    EXPECT_EQ(kept.size(), hullDownsample(tree).kept.size());
    EXPECT_THAT(json, HasSubstr("\"out\":" + std::to_string(kept.size()) + ","));
    const auto inputs = asSet(original);
    for (const Point3 &p : kept.points)
        ASSERT_TRUE(inputs.count({p.x(), p.y(), p.z()})) << "kept point is not an input point";

    // The OFF header's counts match its body, and every vertex is a kept point.
    std::istringstream off(test::slurp(mesh));
    std::string magic;
    std::size_t vertices = 0, faces = 0, edges = 0;
    off >> magic >> vertices >> faces >> edges;
    EXPECT_EQ(magic, "OFF");
    EXPECT_GT(faces, 0u);
    const auto keptSet = asSet(kept);
    for (std::size_t v = 0; v < vertices; ++v)
    {
        double x, y, z;
        ASSERT_TRUE(off >> x >> y >> z);
        ASSERT_TRUE(keptSet.count({x, y, z}));
    }
    for (std::size_t f = 0; f < faces; ++f)
    {
        int n, a, b, c;
        ASSERT_TRUE(off >> n >> a >> b >> c);
        EXPECT_EQ(n, 3);
        EXPECT_TRUE(a >= 0 && b >= 0 && c >= 0 && static_cast<std::size_t>(std::max({a, b, c})) < vertices);
    }
}

TEST(DownsampleCli, VoxelAndRandom)
{
    const std::string in = test::dataPath("pointclouds/room_scan1.pcd");
    const test::ToolRun voxel =
        test::runTool("downsample --in " + in + " --out " + test::tmpPath("v.pcd") + " --method voxel --leaf 0.1");
    ASSERT_EQ(voxel.status, 0) << voxel.err;
    const AdaptiveTree<3> tree(readPointCloud(in), TreeResolution::leafSize(0.1));
    EXPECT_THAT(test::lastLine(voxel.out), HasSubstr("\"out\":" + std::to_string(tree.leafCount()) + ","));
    const test::ToolRun random =
        test::runTool("downsample --in " + in + " --out " + test::tmpPath("r.ply") + " --method random --ratio 0.25");
    ASSERT_EQ(random.status, 0) << random.err;
    EXPECT_THAT(test::lastLine(random.out), HasSubstr("\"out\":28147,"));  // round(0.25 * 112586)
}

TEST(DownsampleCli, BadInputsAreUsageOrFileErrorsAndWriteNothing)
{
    const std::string out = test::tmpPath("never_written.xyz");
    std::filesystem::remove(out);
    // A cloud of the test's own, so the cases that get as far as reading it do not need the data set.
    const std::string in = test::tmpPath("downsample_bad_inputs.xyz");
    PointCloud cloud;
    for (int i = 0; i < 50; ++i)
        cloud.points.emplace_back(0.1 * i, 0.05 * (i % 7), 0.02 * (i % 5));
    writePointCloud(in, cloud);
    struct Case
    {
        std::string args;
        int status;
        std::string message;
    };
    const std::vector<Case> cases{
        {"--in " + in + " --out " + out + " --method median", 2, "--method median: expected hull, voxel or random"},
        {"--in " + in + " --out " + out + " --method random", 2, "needs --ratio"},
        {"--in " + in + " --out " + out + " --method random --ratio 1.5", 2, "--ratio 1.5: expected a fraction in [0, 1]"},
        {"--in " + in + " --out " + out + " --ratio 0.5", 2, "--ratio is for --method random"},
        {"--in " + in + " --out " + out + " --depth 5 --leaf 0.1", 2, "not both"},
        {"--in " + in + " --out " + out + " --dim 4", 2, "--dim 4: expected 2 or 3"},
        {"--in " + in + " --out " + out + " --dim 2 --mesh m.ply", 2, "--mesh writes hull surfaces"},
        {"--in " + in + " --out " + out + " --threads -1", 2, "--threads -1"},
        {"--in " + in + " --out " + test::tmpPath("x.foo"), 1, "unknown point-cloud extension '.foo'"},
        {"--in " + test::tmpPath("missing.pcd") + " --out " + out, 1, "missing.pcd"},
        {"--in " + in + " --out " + out + " --depth 40", 2, "--depth must lie in 0..21 for --dim 3, not 40"},
    };
    for (const Case &c : cases)
    {
        const test::ToolRun run = test::runTool("downsample " + c.args);
        EXPECT_EQ(run.status, c.status) << c.args << "\n" << run.err;
        EXPECT_THAT(run.err, HasSubstr(c.message)) << c.args;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(MeshIo, PlyAndOffTextAndErrors)
{
    TriangleMesh mesh;
    mesh.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0.5, 0)};
    mesh.triangles = {{0, 1, 2}};
    EXPECT_EQ(formatMesh(mesh, "off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0.5 0\n3 0 1 2\n");
    EXPECT_THAT(formatMesh(mesh, "ply"), HasSubstr("element vertex 3\n"));
    EXPECT_THAT(formatMesh(mesh, "ply"),
                HasSubstr("element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"));
    EXPECT_THROW(writeMesh(test::tmpPath("m.stl"), mesh), Error);
    mesh.triangles.push_back({0, 1, 3});
    EXPECT_THROW(formatMesh(mesh, "off"), Error);
}
