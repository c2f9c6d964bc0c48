#pragma once
// The per-node rules of the two mappings (grid_mapping.h, adaptive_mapping.h), as lists of the
// cells a node's points mark when the tree is cut at some depth. mapAdaptive applies them to the
// nodes of one depth; PartitionedGrid applies them to leaves cut deeper than they are (virtual
// refinement) without changing the tree.

#include "aoctomap/tree/adaptive_tree.h"

#include "../tree/walk_stack.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace aoctomap::grid_detail
{
    template <int D>
    using RuleCell = std::array<int, D>;
    template <int D>
    using RuleBox = Eigen::AlignedBox<double, D>;

    /// The adaptive rule (see adaptive_mapping.h) for the points below `node`, grouped by the cells
    /// of `depth` (>= the node's depth) that hold them. Appends the marked cells of the staggered
    /// grid of that depth, in full-domain indices (the cell centred on corner c of the depth-`depth`
    /// cells has index c), sorted and without repeats; with inflation > 0 and `grown` given also appends to it
    /// the boxes of the points of every quadrant that holds an unsafe point, whose cells within
    /// the inflation the caller marks on its grid (OccupancyGrid::markCellsNearBox). The boxes are
    /// the NodeBoundaries of the tree's nodes two levels below `depth`, or of its leaves where
    /// those are coarser; a leaf that the depth or the quadrants cut is boxed per piece.
    template <int D>
    void adaptiveRuleMarks(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, int depth, double ratio,
                           double inflation, std::vector<RuleCell<D>> &out, std::vector<RuleBox<D>> *grown);

    /// The fixed rule: the tree-aligned cells of `depth` (index c = the cell's integer coordinates)
    /// that hold a point below `node`, sorted, without repeats; with inflation > 0 also the boxes
    /// of each such cell's points, appended to `grown` (boxed as above).
    template <int D>
    void fixedRuleMarks(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, int depth, double inflation,
                        std::vector<RuleCell<D>> &out, std::vector<RuleBox<D>> *grown);

    /// Calls atDepth(n) for the nodes n below `node` (itself included) that sit at `depth` (or
    /// deeper, when `node` is), and leafAbove(leaf) for the leaves above `depth` on the way there.
    template <int D, typename AtDepth, typename LeafAbove>
    void forEachNodeAt(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, int depth, AtDepth &&atDepth,
                       LeafAbove &&leafAbove)
    {
        tree_detail::WalkStack<typename AdaptiveTree<D>::NodeIndex, D> stack(node);
        while (!stack.empty())
        {
            const auto current = stack.pop();
            const auto &n = tree.node(current);
            if (n.depth >= depth)
                atDepth(current);
            else if (n.isLeaf())
                leafAbove(current);
            else
                for (const auto child : n.children)
                    if (child != AdaptiveTree<D>::kNone)
                        stack.push(child);
        }
    }

    /// Calls visit(point) for every point below `node`.
    template <int D, typename Visit>
    void forEachPointBelow(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, Visit &&visit)
    {
        const auto leafPoints = [&](typename AdaptiveTree<D>::NodeIndex leaf) {
            for (const auto &p : tree.leafPoints(leaf))
                visit(p);
        };
        forEachNodeAt<D>(tree, node, AdaptiveTree<D>::kMaxDepth + 1, leafPoints, leafPoints);
    }
}  // namespace aoctomap::grid_detail
