#pragma once
// The pieces of GridPlanner that work on plain OccupancyGrids: how a start or goal point joins a
// grid, and the grids of the corridor polish.

#include "aoctomap/grid/occupancy_grid.h"
#include "aoctomap/planning/path_check.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <initializer_list>
#include <vector>

namespace aoctomap::planning_detail
{
    /// The free cells of p's own cell and the 3^D - 1 around it whose centres p sees (a segment
    /// clear of the points by r), nearest first; at most `limit` of them. Each is one exact segment
    /// check, and a search needs only the nearest until it fails: up to 26 checks in 3D, which
    /// were an eighth of a short query.
    template <int D>
    std::vector<typename OccupancyGrid<D>::Cell> visibleFreeCells(const AdaptiveTree<D> &tree, const OccupancyGrid<D> &grid,
                                                                  const Eigen::Matrix<double, D, 1> &p, double r,
                                                                  std::size_t limit = std::size_t(-1));

    /// The grid of edge `cell` over the region, from its minimum corner (so cells of a tree
    /// leaf's size coincide with leaves): a cell is occupied iff its centre leaves the region or
    /// it lies within `inflation` of the NodeBoundary of a leaf. That is a superset of the cells
    /// within the inflation of a point (a leaf's box is tight around its few points), at one box
    /// fill per leaf instead of a disc per point. Built once per planner.
    template <int D>
    OccupancyGrid<D> inflatedLeafGrid(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region, double cell,
                                      double inflation);

    /// out = fine, with every cell outside the corridor around the paths occupied. The corridor is
    /// the union of the boxes of the paths' pieces (at most halfWidth long) grown by halfWidth: a
    /// word-level fill and one word-level union, so it costs microseconds on any map.
    template <int D>
    void restrictToCorridor(const OccupancyGrid<D> &fine, std::initializer_list<const WorldPath<D> *> paths, double halfWidth,
                            OccupancyGrid<D> &out);
}  // namespace aoctomap::planning_detail
