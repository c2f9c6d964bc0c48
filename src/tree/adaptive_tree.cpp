// AdaptiveTree construction, refinement and insertion. Queries are in tree_queries.cpp.

#include "aoctomap/tree/adaptive_tree.h"

#include "aoctomap/error.h"

#include "morton.h"
#include "radix_sort.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace aoctomap
{
    using tree_detail::KeyedSlot;

    int depthFor(double L, double p, double k)
    {
        if (!(L > 0) || !std::isfinite(L))
            throw InvalidArgument("domain size " + std::to_string(L) + " must be finite and > 0");
        if (!(p > 0) || !std::isfinite(p))
            throw InvalidArgument("MCR edge p = " + std::to_string(p) + " must be finite and > 0");
        if (!(k > 1) || !std::isfinite(k))
            throw InvalidArgument("MCR factor k = " + std::to_string(k) + " must be finite and > 1");
        return std::max(0, static_cast<int>(std::ceil(std::log2(L / (k * p)) - 1e-12)));
    }

    namespace
    {
        template <int D>
        Eigen::Matrix<double, D, 1> project(const Point3 &p)
        {
            return p.template head<D>();
        }

        template <int D>
        typename AdaptiveTree<D>::Node emptyNode()
        {
            typename AdaptiveTree<D>::Node node;
            node.children.fill(AdaptiveTree<D>::kNone);
            node.nodeBoundary.setEmpty();
            return node;
        }
    }  // namespace

    template <int D>
    typename AdaptiveTree<D>::Key AdaptiveTree<D>::keyOf(const Vector &p) const
    {
        return tree_detail::keyOfPoint<D, kMaxDepth>(p, origin_, keyScale_);
    }

    template <int D>
    AdaptiveTree<D>::AdaptiveTree() : keyScale_(std::ldexp(1.0, kMaxDepth))
    {
    }

    template <int D>
    AdaptiveTree<D>::AdaptiveTree(const PointCloud &cloud, const TreeResolution &resolution,
                                  const std::optional<Box> &domain)
    {
        const std::size_t n = cloud.size();
        if (n >= std::numeric_limits<std::uint32_t>::max() / 2)
            throw InvalidArgument("cloud of " + std::to_string(n) + " points exceeds the 2^31 limit of a tree");
        Box bounds;
        bounds.setEmpty();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vector p = project<D>(cloud.points[i]);
            if (!p.allFinite())
                throw InvalidArgument("point " + std::to_string(i) + " has a non-finite coordinate");
            bounds.extend(p);
        }
        const bool isDepth = resolution.kind == TreeResolution::Kind::Depth;
        if (!std::isfinite(resolution.value) || (isDepth ? resolution.value < 0 : !(resolution.value > 0)))
            throw InvalidArgument(std::string(isDepth ? "tree depth " : "tree resolution ") +
                                  std::to_string(resolution.value) + (isDepth ? " must be >= 0" : " must be finite and > 0"));

        // The root cell: a cube on the domain's minimum corner, edge = the longest extent.
        double extent;
        if (domain)
        {
            if (domain->isEmpty() || !domain->min().allFinite() || !domain->max().allFinite())
                throw InvalidArgument("tree domain must be a non-empty finite box");
            if (n > 0 && !domain->contains(bounds))
                throw InvalidArgument("a point lies outside the given tree domain");
            origin_ = domain->min();
            extent = domain->sizes().maxCoeff();
            if (!(extent > 0))
                throw InvalidArgument("tree domain has zero size");
        }
        else
        {
            origin_ = n > 0 ? bounds.min() : Vector::Zero();
            if (resolution.kind == TreeResolution::Kind::LeafSize)
            {
                // Leaves on the world grid of their edge (k s, as OctoMap's voxels are), so a
                // tree and a voxel map of the same resolution share their cells.
                for (int axis = 0; axis < D; ++axis)
                    origin_[axis] = std::floor(origin_[axis] / resolution.value) * resolution.value;
            }
            extent = n > 0 ? (bounds.max() - origin_).maxCoeff() : 0.0;
            // Pad so no point lies on the far faces (relative and absolute, for large offsets).
            const double magnitude = n > 0 ? std::max(bounds.min().cwiseAbs().maxCoeff(), bounds.max().cwiseAbs().maxCoeff()) : 0.0;
            const double base = resolution.kind == TreeResolution::Kind::Depth ? 1.0
                                : resolution.kind == TreeResolution::Kind::Mcr ? resolution.k * resolution.value
                                                                               : resolution.value;
            if (extent <= 0)
                extent = base;
            extent += std::max(extent * 1e-9, magnitude * 1e-12);
        }

        switch (resolution.kind)
        {
            case TreeResolution::Kind::Depth:
                if (resolution.value != std::floor(resolution.value) || resolution.value > kMaxDepth)
                    throw InvalidArgument("tree depth " + std::to_string(resolution.value) + " is not an integer in 0.." +
                                          std::to_string(kMaxDepth));
                depth_ = static_cast<int>(resolution.value);
                size_ = extent;
                break;
            case TreeResolution::Kind::Mcr:
                depth_ = depthFor(extent, resolution.value, resolution.k);
                size_ = extent;
                break;
            case TreeResolution::Kind::LeafSize:
            {
                // The smallest depth whose leaves of the given edge cover the extent.
                depth_ = std::max(0, static_cast<int>(std::ceil(std::log2(extent / resolution.value))));
                while (depth_ < 64 && std::ldexp(resolution.value, depth_) < extent)
                    ++depth_;
                size_ = std::ldexp(resolution.value, depth_);
                break;
            }
        }
        if (depth_ > kMaxDepth)
            throw InvalidArgument("the resolution asks for depth " + std::to_string(depth_) + ", deeper than the " +
                                  std::to_string(kMaxDepth) + " levels a " + std::to_string(D) + "D tree keys hold");
        maxDepth_ = depth_;
        keyScale_ = std::ldexp(1.0, kMaxDepth) / size_;
        if (n == 0)
            return;

        // Keys, sorted on the bits that decide the leaf at depth_.
        tree_detail::KeyedSlots records(n);
        for (std::size_t i = 0; i < n; ++i)
            // The key helper directly, inlined: this loop runs once per point.
            records[i] = KeyedSlot{tree_detail::keyOfPoint<D, kMaxDepth>(Vector(project<D>(cloud.points[i])), origin_, keyScale_),
                                   static_cast<std::uint32_t>(i)};
        const int leafShift = D * (kMaxDepth - depth_);
        tree_detail::radixSort(records, leafShift, D * depth_);

        points_.resize(n);
        keys_.resize(n);
        inputIndex_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            points_[i] = project<D>(cloud.points[records[i].index]);
            keys_[i] = records[i].key;
            inputIndex_[i] = records[i].index;
        }
        livePoints_ = n;
        nextInputIndex_ = static_cast<std::uint32_t>(n);

        // Levels bottom-up: runs of equal prefixes are the nodes of a level, runs of equal parent
        // prefixes among them the nodes above. Each level keeps (prefix, first child, child count).
        struct LevelNode
        {
            Key prefix;
            std::uint32_t first, count;  // leaves: point range; others: range in the level below
        };
        std::vector<std::vector<LevelNode>> levels(static_cast<std::size_t>(depth_) + 1);
        {
            std::vector<LevelNode> &leaves = levels[static_cast<std::size_t>(depth_)];
            std::uint32_t begin = 0;
            for (std::uint32_t i = 1; i <= n; ++i)
                if (i == n || (keys_[i] >> leafShift) != (keys_[begin] >> leafShift))
                {
                    leaves.push_back({keys_[begin] >> leafShift, begin, i - begin});
                    begin = i;
                }
        }
        for (int level = depth_ - 1; level >= 0; --level)
        {
            const std::vector<LevelNode> &below = levels[static_cast<std::size_t>(level) + 1];
            std::vector<LevelNode> &here = levels[static_cast<std::size_t>(level)];
            std::uint32_t first = 0;
            for (std::uint32_t i = 1; i <= below.size(); ++i)
                if (i == below.size() || (below[i].prefix >> D) != (below[first].prefix >> D))
                {
                    here.push_back({below[first].prefix >> D, first, i - first});
                    first = i;
                }
        }

        // Lay the levels out root first; children of a node are then contiguous.
        std::vector<std::size_t> offset(levels.size() + 1, 0);
        for (std::size_t level = 0; level < levels.size(); ++level)
            offset[level + 1] = offset[level] + levels[level].size();
        nodes_.assign(offset.back(), emptyNode<D>());
        for (int level = depth_; level >= 0; --level)
        {
            const auto l = static_cast<std::size_t>(level);
            for (std::size_t j = 0; j < levels[l].size(); ++j)
            {
                const LevelNode &ln = levels[l][j];
                Node &node = nodes_[offset[l] + j];
                node.depth = static_cast<std::uint8_t>(level);
                node.cell = tree_detail::cellOfPrefix<D>(ln.prefix, level);
                if (level == depth_)
                {
                    node.begin = ln.first;
                    node.end = ln.first + ln.count;
                    node.count = ln.count;
                    for (std::uint32_t i = node.begin; i < node.end; ++i)
                        node.nodeBoundary.extend(points_[i]);
                    continue;
                }
                for (std::uint32_t c = 0; c < ln.count; ++c)
                {
                    const std::size_t childIndex = offset[l + 1] + ln.first + c;
                    Node &child = nodes_[childIndex];
                    child.parent = static_cast<NodeIndex>(offset[l] + j);
                    node.children[levels[l + 1][ln.first + c].prefix & (kChildren - 1)] = static_cast<NodeIndex>(childIndex);
                    node.count += child.count;
                    node.nodeBoundary.extend(child.nodeBoundary);
                }
            }
        }
        leafCount_ = levels.back().size();
    }

    template <int D>
    double AdaptiveTree<D>::cellSize(int depth) const
    {
        return std::ldexp(size_, -depth);
    }

    template <int D>
    int AdaptiveTree<D>::childDigit(Key key, int parentDepth) const
    {
        return static_cast<int>((key >> (D * (kMaxDepth - parentDepth - 1))) & (kChildren - 1));
    }

    template <int D>
    typename AdaptiveTree<D>::Box AdaptiveTree<D>::splitBoundary(NodeIndex index) const
    {
        const Node &n = node(index);
        const double edge = cellSize(n.depth);
        Vector lo;
        for (int axis = 0; axis < D; ++axis)
            lo[axis] = origin_[axis] + n.cell[axis] * edge;
        return Box(lo, lo + Vector::Constant(edge));
    }

    template <int D>
    std::span<const typename AdaptiveTree<D>::Vector> AdaptiveTree<D>::leafPoints(NodeIndex leaf) const
    {
        const Node &n = node(leaf);
        return {points_.data() + n.begin, n.end - n.begin};
    }

    template <int D>
    std::span<const std::uint32_t> AdaptiveTree<D>::leafInputIndices(NodeIndex leaf) const
    {
        const Node &n = node(leaf);
        return {inputIndex_.data() + n.begin, n.end - n.begin};
    }

    template <int D>
    std::size_t AdaptiveTree<D>::memoryBytes() const
    {
        return nodes_.capacity() * sizeof(Node) + points_.capacity() * sizeof(Vector) + keys_.capacity() * sizeof(Key) +
               inputIndex_.capacity() * sizeof(std::uint32_t);
    }

    template <int D>
    typename AdaptiveTree<D>::NodeIndex AdaptiveTree<D>::newNode(NodeIndex parent, int depth, Key key)
    {
        Node node = emptyNode<D>();
        node.parent = parent;
        node.depth = static_cast<std::uint8_t>(depth);
        node.cell = tree_detail::cellOfPrefix<D>(key >> (D * (kMaxDepth - depth)), depth);
        nodes_.push_back(node);
        const auto index = static_cast<NodeIndex>(nodes_.size() - 1);
        if (parent != kNone)
            nodes_[static_cast<std::size_t>(parent)].children[childDigit(key, depth - 1)] = index;
        maxDepth_ = std::max(maxDepth_, depth);
        return index;
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::subdivide(std::span<const NodeIndex> leaves)
    {
        for (NodeIndex leaf : leaves)
        {
            if (leaf < 0 || static_cast<std::size_t>(leaf) >= nodes_.size() || !node(leaf).isLeaf())
                throw InvalidArgument("subdivide: node " + std::to_string(leaf) + " is not a leaf of the tree");
            if (node(leaf).depth >= kMaxDepth)
                throw InvalidArgument("subdivide: leaf " + std::to_string(leaf) + " is at the deepest level " +
                                      std::to_string(kMaxDepth));
        }
        std::vector<NodeIndex> created;
        tree_detail::KeyedSlots records, scratch;
        std::vector<Vector> movedPoints;
        std::vector<std::uint32_t> movedInput;
        for (NodeIndex leaf : leaves)
        {
            if (!node(leaf).isLeaf())
                continue;  // listed twice
            const std::uint32_t begin = node(leaf).begin, end = node(leaf).end;
            const int depth = node(leaf).depth;
            // A stable counting sort of the leaf's slots on the next digit; the range stays put.
            records.clear();
            for (std::uint32_t i = begin; i < end; ++i)
                records.push_back({keys_[i], i});
            tree_detail::radixSort(records, D * (kMaxDepth - depth - 1), D, scratch);
            movedPoints.clear();
            movedInput.clear();
            for (const KeyedSlot &r : records)
            {
                movedPoints.push_back(points_[r.index]);
                movedInput.push_back(inputIndex_[r.index]);
            }
            for (std::uint32_t i = 0; i < end - begin; ++i)
            {
                keys_[begin + i] = records[i].key;
                points_[begin + i] = movedPoints[i];
                inputIndex_[begin + i] = movedInput[i];
            }
            std::uint32_t first = begin;
            --leafCount_;  // the leaf becomes internal; each child below is a new leaf
            for (std::uint32_t i = begin + 1; i <= end; ++i)
                if (i == end || childDigit(keys_[i], depth) != childDigit(keys_[first], depth))
                {
                    const NodeIndex child = newNode(leaf, depth + 1, keys_[first]);
                    Node &c = nodes_[static_cast<std::size_t>(child)];
                    c.begin = first;
                    c.end = i;
                    c.count = i - first;
                    for (std::uint32_t s = first; s < i; ++s)
                        c.nodeBoundary.extend(points_[s]);
                    created.push_back(child);
                    ++leafCount_;
                    first = i;
                }
            Node &parent = nodes_[static_cast<std::size_t>(leaf)];
            parent.begin = parent.end = 0;
        }
        return created;
    }

    template <int D>
    void AdaptiveTree<D>::insert(const PointCloud &cloud)
    {
        const Box box = domain();
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            const Vector p = project<D>(cloud.points[i]);
            if (!p.allFinite())
                throw InvalidArgument("insert: point " + std::to_string(i) + " has a non-finite coordinate");
            if (!box.contains(p))
                throw InvalidArgument("insert: point " + std::to_string(i) + " lies outside the tree's domain");
        }
        if (livePoints_ + cloud.size() >= std::numeric_limits<std::uint32_t>::max() / 2)
            throw InvalidArgument("insert: the tree would exceed 2^31 points");
        if (cloud.empty())
            return;

        // Target leaf of each point, creating the missing branch down to depth_.
        std::vector<std::pair<NodeIndex, std::uint32_t>> targets;  // (leaf, point index in cloud)
        targets.reserve(cloud.size());
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            const Key key = keyOf(project<D>(cloud.points[i]));
            NodeIndex current = 0;
            if (nodes_.empty())
            {
                current = newNode(kNone, 0, key);
                ++leafCount_;
            }
            while (true)
            {
                const int depth = node(current).depth;
                // Leaves above depth_ are only the branch being grown here.
                const bool leaf = node(current).isLeaf();
                if (leaf && depth >= depth_)
                    break;
                const NodeIndex next = node(current).children[childDigit(key, depth)];
                if (next != kNone)
                {
                    current = next;
                    continue;
                }
                // A child under a leaf of the new branch replaces it as a leaf; under an internal
                // node it is one more.
                leafCount_ += leaf ? 0 : 1;
                current = newNode(current, depth + 1, key);
            }
            targets.emplace_back(current, static_cast<std::uint32_t>(i));
        }
        std::stable_sort(targets.begin(), targets.end(), [](const auto &a, const auto &b) { return a.first < b.first; });

        // Each receiving leaf moves to the end of the slot arrays with its new points.
        for (std::size_t t = 0; t < targets.size();)
        {
            const NodeIndex leaf = targets[t].first;
            std::size_t u = t;
            while (u < targets.size() && targets[u].first == leaf)
                ++u;
            Node &n = nodes_[static_cast<std::size_t>(leaf)];
            const auto begin = static_cast<std::uint32_t>(points_.size());
            for (std::uint32_t s = n.begin; s < n.end; ++s)
            {
                points_.push_back(points_[s]);
                keys_.push_back(keys_[s]);
                inputIndex_.push_back(inputIndex_[s]);
            }
            for (std::size_t v = t; v < u; ++v)
            {
                const std::uint32_t i = targets[v].second;
                const Vector p = project<D>(cloud.points[i]);
                points_.push_back(p);
                keys_.push_back(keyOf(p));
                inputIndex_.push_back(nextInputIndex_ + i);
            }
            Node &moved = nodes_[static_cast<std::size_t>(leaf)];
            moved.begin = begin;
            moved.end = static_cast<std::uint32_t>(points_.size());
            const auto added = static_cast<std::uint32_t>(u - t);
            for (NodeIndex up = leaf; up != kNone; up = node(up).parent)
            {
                Node &a = nodes_[static_cast<std::size_t>(up)];
                a.count += added;
                for (std::size_t v = t; v < u; ++v)
                    a.nodeBoundary.extend(project<D>(cloud.points[targets[v].second]));
            }
            t = u;
        }
        livePoints_ += cloud.size();
        nextInputIndex_ += static_cast<std::uint32_t>(cloud.size());
        if (points_.size() > 2 * livePoints_)
            compact();
    }

    template <int D>
    void AdaptiveTree<D>::compact()
    {
        LargeArray<Vector> points;
        LargeArray<Key> keys;
        LargeArray<std::uint32_t> input;
        points.reserve(livePoints_);
        keys.reserve(livePoints_);
        input.reserve(livePoints_);
        for (Node &n : nodes_)
        {
            if (!n.isLeaf())
                continue;
            const auto begin = static_cast<std::uint32_t>(points.size());
            for (std::uint32_t s = n.begin; s < n.end; ++s)
            {
                points.push_back(points_[s]);
                keys.push_back(keys_[s]);
                input.push_back(inputIndex_[s]);
            }
            n.begin = begin;
            n.end = static_cast<std::uint32_t>(points.size());
        }
        points_.swap(points);
        keys_.swap(keys);
        inputIndex_.swap(input);
    }

    template class AdaptiveTree<2>;
    template class AdaptiveTree<3>;
}  // namespace aoctomap
