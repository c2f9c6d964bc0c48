#pragma once
// A tree and base depth for planning at a base cell size, as `aoctomap plan --cell` and the
// experiment set them up, and the conversions of Box3 and Point3 to D dimensions.

#include "aoctomap/tree/adaptive_tree.h"

#include <cmath>

namespace aoctomap::cli
{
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
