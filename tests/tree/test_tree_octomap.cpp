// The .bt export, read back by octomap's own reader and by ours: the same occupied cells.

#include "aoctomap/tree/tree_octomap.h"

#include "aoctomap/io/point_cloud_io.h"
#include "test_support.h"

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <set>

using namespace aoctomap;

namespace
{
    std::set<std::array<long, 3>> cellsOf(const std::vector<Eigen::Vector3d> &centres, double edge)
    {
        std::set<std::array<long, 3>> cells;
        for (const auto &c : centres)
            cells.insert({std::lround(std::floor(c.x() / edge)), std::lround(std::floor(c.y() / edge)),
                          std::lround(std::floor(c.z() / edge))});
        return cells;
    }
}  // namespace

TEST(OctomapExport, RoomScanLeavesAreTheOccupiedVoxels)
{
    const PointCloud scan = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    AdaptiveTree<3> tree(scan, TreeResolution::leafSize(0.125));  // a power of two: exact in float
    std::vector<AdaptiveTree<3>::NodeIndex> some;
    tree.forEachLeaf([&](auto leaf) {
        if (some.size() < 50)
            some.push_back(leaf);
    });
    tree.subdivide(some);

    std::vector<Eigen::Vector3d> expected;  // finest cells covered by the leaves
    const double edge = tree.cellSize(tree.maxDepth());
    tree.forEachLeaf([&](auto leaf) {
        const int span = 1 << (tree.maxDepth() - tree.node(leaf).depth);
        const Eigen::Vector3d corner = tree.splitBoundary(leaf).min();
        for (int i = 0; i < span; ++i)
            for (int j = 0; j < span; ++j)
                for (int k = 0; k < span; ++k)
                    expected.push_back(corner + edge * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
    });

    const std::string path = test::tmpPath("room_scan1_tree.bt");
    writeOctomapBt(tree, path);

    octomap::OcTree map(0.1);
    ASSERT_TRUE(map.readBinary(path));
    EXPECT_DOUBLE_EQ(map.getResolution(), edge);
    std::vector<Eigen::Vector3d> occupied;
    for (auto it = map.begin_leafs(); it != map.end_leafs(); ++it)
        if (map.isNodeOccupied(*it))
        {
            const double size = it.getSize();
            const int span = static_cast<int>(std::lround(size / edge));
            const Eigen::Vector3d corner = Eigen::Vector3d(it.getX(), it.getY(), it.getZ()) - Eigen::Vector3d::Constant(size / 2);
            for (int i = 0; i < span; ++i)
                for (int j = 0; j < span; ++j)
                    for (int k = 0; k < span; ++k)
                        occupied.push_back(corner + edge * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        }
    EXPECT_EQ(cellsOf(occupied, edge), cellsOf(expected, edge));

    // Our own reader expands the same voxels.
    std::vector<Eigen::Vector3d> ours;
    for (const Point3 &p : readPointCloud(path).points)
        ours.push_back(p);
    EXPECT_EQ(cellsOf(ours, edge), cellsOf(expected, edge));
}
