#pragma once
// The paper's adaptive mapping from an AdaptiveTree to a uniform grid.
//
// The paper marks a cell "based on the relative distance between its SplitBoundary and
// NodeBoundary", with cells of the MCR edge aligned to the tree. This follows the first author's
// later public code, which makes that concrete:
//
// - The grid is staggered half a cell from the tree: its cell size is s = cellSize(depth) and its
//   cell centres are the corners of the tree's depth-`depth` cells. Cell (i_1..i_D) is centred on
//   origin + s * (i_1..i_D), so a tree cell with integer coordinates c has its corners at grid
//   cells c + b for the 2^D bit vectors b, and the grid has 2^depth + 1 cells per axis.
// - Each grid cell is made of 2^D quadrants, each the child cell (edge s/2) of one of the tree cells
//   meeting at that corner. A path between neighbouring grid centres runs along tree-cell edges or
//   across a tree cell, so points deep inside a tree cell need not block its corners.
// - Per tree node N at `depth` (holding points P, centre m, half edge h = s/2):
//     quadrant(p) = the child of N that holds p (bit a set iff p_a >= m_a);
//     a point is "unsafe" when it lies outside the central box |p - m|_inf <= min(ratio h,
//       h - inflation) (so a point within the inflation of a face is always unsafe);
//     an unsafe point marks the grid cell holding it, its quadrant's corner, and with an
//     inflation every grid cell within the inflation of the box of the quadrant's points that
//     holds it: the NodeBoundary of the tree node below the quadrant one level further down, or
//     of its leaf where that is coarser (a leaf that the quadrants cut is boxed per quadrant). So
//     every cell within the inflation of an unsafe point is marked; and for each of
//     the 2^(D-1) diagonal pairs (q, q xor (2^D - 1)), both corners are marked when both
//     quadrants hold points (an obstacle that spans the node's centre separates the other corners).
//   So points near a node's centre block nothing: a straight move between free neighbouring
//   cells runs along tree-cell edges and keeps more than the inflation from every point. A
//   diagonal move that crosses N through its centre may still pass near them: the grid is optimistic there, and planners verify their paths against the points.

#include "aoctomap/grid/occupancy_grid.h"
#include "aoctomap/tree/adaptive_tree.h"

namespace aoctomap
{
    struct AdaptiveMappingOptions
    {
        /// Tree depth whose cells the grid follows; -1: the tree's build depth.
        int depth = -1;
        /// Half-width of the central "safe" box as a fraction of the half edge, in [0, 1).
        double ratio = 0.5;
        /// Robot radius: points within it of a node's faces are always unsafe.
        double inflation = 0;
    };

    /// The staggered grid of the adaptive mapping, all cells free (see the file comment).
    template <int D>
    OccupancyGrid<D> adaptiveGridFor(const AdaptiveTree<D> &tree, int depth);

    /// Marks the corner cells of every node at the options' depth by the rule above. Throws
    /// InvalidArgument for a ratio outside [0, 1), a negative inflation, a depth outside
    /// 0..maxDepth(), or a grid that is not adaptiveGridFor(tree, depth).
    template <int D>
    void mapAdaptive(const AdaptiveTree<D> &tree, const AdaptiveMappingOptions &options, OccupancyGrid<D> &grid);

    extern template OccupancyGrid<2> adaptiveGridFor<2>(const AdaptiveTree<2> &, int);
    extern template OccupancyGrid<3> adaptiveGridFor<3>(const AdaptiveTree<3> &, int);
    extern template void mapAdaptive<2>(const AdaptiveTree<2> &, const AdaptiveMappingOptions &, OccupancyGrid<2> &);
    extern template void mapAdaptive<3>(const AdaptiveTree<3> &, const AdaptiveMappingOptions &, OccupancyGrid<3> &);
}  // namespace aoctomap
