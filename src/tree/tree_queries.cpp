// AdaptiveTree queries. All are exact: the tree only prunes subtrees that cannot hold an answer
// (by their NodeBoundary, or their SplitBoundary for cell queries); leaves are tested point by
// point. Traversals use an explicit stack of fixed capacity (WalkStack), so their depth does not
// grow the call stack and a query allocates nothing.

#include "aoctomap/tree/adaptive_tree.h"

#include "aoctomap/error.h"

#include "morton.h"
#include "prepared_segment.h"
#include "walk_stack.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace aoctomap
{
    namespace
    {
        using tree_detail::PreparedSegment;
        using tree_detail::WalkStack;
    }  // namespace

    template <int D>
    typename AdaptiveTree<D>::NodeIndex AdaptiveTree<D>::leafAt(const Vector &p) const
    {
        if (!descendsTo(p))
            return kNone;
        const Key key = keyOf(p);
        NodeIndex current = 0;
        while (!node(current).isLeaf())
        {
            current = node(current).children[childDigit(key, node(current).depth)];
            if (current == kNone)
                return kNone;
        }
        return current;
    }

    template <int D>
    void AdaptiveTree<D>::leavesAt(Span<const Vector> points, Span<NodeIndex> leaves) const
    {
        if (points.size() != leaves.size())
            throw InvalidArgument("leavesAt: " + std::to_string(points.size()) + " points but " + std::to_string(leaves.size()) +
                                  " leaves to fill");
        // Groups of kLanes descents: enough loads in flight to cover a miss, few enough that the
        // group's keys and nodes stay in registers and L1.
        constexpr std::size_t kLanes = 16;
        std::array<Key, kLanes> keys{};
        for (std::size_t first = 0; first < points.size(); first += kLanes)
        {
            const std::size_t lanes = std::min(kLanes, points.size() - first);
            NodeIndex *current = leaves.data() + first;
            for (std::size_t k = 0; k < lanes; ++k)
            {
                const Vector &p = points[first + k];
                const bool inside = descendsTo(p);
                current[k] = inside ? 0 : kNone;
                keys[k] = inside ? keyOf(p) : 0;
            }
            for (bool descending = true; descending;)
            {
                descending = false;
                for (std::size_t k = 0; k < lanes; ++k)
                {
                    if (current[k] == kNone)
                        continue;
                    const Node &n = node(current[k]);
                    if (n.isLeaf())
                        continue;
                    const NodeIndex child = n.children[childDigit(keys[k], n.depth)];
                    current[k] = child;
                    if (child == kNone)
                        continue;
                    // A node's children and depth lie in its first 48 bytes, which may straddle
                    // two cache lines.
                    const char *record = reinterpret_cast<const char *>(&node(child));
                    __builtin_prefetch(record);
                    __builtin_prefetch(record + 47);
                    descending = true;
                }
            }
        }
    }

    template <int D>
    typename AdaptiveTree<D>::NodeIndex AdaptiveTree<D>::nodeAt(const Vector &p, int depth) const
    {
        if (!descendsTo(p))
            return kNone;
        const Key key = keyOf(p);
        NodeIndex current = 0;
        while (current != kNone && node(current).depth < depth)
            current = node(current).children[childDigit(key, node(current).depth)];
        return current != kNone && node(current).depth == depth ? current : kNone;
    }

    template <int D>
    void AdaptiveTree<D>::visitNodes(const Box &box, const std::function<bool(NodeIndex)> &visit) const
    {
        if (nodes_.empty() || !splitBoundary(0).intersects(box))
            return;
        WalkStack<NodeIndex, D> stack(0);
        while (!stack.empty())
        {
            const NodeIndex current = stack.pop();
            if (!visit(current))
                continue;
            const Node &n = node(current);
            for (int c = kChildren - 1; c >= 0; --c)
                if (n.children[c] != kNone && splitBoundary(n.children[c]).intersects(box))
                    stack.push(n.children[c]);
        }
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::leavesInBox(const Box &box) const
    {
        std::vector<NodeIndex> leaves;
        visitNodes(box, [&](NodeIndex index) {
            if (node(index).isLeaf())
                leaves.push_back(index);
            return true;
        });
        return leaves;
    }

    template <int D>
    void AdaptiveTree<D>::forEachLeaf(const std::function<void(NodeIndex)> &visit) const
    {
        if (nodes_.empty())
            return;
        WalkStack<NodeIndex, D> stack(0);
        while (!stack.empty())
        {
            const NodeIndex current = stack.pop();
            const Node &n = node(current);
            if (n.isLeaf())
            {
                visit(current);
                continue;
            }
            for (int c = kChildren - 1; c >= 0; --c)
                if (n.children[c] != kNone)
                    stack.push(n.children[c]);
        }
    }

    template <int D>
    typename AdaptiveTree<D>::NearestPoint AdaptiveTree<D>::nearest(const Vector &p) const
    {
        NearestPoint best;
        if (nodes_.empty() || livePoints_ == 0)
            return best;
        if (!p.allFinite())
            throw InvalidArgument("nearest: query point is not finite");
        double best2 = std::numeric_limits<double>::infinity();
        struct Entry
        {
            NodeIndex index;
            double distance2;
        };
        WalkStack<Entry, D> stack({0, node(0).nodeBoundary.squaredExteriorDistance(p)});
        std::array<Entry, kChildren> children;
        while (!stack.empty())
        {
            const Entry entry = stack.pop();
            if (entry.distance2 > best2)
                continue;
            const Node &n = node(entry.index);
            if (n.isLeaf())
            {
                for (std::uint32_t s = n.begin; s < n.end; ++s)
                {
                    const double d2 = (points_[s] - p).squaredNorm();
                    if (d2 < best2)
                    {
                        best2 = d2;
                        best.slot = s;
                    }
                }
                continue;
            }
            int count = 0;
            for (NodeIndex child : n.children)
                if (child != kNone)
                    children[count++] = {child, node(child).nodeBoundary.squaredExteriorDistance(p)};
            // Farthest first onto the stack, so the nearest child is searched next (insertion
            // sort: at most 2^D entries).
            for (int i = 1; i < count; ++i)
                for (int j = i; j > 0 && children[j - 1].distance2 < children[j].distance2; --j)
                    std::swap(children[j - 1], children[j]);
            for (int c = 0; c < count; ++c)
                if (children[c].distance2 <= best2)
                    stack.push(children[c]);
        }
        best.distance = std::sqrt(best2);
        return best;
    }

    namespace
    {
        /// Calls visit(slot) for every point within r (<= r) of the segment a-b until visit returns
        /// false; returns whether it was stopped.
        template <int D, typename Visit>
        bool visitPointsNearSegment(const AdaptiveTree<D> &tree, const typename AdaptiveTree<D>::Vector &a,
                                    const typename AdaptiveTree<D>::Vector &b, double r, Visit &&visit)
        {
            using Vector = typename AdaptiveTree<D>::Vector;
            using NodeIndex = typename AdaptiveTree<D>::NodeIndex;
            if (!a.allFinite() || !b.allFinite() || std::isnan(r))
                throw InvalidArgument("segment query: endpoints and radius must be finite");
            if (tree.empty() || tree.pointCount() == 0 || r < 0)
                return false;
            const double r2 = r * r;
            const PreparedSegment<Vector> segment(a, b);
            const Vector grow = segment.growthFor(r);
            WalkStack<NodeIndex, D> stack(0);
            while (!stack.empty())
            {
                const auto &n = tree.node(stack.pop());
                if (!segment.meetsBox(Vector(n.nodeBoundary.min() - grow), Vector(n.nodeBoundary.max() + grow)))
                    continue;
                if (n.isLeaf())
                {
                    // The leaf's points lie in the ball around its NodeBoundary's centre that holds
                    // the box. A segment farther than r from the whole ball skips the points (the
                    // grown box above lets corners through); one within r of all of it has every
                    // point near, untested. Both bounds keep a margin over the product's error,
                    // absolute too: r and the ball may both be 0 (equal points).
                    const double ball = 0.5 * n.nodeBoundary.diagonal().norm();
                    const double centre = segment.approximateDistanceSquared(n.nodeBoundary.center());
                    const double far = r + ball + segment.slack, near = r - ball - segment.slack;
                    if (centre > far * far * (1 + 1e-6))
                        continue;
                    const bool allNear = near > 0 && centre < near * near * (1 - 1e-6);
                    for (std::uint32_t s = n.begin; s < n.end; ++s)
                        if ((allNear || segment.within(tree.point(s), r2)) && !visit(std::size_t{s}))
                            return true;
                    continue;
                }
                for (NodeIndex child : n.children)
                    if (child != AdaptiveTree<D>::kNone)
                        stack.push(child);
            }
            return false;
        }
    }  // namespace

    template <int D>
    bool AdaptiveTree<D>::anyPointNearSegment(const Vector &a, const Vector &b, double r) const
    {
        return visitPointsNearSegment(*this, a, b, r, [](std::size_t) { return false; });
    }

    template <int D>
    std::vector<std::size_t> AdaptiveTree<D>::pointsNearSegment(const Vector &a, const Vector &b, double r,
                                                                std::size_t limit) const
    {
        std::vector<std::size_t> slots;
        if (limit == 0)
            return slots;
        // A caller with a small limit (a planner's detour: 129) often fills it: one allocation
        // instead of the eight of doubling up to it.
        constexpr std::size_t kReserveUpTo = 256;
        if (limit <= kReserveUpTo)
            slots.reserve(limit);
        visitPointsNearSegment(*this, a, b, r, [&](std::size_t slot) {
            slots.push_back(slot);
            return slots.size() < limit;
        });
        return slots;
    }

    // The class itself is instantiated in adaptive_tree.cpp; here only the members defined above.
#define AOCTOMAP_INSTANTIATE_TREE_QUERIES(D)                                                                                     \
    template AdaptiveTree<D>::NodeIndex AdaptiveTree<D>::leafAt(const AdaptiveTree<D>::Vector &) const;                          \
    template void AdaptiveTree<D>::leavesAt(Span<const AdaptiveTree<D>::Vector>, Span<AdaptiveTree<D>::NodeIndex>) const;        \
    template AdaptiveTree<D>::NodeIndex AdaptiveTree<D>::nodeAt(const AdaptiveTree<D>::Vector &, int) const;                     \
    template void AdaptiveTree<D>::visitNodes(const AdaptiveTree<D>::Box &,                                                      \
                                              const std::function<bool(AdaptiveTree<D>::NodeIndex)> &) const;                    \
    template std::vector<AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::leavesInBox(const AdaptiveTree<D>::Box &) const;           \
    template void AdaptiveTree<D>::forEachLeaf(const std::function<void(AdaptiveTree<D>::NodeIndex)> &) const;                   \
    template AdaptiveTree<D>::NearestPoint AdaptiveTree<D>::nearest(const AdaptiveTree<D>::Vector &) const;                      \
    template bool AdaptiveTree<D>::anyPointNearSegment(const AdaptiveTree<D>::Vector &, const AdaptiveTree<D>::Vector &, double) \
        const;                                                                                                                   \
    template std::vector<std::size_t> AdaptiveTree<D>::pointsNearSegment(                                                        \
        const AdaptiveTree<D>::Vector &, const AdaptiveTree<D>::Vector &, double, std::size_t) const;
    AOCTOMAP_INSTANTIATE_TREE_QUERIES(2)
    AOCTOMAP_INSTANTIATE_TREE_QUERIES(3)
#undef AOCTOMAP_INSTANTIATE_TREE_QUERIES
}  // namespace aoctomap
