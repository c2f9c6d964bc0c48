#pragma once
// Moving AI maps as OccupancyGrids: cell (x, y) of a .map is grid cell {x, y} (x = column,
// y = row, as in the .scen coordinates), voxel (x, y, z) of a .3dmap is cell {x, y, z}. Cell size 1
// and origin 0, so grid costs are in the units of the scenario optimal lengths.

#include "aoctomap/grid/occupancy_grid.h"
#include "aoctomap/io/movingai.h"

namespace aoctomap
{
    OccupancyGrid<2> toOccupancyGrid(const GridMap2D &map);
    OccupancyGrid<3> toOccupancyGrid(const VoxelMap3D &map);
}  // namespace aoctomap
