// Malformed, truncated and inconsistent clouds: each gives a ParseError that names the file, the
// line or byte offset and what was expected, and never a partial cloud, a crash or a huge
// allocation.

#include "aoctomap/io/point_cloud_io.h"

#include "io/scalar_codec.h"
#include "test_support.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace aoctomap;
using ::testing::HasSubstr;

namespace
{
    struct BadFile
    {
        const char *label;
        CloudFormat format;
        std::string bytes;
        ParseError::Unit unit;
        std::size_t position;  ///< line (1-based) or byte offset; ~0 = do not check
        std::string message;
    };

    constexpr std::size_t anywhere = ~std::size_t{0};

    std::string pcdHeader(const std::string &data, const std::string &points = "2", const std::string &fields = "x y z",
                          const std::string &size = "4 4 4", const std::string &type = "F F F")
    {
        return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT 1 1 1\nWIDTH " + points +
               "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n";
    }

    std::string floats(std::initializer_list<float> values)
    {
        std::string out;
        for (float v : values)
            io_detail::appendScalar(out, v, false);
        return out;
    }

    std::string uint32s(std::initializer_list<std::uint32_t> values)
    {
        std::string out;
        for (std::uint32_t v : values)
            io_detail::appendScalar(out, v, false);
        return out;
    }

    const std::string plyFloatHeader = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
                                       "property float y\nproperty float z\nend_header\n";

    std::vector<BadFile> badFiles()
    {
        const std::string pcdBinary = pcdHeader("binary");
        const std::string pcdCompressed = pcdHeader("binary_compressed");
        const std::string btHeader = "# Octomap OcTree binary file\nid OcTree\nsize 3\nres 0.1\ndata\n";
        return {
            // XYZ
            {"xyz_word", CloudFormat::Xyz, "1 2 3\n4 5 6\n7 abc 9\n", ParseError::Unit::Line, 3,
             "column 2: expected a number, found 'abc'"},
            {"xyz_nan", CloudFormat::Xyz, "1 2 3\nnan 5 6\n", ParseError::Unit::Line, 2, "is not finite"},
            {"xyz_inf", CloudFormat::Xyz, "1 2 inf\n", ParseError::Unit::Line, 1, "'inf' is not finite"},
            {"xyz_two_columns", CloudFormat::Xyz, "# c\n1 2\n", ParseError::Unit::Line, 2, "expected 'x y z', found 2 column(s)"},
            {"xyz_ragged", CloudFormat::Xyz, "1 2 3\n1 2 3 4\n", ParseError::Unit::Line, 2, "expected 3 columns"},
            {"xyz_trailing_junk", CloudFormat::Xyz, "1 2 3x\n", ParseError::Unit::Line, 1, "found '3x'"},
            // PLY header
            {"ply_magic", CloudFormat::Ply, "plx\nformat ascii 1.0\n", ParseError::Unit::Line, 1, "expected 'ply'"},
            {"ply_no_end_header", CloudFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 1\n", ParseError::Unit::Line, 3,
             "without 'end_header'"},
            {"ply_format", CloudFormat::Ply, "ply\nformat binary_middle_endian 1.0\nend_header\n", ParseError::Unit::Line, 2,
             "unknown PLY format 'binary_middle_endian'"},
            {"ply_type", CloudFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
             ParseError::Unit::Line, 4, "unknown property type 'float128'"},
            {"ply_no_z", CloudFormat::Ply,
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
             ParseError::Unit::Line, 3, "no property 'z'"},
            {"ply_no_vertex", CloudFormat::Ply, "ply\nformat ascii 1.0\nelement face 0\nend_header\n", ParseError::Unit::Line, 4,
             "no 'element vertex'"},
            {"ply_negative_count", CloudFormat::Ply, "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n",
             ParseError::Unit::Line, 3, "count >= 0"},
            {"ply_property_first", CloudFormat::Ply, "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
             ParseError::Unit::Line, 3, "before any 'element'"},
            // PLY body
            {"ply_ascii_short", CloudFormat::Ply,
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n",
             ParseError::Unit::Line, 9, "file ends inside element 'vertex' record 2 of 3"},
            {"ply_ascii_extra_value", CloudFormat::Ply,
             "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3 4\n5 6 7\n",
             ParseError::Unit::Line, 8, "more values than its 3 properties"},
            {"ply_ascii_word", CloudFormat::Ply,
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 two 3\n",
             ParseError::Unit::Line, 8, "property 'y': expected a number, found 'two'"},
            {"ply_ascii_nan", CloudFormat::Ply,
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 nan 3\n",
             ParseError::Unit::Line, 8, "non-finite coordinate"},
            {"ply_binary_truncated", CloudFormat::Ply, plyFloatHeader + floats({1, 2, 3, 4, 5}), ParseError::Unit::Byte,
             plyFloatHeader.size() + 20, "24 bytes from byte " + std::to_string(plyFloatHeader.size()) + ", 20 present"},
            {"ply_binary_huge_count", CloudFormat::Ply,
             "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000000\nproperty double x\nproperty double y\nproperty double z\nend_header\n" +
                 floats({1, 2}),
             ParseError::Unit::Byte, anywhere, "file ends inside element 'vertex': 4000000000000 records"},
            {"ply_binary_inf", CloudFormat::Ply, plyFloatHeader + floats({1, 2, 3, 4, INFINITY, 6}), ParseError::Unit::Byte,
             plyFloatHeader.size() + 12, "vertex 1 has a non-finite coordinate"},
            {"ply_binary_list_cut", CloudFormat::Ply,
             "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty list uint float extra\nend_header\n" +
                 floats({1, 2, 3}) + uint32s({4000000000u}) + floats({1, 2}),
             ParseError::Unit::Byte, anywhere, "file ends inside element 'vertex' record 0"},
            // PCD header
            {"pcd_fields_size_mismatch", CloudFormat::Pcd,
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n", ParseError::Unit::Line, 3,
             "SIZE has 2 entries, FIELDS has 3"},
            {"pcd_no_data", CloudFormat::Pcd, "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\n",
             ParseError::Unit::Line, 6, "without a DATA line"},
            {"pcd_points_mismatch", CloudFormat::Pcd,
             pcdHeader("ascii", "2").replace(pcdHeader("ascii", "2").find("POINTS 2"), 8, "POINTS 5"), ParseError::Unit::Line, 10,
             "POINTS 5 differs from WIDTH x HEIGHT = 2"},
            {"pcd_bad_type", CloudFormat::Pcd, pcdHeader("ascii", "1", "x y z", "4 4 2", "F F F"), ParseError::Unit::Line, 4,
             "field 'z' has TYPE F with SIZE 2"},
            {"pcd_no_y", CloudFormat::Pcd, pcdHeader("ascii", "1", "x q z"), ParseError::Unit::Line, 10,
             "FIELDS has no 'y' field"},
            {"pcd_version", CloudFormat::Pcd, "VERSION 0.5\n", ParseError::Unit::Line, 1, "expected 'VERSION 0.7'"},
            {"pcd_data_kind", CloudFormat::Pcd, pcdHeader("zipped"), ParseError::Unit::Line, 10, "unknown DATA kind 'zipped'"},
            {"pcd_keyword", CloudFormat::Pcd, "VERSION 0.7\nFOO 1\n", ParseError::Unit::Line, 2, "unknown header keyword 'FOO'"},
            // PCD body
            {"pcd_ascii_short", CloudFormat::Pcd, pcdHeader("ascii") + "1 2 3\n", ParseError::Unit::Line, 11,
             "file ends after 1 of 2 points"},
            {"pcd_ascii_long", CloudFormat::Pcd, pcdHeader("ascii") + "1 2 3\n4 5 6\n7 8 9\n", ParseError::Unit::Line, 13,
             "more points than the 2"},
            {"pcd_ascii_inf", CloudFormat::Pcd, pcdHeader("ascii") + "1 2 3\n4 inf 6\n", ParseError::Unit::Line, 12,
             "infinite coordinate"},
            {"pcd_ascii_columns", CloudFormat::Pcd, pcdHeader("ascii") + "1 2 3\n4 5\n", ParseError::Unit::Line, 12,
             "expected 3 values per point, found 2"},
            {"pcd_binary_truncated", CloudFormat::Pcd, pcdBinary + floats({1, 2, 3, 4}), ParseError::Unit::Byte,
             pcdBinary.size() + 16, "2 points of 12 bytes need 24 bytes"},
            {"pcd_binary_inf", CloudFormat::Pcd, pcdBinary + floats({1, 2, 3, -INFINITY, 5, 6}), ParseError::Unit::Byte,
             pcdBinary.size() + 12, "point 1 has an infinite coordinate"},
            {"pcd_compressed_no_sizes", CloudFormat::Pcd, pcdCompressed + "ab", ParseError::Unit::Byte, pcdCompressed.size(),
             "before the binary_compressed sizes"},
            {"pcd_compressed_size_mismatch", CloudFormat::Pcd, pcdCompressed + uint32s({4, 20}) + "abcd", ParseError::Unit::Byte,
             pcdCompressed.size() + 4, "uncompressed size 20 differs from 2 points x 12 bytes = 24"},
            {"pcd_compressed_cut", CloudFormat::Pcd, pcdCompressed + uint32s({100, 24}) + "abcd", ParseError::Unit::Byte,
             pcdCompressed.size(), "compressed size 100 exceeds the 4 bytes after it"},
            {"pcd_compressed_corrupt", CloudFormat::Pcd, pcdCompressed + uint32s({4, 24}) + "\xff\xff\xff\xff",
             ParseError::Unit::Byte, pcdCompressed.size() + 8, "corrupt LZF data"},
            {"pcd_compressed_impossible_ratio", CloudFormat::Pcd,
             pcdHeader("binary_compressed", "100000000") + uint32s({4, 1200000000u}) + "abcd", ParseError::Unit::Byte, anywhere,
             "impossible for LZF data of 4 bytes"},
            // OctoMap .bt
            {"bt_magic", CloudFormat::OctomapBt, "# Octomap OcTree file\nid OcTree\n", ParseError::Unit::Line, 1,
             "expected '# Octomap OcTree binary file'"},
            {"bt_type", CloudFormat::OctomapBt, "# Octomap OcTree binary file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n",
             ParseError::Unit::Line, 2, "'ColorOcTree' is not supported"},
            {"bt_res", CloudFormat::OctomapBt, "# Octomap OcTree binary file\nid OcTree\nsize 1\nres -1\ndata\n",
             ParseError::Unit::Line, 4, "expected a resolution > 0"},
            {"bt_truncated", CloudFormat::OctomapBt, btHeader + std::string("\x03\x00", 2), ParseError::Unit::Byte,
             btHeader.size() + 2, "file ends inside the node stream after 1 nodes"},
            {"bt_size_mismatch", CloudFormat::OctomapBt, btHeader + std::string("\x01\x00", 2), ParseError::Unit::Byte,
             btHeader.size(), "header says size 3 but the stream holds 2 nodes"},
        };
    }

    void PrintTo(const BadFile &bad, std::ostream *out)
    {
        *out << bad.label;
    }

    class Malformed : public ::testing::TestWithParam<BadFile>
    {
    };
}  // namespace

TEST_P(Malformed, GivesPreciseError)
{
    const BadFile &bad = GetParam();
    const std::string name = std::string(bad.label) + ".in";
    try
    {
        const PointCloud cloud = parsePointCloud(bad.bytes, bad.format, name);
        FAIL() << "parsed " << cloud.size() << " points from a malformed file";
    }
    catch (const ParseError &e)
    {
        EXPECT_EQ(e.file(), name);
        EXPECT_EQ(e.unit(), bad.unit) << e.what();
        if (bad.position != anywhere)
        {
            EXPECT_EQ(e.position(), bad.position) << e.what();
        }
        EXPECT_THAT(e.what(), HasSubstr(bad.message));
        EXPECT_THAT(e.what(), HasSubstr(name));
    }
}

INSTANTIATE_TEST_SUITE_P(Kinds, Malformed, ::testing::ValuesIn(badFiles()),
                         [](const auto &testInfo) { return std::string(testInfo.param.label); });

TEST(Malformed, BtInnerNodeBelowFinestDepth)
{
    // 16 nested inner nodes: the 16th would put children below depth 16.
    std::string bytes = "# Octomap OcTree binary file\nid OcTree\nsize 99\nres 0.1\ndata\n";
    for (int i = 0; i < 17; ++i)
        bytes += std::string("\x03\x00", 2);
    EXPECT_THAT([&] { parseOctomapBt(bytes, "deep.bt"); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("has children, but depth 16 is the finest")));
}

TEST(Malformed, BtPrunedLeavesPastThePointLimit)
{
    // A pruned occupied leaf at depth 14 (4 x 4 x 4 voxels) below a chain of inner nodes: 64
    // points, refused under a limit of 63. (A 10-minute fuzzing run found files of a few
    // kilobytes that expand to 10^8 points: the limit counted free leaves instead of occupied
    // ones, so it never applied.)
    std::string chain = "# Octomap OcTree binary file\nid OcTree\nsize 15\nres 0.1\ndata\n";
    for (int depth = 0; depth < 13; ++depth)
        chain += std::string("\x03\x00", 2);
    chain += std::string("\x02\x00", 2);  // child 0: code 2, an occupied leaf (1 would be free)
    EXPECT_EQ(parseOctomapBt(chain, "chain.bt", 64).size(), 64u);
    EXPECT_THAT([&] { parseOctomapBt(chain, "chain.bt", 63); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("expand to more than 63 voxels")));
    // Eight occupied children of the root: 2^48 voxels, refused at the default limit at once.
    const std::string root = "# Octomap OcTree binary file\nid OcTree\nsize 9\nres 0.1\ndata\n" + std::string("\xaa\xaa", 2);
    EXPECT_THAT([&] { parseOctomapBt(root, "root.bt"); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("expand to more than 200000000 voxels")));
    // A root without children, which octomap reads as one occupied leaf over the whole tree (a
    // fuzzing run found this one too).
    const std::string bare = "# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.1\ndata\n" + std::string("\0\0", 2);
    EXPECT_THAT([&] { parseOctomapBt(bare, "bare.bt"); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("the root has no children")));
}

TEST(Malformed, FuzzFindingsFailCleanly)
{
    // Inputs the fuzz targets found (tests/fuzz/regressions), each with the answer it must get.
    const std::string dir = AOCTOMAP_FUZZ_REGRESSIONS;
    EXPECT_THAT([&] { readPointCloud(dir + "/octomapbt-pruned-expansion.bt"); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("expand to more than 200000000 voxels")));
    EXPECT_THAT([&] { readPointCloud(dir + "/octomapbt-root-without-children.bt"); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("the root has no children")));
    // An ascii element with a huge count and no properties: its records hold nothing, and the
    // reader once looped over them all (a 10-minute fuzzing run found it; a relapse hangs here).
    EXPECT_THROW(readPointCloud(dir + "/ply-ascii-element-without-properties.ply"), ParseError);
    const std::string empty = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                              "property float z\nelement face 1000000000000000000\nend_header\n1 2 3\n";
    EXPECT_EQ(parsePly(empty, "empty_faces.ply").size(), 1u);
}

TEST(Malformed, MissingFileAndUnknownExtension)
{
    EXPECT_THAT([] { readPointCloud("/no/such/file.pcd"); },
                ::testing::ThrowsMessage<ParseError>(HasSubstr("/no/such/file.pcd: cannot open file for reading")));
    EXPECT_THAT([] { readPointCloud("cloud.las"); },
                ::testing::ThrowsMessage<Error>(HasSubstr("unknown point-cloud extension '.las'")));
}

TEST(Malformed, EveryTruncationOfARealFileFailsCleanly)
{
    // Cut a compressed and a binary encoding of the same small cloud at every byte: each cut must
    // give a ParseError (never a partial cloud).
    PointCloud cloud = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    cloud.points.resize(40);
    for (CloudEncoding encoding : {CloudEncoding::Binary, CloudEncoding::BinaryCompressed})
    {
        const std::string full = formatPcd(cloud, encoding, false);
        for (std::size_t cut = 0; cut + 1 < full.size(); ++cut)
            EXPECT_THROW(parsePcd(std::string_view(full).substr(0, cut), "cut.pcd"), ParseError) << "cut at " << cut;
    }
    // Text cut inside a number can still read as a shorter number; cut at line ends instead:
    // every missing line is a missing point, which POINTS catches.
    const std::string ascii = formatPcd(cloud, CloudEncoding::Ascii, false);
    for (std::size_t cut = 0; cut + 1 < ascii.size(); ++cut)
        if (ascii[cut] == '\n')
        {
            EXPECT_THROW(parsePcd(std::string_view(ascii).substr(0, cut + 1), "cut.pcd"), ParseError) << "cut at " << cut;
        }
    const std::string ply = formatPly(cloud, CloudEncoding::Binary, false);
    for (std::size_t cut = 0; cut + 1 < ply.size(); ++cut)
        EXPECT_THROW(parsePly(std::string_view(ply).substr(0, cut), "cut.ply"), ParseError) << "cut at " << cut;
}
