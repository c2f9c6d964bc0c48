// libFuzzer target for the four Moving AI readers: the first byte picks .map, .map.scen, .3dmap or
// .3dmap.3dscen, the rest is the file. Parsed maps must be consistent with their own sizes.

#include "aoctomap/io/movingai.h"

#include "fuzz_support.h"

#include <cmath>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace aoctomap;
    if (size == 0)
        return 0;
    const std::string_view text(reinterpret_cast<const char *>(data) + 1, size - 1);
    fuzz::expectingErrors([&] {
        switch (data[0] % 4)
        {
        case 0:
        {
            const GridMap2D map = parseMovingAiMap(text, "fuzz.map");
            fuzz::require(map.width > 0 && map.height > 0, "a map without cells parsed");
            fuzz::require(map.blocked.size() == static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height),
                          "a map's cells disagree with its size");
            break;
        }
        case 1:
            for (const Scenario2D &s : parseMovingAiScenarios(text, "fuzz.map.scen"))
                fuzz::require(std::isfinite(s.optimalLength), "a scenario with a non-finite length parsed");
            break;
        case 2:
        {
            const VoxelMap3D map = parseMovingAi3dMap(text, "fuzz.3dmap");
            for (const auto &v : map.blockedVoxels)
                fuzz::require(map.inside(v[0], v[1], v[2]), "a blocked voxel outside its map parsed");
            break;
        }
        default:
            for (const Scenario3D &s : parseMovingAi3dScenarios(text, "fuzz.3dmap.3dscen"))
                fuzz::require(std::isfinite(s.optimalLength), "a 3D scenario with a non-finite length parsed");
            break;
        }
    });
    return 0;
}
