// libFuzzer target for one point-cloud reader, chosen at build time (AOCTOMAP_FUZZ_FORMAT: Xyz,
// Ply, Pcd or OctomapBt). Properties beyond "no crash": a cloud that parses writes back (float64
// where the format has a binary body) and reads again to the same points, bit for bit.

#include "aoctomap/io/point_cloud_io.h"

#include "fuzz_support.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace
{
    using namespace aoctomap;
    constexpr CloudFormat kFormat = CloudFormat::AOCTOMAP_FUZZ_FORMAT;

    bool samePoint(const Point3 &a, const Point3 &b)
    {
        for (int axis = 0; axis < 3; ++axis)
            if (!(a[axis] == b[axis] || (std::isnan(a[axis]) && std::isnan(b[axis]))))
                return false;
        return true;
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char *>(data), size);
    fuzz::expectingErrors([&] {
        if constexpr (kFormat == CloudFormat::OctomapBt)
        {
            // A few kilobytes of pruned leaves can stand for 10^8 voxels, all of which become
            // points (linear in the output, by design); a smaller limit keeps each input fast.
            const PointCloud cloud = parseOctomapBt(bytes, "fuzz-input", 1'000'000);
            for (const Point3 &p : cloud.points)
                fuzz::require(p.allFinite(), ".bt leaf centre is not finite");
            return;
        }
        else
        {
            const PointCloud cloud = parsePointCloud(bytes, kFormat, "fuzz-input");
            CloudWriteOptions options;
            options.doublePrecision = true;
            options.encoding = CloudEncoding::Binary;
            const std::string written = formatPointCloud(cloud, kFormat, options);
            const PointCloud again = parsePointCloud(written, kFormat, "fuzz-roundtrip");
            fuzz::require(again.size() == cloud.size(), "the written cloud reads back with another size");
            for (std::size_t i = 0; i < cloud.size(); ++i)
                fuzz::require(samePoint(cloud.points[i], again.points[i]), "the written cloud reads back to other points");
        }
    });
    return 0;
}
