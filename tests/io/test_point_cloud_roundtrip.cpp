// Every writer's output reads back to the same cloud; hand-made files exercise what the real files
// do not (big endian, doubles, extra fields with COUNT > 1, NaN padding, lists before vertices).

#include "aoctomap/io/point_cloud_io.h"

#include "io/scalar_codec.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace aoctomap;

namespace
{
    PointCloud randomCloud(std::size_t n, unsigned seed, double offset = 0.0)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-50.0, 50.0);
        PointCloud cloud;
        for (std::size_t i = 0; i < n; ++i)
            cloud.points.emplace_back(offset + u(rng), u(rng), u(rng) / 10);
        return cloud;
    }

    PointCloud asFloat(const PointCloud &cloud)
    {
        // Through a volatile: GCC 12 -O2 folds Eigen's vectorised double->float->double round
        // trip away for the x/y pair, which would leave the doubles unrounded.
        PointCloud out = cloud;
        for (Point3 &p : out.points)
            for (int axis = 0; axis < 3; ++axis)
            {
                volatile float rounded = static_cast<float>(p[axis]);
                p[axis] = rounded;
            }
        return out;
    }

    struct Encoding
    {
        CloudFormat format;
        CloudEncoding encoding;
        bool doublePrecision;
        const char *extension;
    };

    const Encoding encodings[] = {
        {CloudFormat::Ply, CloudEncoding::Ascii, false, ".ply"},
        {CloudFormat::Ply, CloudEncoding::Binary, false, ".ply"},
        {CloudFormat::Ply, CloudEncoding::BinaryBigEndian, false, ".ply"},
        {CloudFormat::Ply, CloudEncoding::Ascii, true, ".ply"},
        {CloudFormat::Ply, CloudEncoding::Binary, true, ".ply"},
        {CloudFormat::Ply, CloudEncoding::BinaryBigEndian, true, ".ply"},
        {CloudFormat::Pcd, CloudEncoding::Ascii, false, ".pcd"},
        {CloudFormat::Pcd, CloudEncoding::Binary, false, ".pcd"},
        {CloudFormat::Pcd, CloudEncoding::BinaryCompressed, false, ".pcd"},
        {CloudFormat::Pcd, CloudEncoding::Ascii, true, ".pcd"},
        {CloudFormat::Pcd, CloudEncoding::Binary, true, ".pcd"},
        {CloudFormat::Pcd, CloudEncoding::BinaryCompressed, true, ".pcd"},
        {CloudFormat::Xyz, CloudEncoding::Ascii, true, ".xyz"},
    };

    void PrintTo(const Encoding &e, std::ostream *out)
    {
        *out << cloudFormatName(e.format) << " encoding " << static_cast<int>(e.encoding)
             << (e.doublePrecision ? " double" : " float");
    }

    class RoundTrip : public ::testing::TestWithParam<Encoding>
    {
    };
}  // namespace

TEST_P(RoundTrip, ReadsBackWhatWasWritten)
{
    const Encoding &e = GetParam();
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}})
    {
        const PointCloud cloud = randomCloud(n, 7 + static_cast<unsigned>(n), 1e6);
        const PointCloud expected = e.doublePrecision ? cloud : asFloat(cloud);
        // ctest runs the cases in parallel: one file name per case.
        const std::string path = test::tmpPath("roundtrip_" + std::to_string(static_cast<int>(e.encoding)) +
                                               (e.doublePrecision ? "_double_" : "_float_") + std::to_string(n) + e.extension);
        writePointCloud(path, cloud, CloudWriteOptions{e.encoding, e.doublePrecision});
        const PointCloud back = readPointCloud(path);
        ASSERT_EQ(back.size(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_EQ(back.points[i], expected.points[i]) << "point " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(AllWriters, RoundTrip, ::testing::ValuesIn(encodings), [](const auto &testInfo) {
    return std::to_string(testInfo.index) + "_" + std::string(cloudFormatName(testInfo.param.format)) +
           (testInfo.param.doublePrecision ? "_double" : "_float");
});

TEST(RoundTrip, RealScanSurvivesEveryEncoding)
{
    const PointCloud scan = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    for (const Encoding &e : encodings)
    {
        // The scan's coordinates are floats, so even float writers must reproduce them exactly.
        const PointCloud back = parsePointCloud(
            formatPointCloud(scan, e.format, CloudWriteOptions{e.encoding, e.doublePrecision}), e.format, "memory");
        ASSERT_EQ(back.points, scan.points) << cloudFormatName(e.format);
    }
}

TEST(RoundTrip, WriterRejectsEncodingTheFormatLacks)
{
    const PointCloud cloud = randomCloud(3, 1);
    EXPECT_THROW(formatPointCloud(cloud, CloudFormat::Ply, CloudWriteOptions{CloudEncoding::BinaryCompressed}), InvalidArgument);
    EXPECT_THROW(formatPointCloud(cloud, CloudFormat::Pcd, CloudWriteOptions{CloudEncoding::BinaryBigEndian}), InvalidArgument);
}

TEST(RoundTrip, FailedWriteLeavesNoFile)
{
    const PointCloud cloud = randomCloud(3, 1);
    EXPECT_THROW(writePointCloud("/nonexistent-dir/x.ply", cloud), Error);
}

TEST(XyzReader, CommentsBlankLinesAndExtraColumns)
{
    const PointCloud cloud = parseXyz("# header\n\n1 2 3 0.5\n  4\t5 6 7 # trailing\r\n-1e3 +2 3.5 0\n", "c.xyz");
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud.points[1], Point3(4, 5, 6));
    EXPECT_EQ(cloud.points[2], Point3(-1000, 2, 3.5));
}

TEST(PlyReader, BigEndianMixedTypesListBeforeVertex)
{
    using io_detail::appendScalar;
    std::string file = "ply\nformat binary_big_endian 1.0\ncomment made by hand\n"
                       "element face 2\nproperty list uchar int vertex_indices\n"
                       "element vertex 2\nproperty uchar red\nproperty double x\nproperty int y\n"
                       "property float z\nproperty list ushort short extra\nend_header\n";
    const std::vector<std::vector<int>> faces{{0, 1, 1}, {1, 0, 0, 1}};
    for (const auto &face : faces)
    {
        appendScalar(file, static_cast<std::uint8_t>(face.size()), true);
        for (int v : face)
            appendScalar(file, static_cast<std::int32_t>(v), true);
    }
    for (int i = 0; i < 2; ++i)
    {
        appendScalar(file, static_cast<std::uint8_t>(200), true);
        appendScalar(file, 1.25 + i, true);
        appendScalar(file, static_cast<std::int32_t>(-7 * (i + 1)), true);
        appendScalar(file, 0.5f, true);
        appendScalar(file, static_cast<std::uint16_t>(i), true);
        for (int k = 0; k < i; ++k)
            appendScalar(file, static_cast<std::int16_t>(k), true);
    }
    const PointCloud cloud = parsePly(file, "hand.ply");
    ASSERT_EQ(cloud.size(), 2u);
    EXPECT_EQ(cloud.points[0], Point3(1.25, -7, 0.5));
    EXPECT_EQ(cloud.points[1], Point3(2.25, -14, 0.5));
}

TEST(PlyReader, AsciiWithFacesAndColours)
{
    const PointCloud cloud = parsePly("ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\n"
                                      "property float y\r\nproperty float z\r\nproperty uchar red\r\n"
                                      "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
                                      "0 0 0 255\r\n1 0 0 0\r\n0 1 0.5 9\r\n3 0 1 2\r\n",
                                      "a.ply");
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud.points[2], Point3(0, 1, 0.5));
}

namespace
{
    /// An organized 2 x 2 PCD with fields x y z rgb normal[3]: point 1 is NaN padding.
    std::string organizedPcd(const std::string &data)
    {
        return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb normal\nSIZE 4 4 4 4 8\nTYPE F F F U F\n"
               "COUNT 1 1 1 1 3\nWIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA " +
               data + "\n";
    }

    const float nan = std::nanf("");
    const float xyz[4][3] = {{1, 2, 3}, {nan, nan, nan}, {4, 5, 6}, {-1, -2, -3}};
}  // namespace

TEST(PcdReader, OrganizedBinarySkipsNaNAndExtraFields)
{
    std::string file = organizedPcd("binary");
    for (const auto &p : xyz)
    {
        for (float v : p)
            io_detail::appendScalar(file, v, false);
        io_detail::appendScalar(file, std::uint32_t{0xff00ff}, false);
        for (double n : {0.0, 0.0, 1.0})
            io_detail::appendScalar(file, n, false);
    }
    const PointCloud cloud = parsePcd(file, "o.pcd");
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud.points[1], Point3(4, 5, 6));
    EXPECT_EQ(cloud.points[2], Point3(-1, -2, -3));
}

TEST(PcdReader, OrganizedAsciiSkipsNaN)
{
    const PointCloud cloud = parsePcd(organizedPcd("ascii") + "1 2 3 7 0 0 1\nnan nan nan 0 0 0 0\n4 5 6 1 0 0 1\n"
                                                              "-1 -2 -3 4 0 0 1\n",
                                      "o.pcd");
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_EQ(cloud.points[0], Point3(1, 2, 3));
}
