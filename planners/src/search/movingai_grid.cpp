#include "aoctomap/search/movingai_grid.h"

namespace aoctomap
{
    OccupancyGrid<2> toOccupancyGrid(const GridMap2D &map)
    {
        OccupancyGrid<2> grid({map.width, map.height}, 1.0, Eigen::Vector2d::Zero());
        for (int y = 0; y < map.height; ++y)
            for (int x = 0; x < map.width; ++x)
                if (map.isBlocked(x, y))
                    grid.setOccupied({x, y});
        return grid;
    }

    OccupancyGrid<3> toOccupancyGrid(const VoxelMap3D &map)
    {
        OccupancyGrid<3> grid({map.sizeX, map.sizeY, map.sizeZ}, 1.0, Eigen::Vector3d::Zero());
        for (const std::array<int, 3> &voxel : map.blockedVoxels)
            grid.setOccupied(voxel);
        return grid;
    }
}  // namespace aoctomap
