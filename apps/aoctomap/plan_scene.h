#pragma once
// What `aoctomap plan` and `aoctomap experiment` plan on: a cloud with its map region, and the tree
// and planner set up for a base cell size.

#include "cell_setup.h"

#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/scenes/perlin_map.h"

#include <optional>
#include <string>

namespace aoctomap::cli
{
    struct PlanScene
    {
        PointCloud cloud;
        int dim = 3;
        /// The map box paths must stay in (z ignored in 2D).
        Box3 region;
        std::optional<Point3> start, goal;
        std::optional<PerlinMap> perlin;
    };

    /// `--cloud FILE` or `--scene perlin:SEED | shapes:SEED` (exactly one given). A Perlin scene is
    /// 2D with the map's start and goal; other scenes are 3D unless `dim` says 2.
    PlanScene loadPlanScene(const std::optional<std::string> &cloudPath, const std::optional<std::string> &scene,
                            std::optional<int> dim);

    /// "x,y" or "x,y,z" with as many numbers as dim; UsageError naming the flag otherwise.
    Point3 parsePoint(const std::string &flag, const std::string &text, int dim);
}  // namespace aoctomap::cli
