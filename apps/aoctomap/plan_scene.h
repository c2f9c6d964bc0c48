#pragma once
// What `aoctomap plan` and `aoctomap experiment` plan on: a cloud with its map region, and the tree
// and planner set up for a base cell size.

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

    template <int D>
    Eigen::Matrix<double, D, 1> toVector(const Point3 &p)
    {
        return p.head<D>();
    }

    template <int D>
    Eigen::AlignedBox<double, D> toBox(const Box3 &box)
    {
        return {box.min.head<D>(), box.max.head<D>()};
    }

    /// A tree with leaves of cell / 2^levels (so the grid can be refined `levels` times below cells
    /// of `cell`) over the region and the cloud, and the planner depth of cells of `cell`.
    template <int D>
    struct CellSetup
    {
        AdaptiveTree<D> tree;
        int baseDepth;
    };

    template <int D>
    CellSetup<D> treeForCell(const PointCloud &cloud, const Box3 &region, double cell, int levels)
    {
        Eigen::AlignedBox<double, D> domain = toBox<D>(region);
        domain.extend(toBox<D>(cloud.bounds()));
        AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(std::ldexp(cell, -levels)), domain);
        const int base = tree.depth() - levels;
        return {std::move(tree), base};
    }
}  // namespace aoctomap::cli
