// Real files of the data set the readers must decode: frag_115.ply against its bytes decoded by
// hand, geb079.bt against OctoMap's own reading (point counts and bounds of every staged cloud:
// test_staged_clouds.cpp).

#include "aoctomap/io/point_cloud_io.h"

#include "test_support.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

using namespace aoctomap;

// frag_115.ply has vertex x y z nx ny nz (float) red green blue (uchar) and a face list after
// them: decode the vertex block by hand and compare every point.
TEST(PlyReader, Frag115MatchesHandDecodedVertices)
{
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
