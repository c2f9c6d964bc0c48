// AdaptiveTree<D>::removePointsIf: point removal, the free-space half of an online map update.

#include "aoctomap/tree/adaptive_tree.h"

#include "aoctomap/error.h"

#include <algorithm>
#include <array>
#include <functional>
#include <string>

namespace aoctomap
{
    template <int D>
    std::size_t AdaptiveTree<D>::removePointsIf(const Box &box, const std::function<bool(const Vector &, std::size_t)> &remove)
    {
        const std::vector<NodeIndex> leaves = leavesInBox(box);
        return removePointsIf(Span<const NodeIndex>(leaves), remove);
    }

    template <int D>
    std::size_t AdaptiveTree<D>::removePointsIf(Span<const NodeIndex> listed,
                                                const std::function<bool(const Vector &, std::size_t)> &remove)
    {
        // Each leaf once: a second pass would see slots the first one moved.
        std::vector<NodeIndex> leaves(listed.begin(), listed.end());
        std::sort(leaves.begin(), leaves.end());
        leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());
        for (const NodeIndex leaf : leaves)
            if (leaf < 0 || static_cast<std::size_t>(leaf) >= nodes_.size() || !node(leaf).isLeaf())
                throw InvalidArgument("removePointsIf: node " + std::to_string(leaf) + " is not a leaf of the tree");
        std::size_t removed = 0;
        std::vector<NodeIndex> dead;
        // The ancestors whose boxes change, each once, by depth. Leaves of one scan share most of
        // their ancestors: listing every leaf's whole chain and sorting it took 5% of a scan
        // update's instructions. A listed ancestor's box is emptied, to be rebuilt from its
        // children below, and marks it as listed: an ancestor still holding points has no empty
        // box otherwise, and no mark costs a pass over the tree's nodes.
        std::array<std::vector<NodeIndex>, kMaxDepth + 1> touched;
        for (const NodeIndex leaf : leaves)
        {
            Node &n = nodes_[static_cast<std::size_t>(leaf)];
            // Kept points move down over the removed ones; the leaf's range shrinks, the freed slots
            // join its spare ones.
            std::uint32_t kept = n.begin;
            for (std::uint32_t s = n.begin; s < n.end; ++s)
            {
                if (remove(points_[s], s))
                    continue;
                points_[kept] = points_[s];
                inputIndex_[kept] = inputIndex_[s];
                ++kept;
            }
            const std::uint32_t gone = n.end - kept;
            if (gone == 0)
                continue;
            removed += gone;
            n.end = kept;
            n.spare = static_cast<std::uint16_t>(std::min<std::uint32_t>(n.spare + gone, kMaxSpare));
            n.nodeBoundary.setEmpty();
            for (std::uint32_t s = n.begin; s < n.end; ++s)
                n.nodeBoundary.extend(points_[s]);
            for (NodeIndex up = leaf; up != kNone; up = node(up).parent)
                nodes_[static_cast<std::size_t>(up)].count -= gone;
            // An emptied leaf goes, and with it each ancestor left without children.
            leafCount_ -= n.end == n.begin ? 1 : 0;
            NodeIndex child = leaf;
            while (child != kNone && node(child).count == 0)
            {
                dead.push_back(child);
                const NodeIndex parent = node(child).parent;
                if (parent != kNone)
                    std::replace(nodes_[static_cast<std::size_t>(parent)].children.begin(),
                                 nodes_[static_cast<std::size_t>(parent)].children.end(), child, kNone);
                child = parent;
            }
            // From the lowest node still holding points (the leaf itself keeps its fresh box), up
            // to the first one listed already: its own ancestors are listed too.
            for (NodeIndex up = child == leaf ? node(leaf).parent : child; up != kNone && !node(up).nodeBoundary.isEmpty();
                 up = node(up).parent)
            {
                nodes_[static_cast<std::size_t>(up)].nodeBoundary.setEmpty();
                touched[node(up).depth].push_back(up);
            }
        }
        if (removed == 0)
            return 0;
        // Boxes bottom-up: deeper ancestors first, each from its children's boxes.
        for (int depth = kMaxDepth; depth >= 0; --depth)
            for (const NodeIndex index : touched[static_cast<std::size_t>(depth)])
            {
                Node &n = nodes_[static_cast<std::size_t>(index)];
                if (n.isLeaf())
                    continue;  // left without children: dropped below
                for (const NodeIndex c : n.children)
                    if (c != kNone)
                        n.nodeBoundary.extend(node(c).nodeBoundary);
            }
        livePoints_ -= removed;
        if (!dead.empty())
            dropNodes(std::move(dead));
        compactIfSparse();
        return removed;
    }

    template <int D>
    void AdaptiveTree<D>::dropNodes(std::vector<NodeIndex> dead)
    {
        // The last node moves into each freed place, so a drop costs the dead nodes, not the tree
        // (an order-keeping renumbering copied all 108k nodes of a 3D scene's map per scan update).
        // From the highest index down, the last node is never a dead one still to go.
        std::sort(dead.begin(), dead.end(), std::greater<>());
        dead.erase(std::unique(dead.begin(), dead.end()), dead.end());
        for (const NodeIndex gone : dead)
        {
            --nodesAtDepth_[node(gone).depth];
            const auto last = static_cast<NodeIndex>(nodes_.size() - 1);
            if (gone != last)
            {
                Node &moved = nodes_[static_cast<std::size_t>(gone)];
                moved = nodes_.back();
                if (moved.parent != kNone)
                    std::replace(nodes_[static_cast<std::size_t>(moved.parent)].children.begin(),
                                 nodes_[static_cast<std::size_t>(moved.parent)].children.end(), last, gone);
                for (const NodeIndex c : moved.children)
                    if (c != kNone)
                        nodes_[static_cast<std::size_t>(c)].parent = gone;
            }
            nodes_.pop_back();
        }
        while (maxDepth_ > 0 && nodesAtDepth_[static_cast<std::size_t>(maxDepth_)] == 0)
            --maxDepth_;
    }

    template std::size_t AdaptiveTree<2>::removePointsIf(const Box &, const std::function<bool(const Vector &, std::size_t)> &);
    template std::size_t AdaptiveTree<3>::removePointsIf(const Box &, const std::function<bool(const Vector &, std::size_t)> &);
    template std::size_t AdaptiveTree<2>::removePointsIf(Span<const NodeIndex>,
                                                         const std::function<bool(const Vector &, std::size_t)> &);
    template std::size_t AdaptiveTree<3>::removePointsIf(Span<const NodeIndex>,
                                                         const std::function<bool(const Vector &, std::size_t)> &);
    template void AdaptiveTree<2>::dropNodes(std::vector<NodeIndex>);
    template void AdaptiveTree<3>::dropNodes(std::vector<NodeIndex>);
}  // namespace aoctomap
