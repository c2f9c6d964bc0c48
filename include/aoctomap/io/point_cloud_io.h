#pragma once
// Reading and writing point clouds: XYZ text, PLY (ascii, binary little/big endian), PCD v0.7
// (ascii, binary, binary_compressed) and OctoMap .bt (read only: the centres of occupied leaves).
// The format follows the file extension. Readers never return a partial cloud: any malformed,
// truncated or inconsistent input throws ParseError naming the file and the line or byte offset.

#include "aoctomap/error.h"
#include "aoctomap/point_cloud.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aoctomap
{
    enum class CloudFormat
    {
        Xyz,       ///< text, "x y z" per line, '#' starts a comment (.xyz, .txt, .dat, .pts)
        Ply,       ///< .ply
        Pcd,       ///< .pcd
        OctomapBt  ///< .bt, read only
    };

    /// How a writer encodes its body. Ignored by XYZ.
    enum class CloudEncoding
    {
        Ascii,
        Binary,           ///< PLY binary_little_endian, PCD binary
        BinaryBigEndian,  ///< PLY binary_big_endian
        BinaryCompressed  ///< PCD binary_compressed (LZF)
    };

    /// Format from the extension (case-insensitive); throws Error for an unknown extension.
    CloudFormat cloudFormatFromPath(const std::string &path);
    std::string_view cloudFormatName(CloudFormat format);

    PointCloud readPointCloud(const std::string &path);
    /// Parse bytes already in memory; `name` is used in error messages.
    PointCloud parsePointCloud(std::string_view bytes, CloudFormat format, const std::string &name);

    PointCloud parseXyz(std::string_view text, const std::string &name);
    PointCloud parsePly(std::string_view bytes, const std::string &name);
    PointCloud parsePcd(std::string_view bytes, const std::string &name);
    /// A pruned leaf of a .bt stands for up to 2^45 voxels, and each becomes a point: a file whose
    /// occupied leaves expand to more than maxPoints voxels is refused (ParseError) before any
    /// point is made. The default, 2 * 10^8 points (4.8 GB), is past what fits in memory anyway.
    inline constexpr std::uint64_t kMaxBtPoints = 200'000'000;
    PointCloud parseOctomapBt(std::string_view bytes, const std::string &name, std::uint64_t maxPoints = kMaxBtPoints);

    struct CloudWriteOptions
    {
        /// Defaults: PLY binary little endian, PCD binary_compressed. XYZ is always text.
        std::optional<CloudEncoding> encoding;
        /// float64 coordinates instead of float32 in PLY/PCD (keeps millimetres at 1e6 m
        /// offsets; float32 is what PCL's PointXYZ and most viewers expect). XYZ text always
        /// prints the shortest form that reads back to the same double.
        bool doublePrecision = false;
    };

    void writePointCloud(const std::string &path, const PointCloud &cloud, const CloudWriteOptions &options = {});
    std::string formatPointCloud(const PointCloud &cloud, CloudFormat format, const CloudWriteOptions &options = {});

    std::string formatXyz(const PointCloud &cloud);
    std::string formatPly(const PointCloud &cloud, CloudEncoding encoding, bool doublePrecision);
    std::string formatPcd(const PointCloud &cloud, CloudEncoding encoding, bool doublePrecision);
}  // namespace aoctomap
