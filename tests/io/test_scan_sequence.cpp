// Scan sequences: frames of a simulated sensor written and read back (with and without misses), and every malformed
// poses.csv row refused at its line.

#include "aoctomap/io/scan_sequence.h"

#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/range_sensor.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

using namespace aoctomap;
using ::testing::HasSubstr;

TEST(ScanSequence, FramesOfTheRoomRoundTrip)
{
    const PointCloud room = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    const AdaptiveTree<3> world(room, TreeResolution::leafSize(0.1));
    const RangeSensor<3> sensor(ringBeams(hdl32Elevations(), 256), {30, 0.05, 0.01, 7});
    const Box3 b = room.bounds();
    const std::string dir = test::freshTmpPath("sequence_roundtrip");
    ScanSequenceWriter writer(dir);
    std::vector<PointCloud> written;
    std::map<std::size_t, PointCloud> writtenMisses;
    for (std::uint64_t f = 0; f < 4; ++f)
    {
        ScanPose pose;
        pose.frame = 10 + 2 * f;  // any increasing numbers
        pose.t = 0.1 * static_cast<double>(f);
        pose.origin = (b.min + b.max) / 2 + Point3(0.3 * static_cast<double>(f), 0, 0);
        pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * static_cast<double>(f), Eigen::Vector3d::UnitZ()));
        written.push_back(sensor.scan(world, pose.origin, pose.orientation, f));
        if (f % 2 == 0)
            writer.write(pose, written.back());
        else
        {
            // Misses are points at the range along beams; any cloud round-trips the same way.
            PointCloud misses;
            for (std::size_t k = 0; k < written.back().size(); k += 7)
                misses.points.push_back(pose.origin + 30 * (written.back().points[k] - pose.origin).normalized());
            writer.write(pose, written.back(), misses);
            writtenMisses[f] = misses;
        }
    }
    const ScanSequence sequence(dir);
    ASSERT_EQ(sequence.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
    {
        const ScanPose &a = writer.poses()[i], &r = sequence.poses()[i];
        EXPECT_EQ(r.frame, a.frame);
        EXPECT_EQ(r.t, a.t);
        EXPECT_EQ(r.origin, a.origin);
        EXPECT_EQ(r.orientation.coeffs(), a.orientation.coeffs());
        const PointCloud hits = sequence.hits(i);
        ASSERT_EQ(hits.size(), written[i].size());
        for (std::size_t k = 0; k < hits.size(); ++k)
            EXPECT_LE((hits.points[k] - written[i].points[k]).norm(), 1e-5);  // float32 in the PCD
        const PointCloud misses = sequence.misses(i);
        if (i % 2 == 0)
        {
            EXPECT_TRUE(misses.empty()) << "a frame written without misses has none";
            continue;
        }
        ASSERT_GT(misses.size(), 10u);
        ASSERT_EQ(misses.size(), writtenMisses[i].size());
        for (std::size_t k = 0; k < misses.size(); ++k)
            EXPECT_LE((misses.points[k] - writtenMisses[i].points[k]).norm(), 1e-4);
    }
    EXPECT_TRUE(std::filesystem::exists(dir + "/misses/000012.pcd"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/misses/000010.pcd"));
    EXPECT_THROW(sequence.misses(4), InvalidArgument);
    EXPECT_TRUE(std::filesystem::exists(dir + "/frames/000016.pcd"));
    EXPECT_THROW(sequence.hits(4), InvalidArgument);
    EXPECT_THROW(ScanSequenceWriter{dir}, Error);  // poses.csv is there: a new folder only
}

TEST(ScanSequence, TheWriterRefusesBadPosesAndWritesNothing)
{
    const std::string dir = test::freshTmpPath("sequence_refused");
    ScanSequenceWriter writer(dir);
    PointCloud hits;
    hits.points.emplace_back(1, 2, 3);
    ScanPose pose;
    pose.frame = 5;
    pose.t = 1;
    writer.write(pose, hits);
    const std::string before = test::slurp(dir + "/poses.csv");
    ScanPose bad = pose;  // frame not increasing
    EXPECT_THROW(writer.write(bad, hits), InvalidArgument);
    bad = pose;
    bad.frame = 6;
    bad.t = 0.5;  // time going back
    EXPECT_THROW(writer.write(bad, hits), InvalidArgument);
    bad.t = 2;
    bad.orientation = Eigen::Quaterniond(1, 1, 0, 0);  // not unit
    EXPECT_THROW(writer.write(bad, hits), InvalidArgument);
    bad.orientation = Eigen::Quaterniond::Identity();
    bad.origin = Point3(0, std::nan(""), 0);
    EXPECT_THROW(writer.write(bad, hits), InvalidArgument);
    EXPECT_EQ(test::slurp(dir + "/poses.csv"), before);
    EXPECT_FALSE(std::filesystem::exists(scanFramePath(dir, 6)));
    EXPECT_EQ(writer.poses().size(), 1u);
}

TEST(ScanSequence, MalformedTablesNameTheirLine)
{
    const std::string dir = test::freshTmpPath("sequence_malformed");
    ScanSequenceWriter writer(dir);
    PointCloud hits;
    hits.points.emplace_back(1, 2, 3);
    ScanPose pose;
    writer.write(pose, hits);
    pose.frame = 1;
    writer.write(pose, hits);
    const std::string header = "frame,t,x,y,z,qx,qy,qz,qw\n", good = "0,0,0,0,0,0,0,0,1\n";
    struct Case
    {
        std::string table, message;
        std::size_t line;
    };
    const Case cases[] = {
        {"frame,t,x,y,z\n" + good, "the first line must be the header", 1},
        {header + "0,0,0,0,0,0,0,1\n", "expected 9 comma-separated fields", 2},
        {header + "0,0,0,zero,0,0,0,0,1\n", "y 'zero' is not a number", 2},
        {header + "-1,0,0,0,0,0,0,0,1\n", "frame '-1' is not a whole number", 2},
        {header + good + good, "frame 0 does not follow frame 0", 3},
        {header + "1,1,0,0,0,0,0,0,1\n" + "0,0,0,0,0,0,0,0,1\n", "frame 0 does not follow frame 1", 3},
        {header + "0,1,0,0,0,0,0,0,1\n" + "1,0.5,0,0,0,0,0,0,1\n", "is before the previous frame's", 3},
        {header + "0,0,0,0,0,0,0,0,2\n", "not a unit quaternion", 2},
        {header + good + "7,0,0,0,0,0,0,0,1\n", "000007.pcd is missing", 3},
    };
    for (const Case &c : cases)
    {
        std::ofstream(dir + "/poses.csv") << c.table;
        try
        {
            const ScanSequence sequence(dir);
            ADD_FAILURE() << "accepted: " << c.table;
        }
        catch (const ParseError &e)
        {
            EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.table;
            EXPECT_THAT(e.what(), HasSubstr("poses.csv"));
            EXPECT_EQ(e.position(), c.line) << e.what();
        }
    }
    EXPECT_THROW(ScanSequence(test::tmpPath("sequence_nowhere")), ParseError);
}
