#pragma once
// Mappings from an AdaptiveTree to the uniform grid the planners search.
//
// Fixed mapping (the baseline, what OctoMap or a voxel grid gives): a cell of edge s is occupied
// iff some point lies within `inflation` of the cell's box. With inflation 0 that is: iff the cell
// holds a point (cells are half-open, [min, min + s) on each axis).

#include "aoctomap/grid/occupancy_grid.h"
#include "aoctomap/tree/adaptive_tree.h"

namespace aoctomap
{
    /// The grid of edge cellSize whose cell (0, ..., 0) has its corner at origin and that covers
    /// `region` (rounded up to whole cells).
    template <int D>
    OccupancyGrid<D> emptyGridOver(const Eigen::AlignedBox<double, D> &region, double cellSize);

    /// Marks into `grid` every cell within `inflation` (>= 0) of a point of the tree. Leaves whose
    /// points all fall in one cell cost O(1) each, so a grid of the tree's leaf size maps in
    /// O(leaves).
    template <int D>
    void mapFixed(const AdaptiveTree<D> &tree, double inflation, OccupancyGrid<D> &grid);

    extern template OccupancyGrid<2> emptyGridOver<2>(const Eigen::AlignedBox<double, 2> &, double);
    extern template OccupancyGrid<3> emptyGridOver<3>(const Eigen::AlignedBox<double, 3> &, double);
    extern template void mapFixed<2>(const AdaptiveTree<2> &, double, OccupancyGrid<2> &);
    extern template void mapFixed<3>(const AdaptiveTree<3> &, double, OccupancyGrid<3> &);
}  // namespace aoctomap
