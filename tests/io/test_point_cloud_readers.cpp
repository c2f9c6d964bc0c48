// Every reader on the real files of the shared data set: point counts and bounds as listed in
// its SOURCES.md (decoded independently when the data set was staged).

#include "aoctomap/io/point_cloud_io.h"

#include "test_support.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

using namespace aoctomap;

namespace
{
    struct RealCloud
    {
        const char *file;
        CloudFormat format;
        std::size_t points;
        double min[3], max[3];  ///< as SOURCES.md prints them, 2 decimals
    };

    const RealCloud realClouds[] = {
        {"capture0001.pcd", CloudFormat::Pcd, 249647, {-1.72, -1.20, 1.51}, {1.22, 0.78, 3.16}},
        {"capture0002.pcd", CloudFormat::Pcd, 249931, {-1.69, -1.19, 1.54}, {1.26, 0.77, 3.10}},
        {"office1.pcd", CloudFormat::Pcd, 254456, {-2.65, -2.20, 1.83}, {1.50, 1.58, 5.36}},
        {"redwood_livingroom_fragment.pcd", CloudFormat::Pcd, 113662, {1.15, 0.82, 0.73}, {3.52, 2.76, 1.53}},
        {"room_scan1.pcd", CloudFormat::Pcd, 112586, {-13.80, -6.49, -1.35}, {15.45, 7.98, 1.71}},
        {"octomap_scan.dat", CloudFormat::Xyz, 88206, {-0.08, -15.10, -1.04}, {27.16, 16.46, 10.11}},
    };

    void PrintTo(const RealCloud &cloud, std::ostream *out) { *out << cloud.file; }

    class RealCloudTest : public ::testing::TestWithParam<RealCloud>
    {
    };
}  // namespace

TEST_P(RealCloudTest, CountAndBoundsMatchSources)
{
    const RealCloud &expected = GetParam();
    const std::string relative = std::string("pointclouds/") + expected.file;
    AOCTOMAP_REQUIRE_DATA(relative);
    const std::string path = test::dataPath(relative);
    EXPECT_EQ(cloudFormatFromPath(path), expected.format);
    const PointCloud cloud = readPointCloud(path);
    ASSERT_EQ(cloud.size(), expected.points);
    const Box3 box = cloud.bounds();
    for (int axis = 0; axis < 3; ++axis)
    {
        EXPECT_NEAR(box.min[axis], expected.min[axis], 0.0051) << "axis " << axis;
        EXPECT_NEAR(box.max[axis], expected.max[axis], 0.0051) << "axis " << axis;
    }
    for (const Point3 &p : cloud.points)
        ASSERT_TRUE(p.allFinite());
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealCloudTest, ::testing::ValuesIn(realClouds),
                         [](const auto &testInfo) {
                             std::string name = testInfo.param.file;
                             for (char &c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c)))
                                     c = '_';
                             return name;
                         });

// frag_115.ply has vertex x y z nx ny nz (float) red green blue (uchar) and a face list after
// them: decode the vertex block by hand and compare every point.
TEST(PlyReader, Frag115MatchesHandDecodedVertices)
{
    AOCTOMAP_REQUIRE_DATA("pointclouds/frag_115.ply");
    const std::string path = test::dataPath("pointclouds/frag_115.ply");
    const PointCloud cloud = readPointCloud(path);
    ASSERT_EQ(cloud.size(), 64365u);

    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string bytes = buffer.str();
    const std::size_t body = bytes.find("end_header\n") + std::strlen("end_header\n");
    constexpr std::size_t record = 6 * 4 + 3;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        float xyz[3];
        std::memcpy(xyz, bytes.data() + body + i * record, sizeof(xyz));
        for (int axis = 0; axis < 3; ++axis)
            ASSERT_EQ(cloud.points[i][axis], static_cast<double>(xyz[axis])) << "vertex " << i;
    }
}

// geb079.bt: octomap itself says which voxels are occupied; the cloud must hold exactly one point
// per occupied voxel at the file's resolution.
TEST(OctomapBtReader, Geb079MatchesOctomapOccupancy)
{
    AOCTOMAP_REQUIRE_DATA("pointclouds/geb079.bt");
    const std::string path = test::dataPath("pointclouds/geb079.bt");
    const PointCloud cloud = readPointCloud(path);

    octomap::OcTree tree(0.1);
    ASSERT_TRUE(tree.readBinary(path));
    std::uint64_t voxels = 0;
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
        if (tree.isNodeOccupied(*it))
        {
            const std::uint64_t edge = std::uint64_t{1} << (16 - it.getDepth());
            voxels += edge * edge * edge;
        }
    EXPECT_EQ(cloud.size(), voxels);
    EXPECT_EQ(cloud.size(), 185673u);

    std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey &, const octomap::OcTreeKey &)> distinct(
        [](const octomap::OcTreeKey &a, const octomap::OcTreeKey &b) {
            return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
        });
    for (const Point3 &p : cloud.points)
    {
        const octomap::OcTreeNode *node = tree.search(p.x(), p.y(), p.z());
        ASSERT_NE(node, nullptr);
        ASSERT_TRUE(tree.isNodeOccupied(node));
        distinct.insert(tree.coordToKey(p.x(), p.y(), p.z()));
    }
    EXPECT_EQ(distinct.size(), cloud.size()) << "each occupied voxel exactly once";
}
