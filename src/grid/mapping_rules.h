#pragma once
// The per-node rules of the two mappings (grid_mapping.h, adaptive_mapping.h), as lists of the
// cells a node's points mark when the tree is cut at some depth. mapAdaptive applies them to the
// nodes of one depth; PartitionedGrid applies them to leaves cut deeper than they are (virtual
// refinement) without changing the tree.

#include "aoctomap/tree/adaptive_tree.h"

#include <array>
#include <vector>

namespace aoctomap::detail
{
    template <int D>
    using RuleCell = std::array<int, D>;

    /// The adaptive rule (see adaptive_mapping.h) for the points below `node`, grouped by the cells
    /// of `depth` (>= the node's depth) that hold them. Appends the marked cells of the staggered
    /// grid of that depth, in full-domain indices (the cell centred on corner c of the depth-`depth`
    /// cells has index c), sorted and without repeats.
    template <int D>
    void adaptiveRuleMarks(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, int depth,
                           double ratio, double inflation, std::vector<RuleCell<D>> &out);

    /// The fixed rule: the tree-aligned cells of `depth` (index c = the cell's integer coordinates)
    /// within `inflation` of a point below `node`; sorted, without repeats.
    template <int D>
    void fixedRuleMarks(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, int depth,
                        double inflation, std::vector<RuleCell<D>> &out);

    /// Calls visit(point) for every point below `node` (an explicit stack, no recursion).
    template <int D, typename Visit>
    void forEachPointBelow(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex node, Visit &&visit)
    {
        if (tree.node(node).isLeaf())
        {
            for (const auto &p : tree.leafPoints(node))  // the common case, without a stack
                visit(p);
            return;
        }
        std::vector<typename AdaptiveTree<D>::NodeIndex> stack{node};
        while (!stack.empty())
        {
            const auto current = stack.back();
            stack.pop_back();
            const auto &n = tree.node(current);
            if (!n.isLeaf())
            {
                for (const auto child : n.children)
                    if (child != AdaptiveTree<D>::kNone)
                        stack.push_back(child);
                continue;
            }
            for (const auto &p : tree.leafPoints(current))
                visit(p);
        }
    }
}  // namespace aoctomap::detail
