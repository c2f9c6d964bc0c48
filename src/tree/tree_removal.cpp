// AdaptiveTree<D>::removePointsIf: point removal, the free-space half of an online map update.

#include "aoctomap/tree/adaptive_tree.h"

#include "aoctomap/error.h"

#include <algorithm>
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
        std::vector<bool> dead;
        std::vector<NodeIndex> touched;  // ancestors whose boxes change
        for (const NodeIndex leaf : leaves)
        {
            Node &n = nodes_[static_cast<std::size_t>(leaf)];
            // Kept points move down over the removed ones; the leaf's range only shrinks.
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
            n.nodeBoundary.setEmpty();
            for (std::uint32_t s = n.begin; s < n.end; ++s)
                n.nodeBoundary.extend(points_[s]);
            for (NodeIndex up = leaf; up != kNone; up = node(up).parent)
                nodes_[static_cast<std::size_t>(up)].count -= gone;
            // An emptied leaf goes, and with it each ancestor left without children.
            NodeIndex child = leaf;
            while (child != kNone && node(child).count == 0)
            {
                dead.resize(nodes_.size(), false);
                dead[static_cast<std::size_t>(child)] = true;
                const NodeIndex parent = node(child).parent;
                if (parent != kNone)
                    std::replace(nodes_[static_cast<std::size_t>(parent)].children.begin(),
                                 nodes_[static_cast<std::size_t>(parent)].children.end(), child, kNone);
                child = parent;
            }
            // From the lowest node still holding points (the leaf itself keeps its fresh box).
            for (NodeIndex up = child == leaf ? node(leaf).parent : child; up != kNone; up = node(up).parent)
                touched.push_back(up);
        }
        if (removed == 0)
            return 0;
        // Boxes bottom-up: deeper ancestors first, each from its children's boxes.
        std::sort(touched.begin(), touched.end(), [&](NodeIndex a, NodeIndex b) {
            return node(a).depth != node(b).depth ? node(a).depth > node(b).depth : a < b;
        });
        touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
        for (const NodeIndex index : touched)
        {
            Node &n = nodes_[static_cast<std::size_t>(index)];
            if (n.isLeaf())
                continue;
            n.nodeBoundary.setEmpty();
            for (const NodeIndex c : n.children)
                if (c != kNone)
                    n.nodeBoundary.extend(node(c).nodeBoundary);
        }
        livePoints_ -= removed;
        if (!dead.empty())
            dropNodes(dead);
        if (points_.size() > 2 * livePoints_ + 1024)
            compact();
        return removed;
    }

    template <int D>
    void AdaptiveTree<D>::dropNodes(const std::vector<bool> &dead)
    {
        std::vector<NodeIndex> renumbered(nodes_.size(), kNone);
        NodeIndex next = 0;
        for (std::size_t i = 0; i < nodes_.size(); ++i)
            if (i >= dead.size() || !dead[i])
                renumbered[i] = next++;
        const auto map = [&](NodeIndex index) {
            return index == kNone ? kNone : renumbered[static_cast<std::size_t>(index)];
        };
        LargeArray<Node> kept;
        kept.reserve(static_cast<std::size_t>(next));
        leafCount_ = 0;
        maxDepth_ = 0;
        for (std::size_t i = 0; i < nodes_.size(); ++i)
        {
            if (renumbered[i] == kNone)
                continue;
            Node n = nodes_[i];
            n.parent = map(n.parent);
            for (NodeIndex &c : n.children)
                c = map(c);
            leafCount_ += n.isLeaf() ? 1 : 0;
            maxDepth_ = std::max<int>(maxDepth_, n.depth);
            kept.push_back(n);
        }
        nodes_.swap(kept);
    }

    template std::size_t AdaptiveTree<2>::removePointsIf(const Box &, const std::function<bool(const Vector &, std::size_t)> &);
    template std::size_t AdaptiveTree<3>::removePointsIf(const Box &, const std::function<bool(const Vector &, std::size_t)> &);
    template std::size_t AdaptiveTree<2>::removePointsIf(Span<const NodeIndex>,
                                                         const std::function<bool(const Vector &, std::size_t)> &);
    template std::size_t AdaptiveTree<3>::removePointsIf(Span<const NodeIndex>,
                                                         const std::function<bool(const Vector &, std::size_t)> &);
    template void AdaptiveTree<2>::dropNodes(const std::vector<bool> &);
    template void AdaptiveTree<3>::dropNodes(const std::vector<bool> &);
}  // namespace aoctomap
