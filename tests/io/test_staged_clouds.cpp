// Every reader on the staged real clouds: point counts and bounds as listed in the data's
// SOURCES.md (decoded independently when the data set was staged). tests/data's copies in the
// default suite, every cloud of the full set in the long suite (test_support.h).

#include "aoctomap/io/point_cloud_io.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cctype>
#include <string>

using namespace aoctomap;

namespace
{
    struct RealCloud
    {
        const char *file;
        CloudFormat format;
        std::size_t points;
        double min[3], max[3];  ///< as SOURCES.md prints them, 2 decimals
        bool inRepo = false;    ///< tests/data has a copy
    };

    const RealCloud realClouds[] = {
        {"capture0001.pcd", CloudFormat::Pcd, 249647, {-1.72, -1.20, 1.51}, {1.22, 0.78, 3.16}},
        {"capture0002.pcd", CloudFormat::Pcd, 249931, {-1.69, -1.19, 1.54}, {1.26, 0.77, 3.10}},
        {"office1.pcd", CloudFormat::Pcd, 254456, {-2.65, -2.20, 1.83}, {1.50, 1.58, 5.36}},
        {"redwood_livingroom_fragment.pcd", CloudFormat::Pcd, 113662, {1.15, 0.82, 0.73}, {3.52, 2.76, 1.53}},
        {"room_scan1.pcd", CloudFormat::Pcd, 112586, {-13.80, -6.49, -1.35}, {15.45, 7.98, 1.71}, true},
        {"octomap_scan.dat", CloudFormat::Xyz, 88206, {-0.08, -15.10, -1.04}, {27.16, 16.46, 10.11}},
    };

    void PrintTo(const RealCloud &cloud, std::ostream *out)
    {
        *out << cloud.file;
    }

    class RealCloudTest : public ::testing::TestWithParam<RealCloud>
    {
    };
}  // namespace

TEST_P(RealCloudTest, CountAndBoundsMatchSources)
{
    const RealCloud &expected = GetParam();
    const std::string relative = std::string("pointclouds/") + expected.file;
    AOCTOMAP_REQUIRE_STAGED(relative);
    const std::string path = test::stagedPath(relative);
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

INSTANTIATE_TEST_SUITE_P(Staged, RealCloudTest, ::testing::ValuesIn(test::stagedCases(realClouds)), [](const auto &testInfo) {
    std::string name = testInfo.param.file;
    for (char &c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
});
