#pragma once
// Pictures the subcommands share: the Perlin map, grids and paths drawn over a top view.

#include "aoctomap/grid/occupancy_grid.h"
#include "aoctomap/render/image.h"
#include "aoctomap/scenes/perlin_map.h"

#include <vector>

namespace aoctomap::cli
{
    constexpr int kPictureSide = 1600;

    /// Obstacle area in light grey, the sample points dark on top, start green, goal red.
    Image drawPerlinMap(const PerlinMap &map, const PointCloud &cloud, const WorldView &view);

    /// Shades the occupied cells of a 2D grid (x-y of the view).
    void shadeGrid(Image &image, const WorldView &view, const OccupancyGrid<2> &grid, Rgb colour, double alpha);

    /// A polyline of (x, y[, z]) vertices, drawn in x-y.
    template <int D>
    void drawPath(Image &image, const WorldView &view, const std::vector<Eigen::Matrix<double, D, 1>> &path, Rgb colour,
                  double thickness)
    {
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            image.drawLine(view.px(path[i][0]), view.py(path[i][1]), view.px(path[i + 1][0]), view.py(path[i + 1][1]), colour,
                           thickness);
    }

    void drawEndpoints(Image &image, const WorldView &view, double startX, double startY, double goalX, double goalY);

    /// A 3D plan: the top view of the cloud (coloured by height) above a side view (x across, z
    /// up, seen along +y, coloured by depth), each with the grid path, the final path and the
    /// endpoints. A top view alone hides where a path climbs over or ducks under an obstacle.
    Image planPicture3d(const PointCloud &cloud, const Box3 &region, const std::vector<Eigen::Vector3d> &gridPath,
                        const std::vector<Eigen::Vector3d> &path, const Point3 &start, const Point3 &goal);
}  // namespace aoctomap::cli
