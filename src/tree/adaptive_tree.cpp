// AdaptiveTree construction, refinement and insertion. Queries are in tree_queries.cpp.

#include "aoctomap/tree/adaptive_tree.h"

#include "aoctomap/error.h"

#include "chunk_runner.h"
#include "morton.h"
#include "radix_sort.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

namespace aoctomap
{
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
        /// The exponent field of a double, and its lowest bit: the sum of the two carries into bit
        /// 63 exactly when the exponent is all ones (inf or NaN).
        constexpr std::uint64_t kExponentBits = 0x7ff0000000000000ull, kExponentOne = 0x0010000000000000ull;

        /// How many points ahead the gather of the sorted points prefetches.
        constexpr std::size_t kGatherLookahead = 16;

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

        /// The cloud's bounds in D dimensions; InvalidArgument naming the first point with a
        /// non-finite coordinate, whatever the thread count.
        template <int D, typename Source>
        Eigen::AlignedBox<double, D> cloudBounds(const Source &cloud, tree_detail::ChunkRunner &runner)
        {
            using Vector = Eigen::Matrix<double, D, 1>;
            using Box = Eigen::AlignedBox<double, D>;
            const std::size_t n = cloud.size();
            // The bounds per chunk, and each chunk's first non-finite point, so the error names the
            // first one of the cloud whatever the thread count.
            std::vector<Box> chunkBounds(runner.chunks());
            std::vector<std::size_t> firstBad(runner.chunks(), n);
            runner.forEachChunk(n, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
                // Branch-free: a per-point finiteness test and branch cost as much as the rest of
                // the pass. Bit 63 of nonFinite gets set by any coordinate whose exponent is all
                // ones (inf or NaN); only then is the chunk searched for the first such point.
                Vector lo = Vector::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
                std::uint64_t nonFinite = 0;
                for (std::size_t i = begin; i < end; ++i)
                {
                    const Vector p = project<D>(cloud[i]);
                    for (int axis = 0; axis < D; ++axis)
                        nonFinite |= (std::bit_cast<std::uint64_t>(p[axis]) & kExponentBits) + kExponentOne;
                    lo = lo.cwiseMin(p);
                    hi = hi.cwiseMax(p);
                }
                chunkBounds[chunk] = Box(lo, hi);
                if (nonFinite >> 63)
                    for (std::size_t i = begin; i < end && firstBad[chunk] == n; ++i)
                        if (!project<D>(cloud[i]).allFinite())
                            firstBad[chunk] = i;
            });
            Box bounds;
            bounds.setEmpty();
            for (std::size_t chunk = 0; chunk < runner.chunks(); ++chunk)
            {
                if (firstBad[chunk] < n)
                    throw InvalidArgument("point " + std::to_string(firstBad[chunk]) + " has a non-finite coordinate");
                bounds.extend(chunkBounds[chunk]);
            }
            return bounds;
        }

        /// A cloud's points as a source the construction indexes like PointRows.
        struct CloudPoints
        {
            const Point3 *points;
            std::size_t count;
            std::size_t size() const { return count; }
            const Point3 &operator[](std::size_t i) const { return points[i]; }
            const Point3 *row(std::size_t i) const { return points + i; }
        };

        template <int D, typename T>
        void checkRows(const PointRows<T> &rows)
        {
            if (rows.columns != 2 && rows.columns != 3)
                throw InvalidArgument("point rows have " + std::to_string(rows.columns) + " columns; expected 2 or 3");
            if (D == 3 && rows.columns != 3)
                throw InvalidArgument("a 3D tree needs 3 columns (x, y, z), got 2");
            if (rows.count > 0 && rows.data == nullptr)
                throw InvalidArgument("point rows of " + std::to_string(rows.count) + " points have no data");
        }

        void checkResolution(const TreeResolution &resolution)
        {
            const bool isDepth = resolution.kind == TreeResolution::Kind::Depth;
            if (!std::isfinite(resolution.value) || (isDepth ? resolution.value < 0 : !(resolution.value > 0)))
                throw InvalidArgument(std::string(isDepth ? "tree depth " : "tree resolution ") +
                                      std::to_string(resolution.value) + (isDepth ? " must be >= 0" : " must be finite and > 0"));
        }
    }  // namespace

    template <int D>
    typename AdaptiveTree<D>::Key AdaptiveTree<D>::keyOf(const Vector &p) const
    {
        return tree_detail::CellQuantizer<D, Vector>(origin_, keyScale_, kMaxDepth, kMaxDepth).prefix(p);
    }

    template <int D>
    AdaptiveTree<D>::AdaptiveTree()
      : keyScale_(std::ldexp(1.0, kMaxDepth))
    {
    }

    template <int D>
    AdaptiveTree<D>::AdaptiveTree(const PointCloud &cloud, const TreeResolution &resolution, const std::optional<Box> &domain,
                                  int threads)
    {
        build(CloudPoints{cloud.points.data(), cloud.size()}, resolution, domain, threads);
    }

    template <int D>
    AdaptiveTree<D>::AdaptiveTree(const PointRows<double> &rows, const TreeResolution &resolution,
                                  const std::optional<Box> &domain, int threads)
    {
        checkRows<D>(rows);
        build(rows, resolution, domain, threads);
    }

    template <int D>
    AdaptiveTree<D>::AdaptiveTree(const PointRows<float> &rows, const TreeResolution &resolution,
                                  const std::optional<Box> &domain, int threads)
    {
        checkRows<D>(rows);
        build(rows, resolution, domain, threads);
    }

    template <int D>
    template <typename Source>
    void AdaptiveTree<D>::build(const Source &cloud, const TreeResolution &resolution, const std::optional<Box> &domain,
                                int threads)
    {
        const std::size_t n = cloud.size();
        if (n >= std::numeric_limits<std::uint32_t>::max() / 2)
            throw InvalidArgument("cloud of " + std::to_string(n) + " points exceeds the 2^31 limit of a tree");
        tree_detail::ChunkRunner runner(threads, n);
        const Box bounds = cloudBounds<D>(cloud, runner);
        checkResolution(resolution);
        chooseRootCell(resolution, domain, bounds, n);
        if (n == 0)
            return;

        // Points and input indices in Morton order of their leaves, and the leaves' point ranges.
        LargeArray<LevelNode> leaves;
        if (D * depth_ <= 32)
            sortIntoLeaves<std::uint32_t>(cloud, runner, leaves);
        else
            sortIntoLeaves<std::uint64_t>(cloud, runner, leaves);
        livePoints_ = n;
        nextInputIndex_ = static_cast<std::uint32_t>(n);
        buildNodes(std::move(leaves));
    }

    template <int D>
    void AdaptiveTree<D>::chooseRootCell(const TreeResolution &resolution, const std::optional<Box> &domain, const Box &bounds,
                                         std::size_t n)
    {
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
            const double magnitude =
                n > 0 ? std::max(bounds.min().cwiseAbs().maxCoeff(), bounds.max().cwiseAbs().maxCoeff()) : 0.0;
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
    }

    template <int D>
    void AdaptiveTree<D>::buildNodes(LargeArray<LevelNode> leaves)
    {
        // Levels bottom-up: runs of equal parent prefixes among the nodes of a level are the nodes
        // above. Each node gets its points and box from its children here, and each child its
        // parent's position in the level above, so the nodes can then be written once each, in
        // their final order.
        std::vector<LargeArray<LevelNode>> levels(static_cast<std::size_t>(depth_) + 1);
        levels[static_cast<std::size_t>(depth_)] = std::move(leaves);
        for (int level = depth_ - 1; level >= 0; --level)
        {
            LargeArray<LevelNode> &below = levels[static_cast<std::size_t>(level) + 1];
            LargeArray<LevelNode> &here = levels[static_cast<std::size_t>(level)];
            for (std::uint32_t first = 0; first < below.size();)
            {
                const Key prefix = below[first].prefix >> D;
                LevelNode node{prefix, first, 0, 0, 0, below[first].box};
                std::uint32_t i = first;
                for (; i < below.size() && (below[i].prefix >> D) == prefix; ++i)
                {
                    below[i].parent = static_cast<std::uint32_t>(here.size());
                    node.points += below[i].points;
                    node.box.extend(below[i].box);
                }
                node.count = i - first;
                here.push_back(node);
                first = i;
            }
        }

        // The nodes root first, level by level; children of a node are then contiguous. A cell is
        // its parent's cell doubled plus its digit.
        std::vector<std::size_t> offset(levels.size() + 1, 0);
        for (std::size_t level = 0; level < levels.size(); ++level)
            offset[level + 1] = offset[level] + levels[level].size();
        // Filled in place: a Node built on the stack and copied in stalled on the copy's loads of
        // the fields just stored.
        nodes_.resize(offset.back());
        std::size_t next = 0;
        for (int level = 0; level <= depth_; ++level)
        {
            const auto l = static_cast<std::size_t>(level);
            for (const LevelNode &ln : levels[l])
            {
                Node &node = nodes_[next++];
                node.children.fill(kNone);
                node.depth = static_cast<std::uint8_t>(level);
                node.count = ln.points;
                node.nodeBoundary = ln.box;
                if (level > 0)
                {
                    node.parent = static_cast<NodeIndex>(offset[l - 1] + ln.parent);
                    const Node &parent = nodes_[static_cast<std::size_t>(node.parent)];
                    for (int axis = 0; axis < D; ++axis)
                        node.cell[axis] = 2 * parent.cell[axis] + static_cast<std::uint32_t>((ln.prefix >> axis) & 1);
                }
                if (level == depth_)
                {
                    node.begin = ln.first;
                    node.end = ln.first + ln.count;
                }
                else
                    for (std::uint32_t c = ln.first; c < ln.first + ln.count; ++c)
                        node.children[levels[l + 1][c].prefix & (kChildren - 1)] = static_cast<NodeIndex>(offset[l + 1] + c);
            }
        }
        leafCount_ = levels.back().size();
        nodesAtDepth_.fill(0);
        for (std::size_t level = 0; level < levels.size(); ++level)
            nodesAtDepth_[level] = static_cast<std::uint32_t>(levels[level].size());
    }

    template <int D>
    template <typename Prefix, typename Source>
    void AdaptiveTree<D>::sortIntoLeaves(const Source &in, tree_detail::ChunkRunner &runner, LargeArray<LevelNode> &leaves)
    {
        // Only the top D * depth_ bits of a key, its leaf prefix, decide the leaf, so only they are
        // sorted, stably (points keep their input order within a leaf). Every pass over the input
        // runs in chunks (see ChunkRunner); counting per chunk keeps the sort stable.
        const std::size_t n = in.size();
        const std::size_t chunks = runner.chunks();
        const int bits = D * depth_;
        // Locals, not members: the stores into points_ and inputIndex_ could alias the members,
        // which would reload them for every point.
        const tree_detail::CellQuantizer<D, Vector> quantizer(origin_, keyScale_, kMaxDepth, depth_);
        const auto prefixOf = [&](std::size_t i) {
            return static_cast<Prefix>(quantizer.prefix(Vector(project<D>(in[i]))));
        };
        points_.resize(n);
        inputIndex_.resize(n);
        Vector *points = points_.data();
        std::uint32_t *input = inputIndex_.data();
        const tree_detail::RadixDigits digits(bits);
        if (digits.passes <= 1)
        {
            // One counting pass (up to 2^16 leaf cells). Each point's cell and its rank among the
            // chunk's points of that cell are stored while counting; a point's slot is then its
            // cell's first slot for the chunk plus its rank, with no counter to update (a counter
            // bumped point after point stalls each store on the previous one: consecutive points
            // mostly share a cell). The cloud is read in order both times, and the nonzero counts
            // are the leaves.
            const std::size_t cellCount = std::size_t{1} << bits;
            std::vector<std::uint32_t> start(chunks * cellCount, 0);  // chunk-major: counts, then first slots
            LargeArray<std::uint16_t> cells(n);
            LargeArray<std::uint32_t> ranks(n);
            leaves.reserve(std::min(cellCount, n));
            runner.forEachChunk(n, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
                std::uint32_t *count = start.data() + chunk * cellCount;
                for (std::size_t i = begin; i < end; ++i)
                {
                    const auto cell = static_cast<std::uint16_t>(prefixOf(i));
                    cells[i] = cell;
                    ranks[i] = count[cell]++;
                }
            });
            // First slots cell by cell, chunk by chunk within a cell: input order within a leaf.
            std::uint32_t sum = 0;
            for (std::size_t cell = 0; cell < cellCount; ++cell)
            {
                const std::uint32_t first = sum;
                for (std::size_t chunk = 0; chunk < chunks; ++chunk)
                {
                    std::uint32_t &slot = start[chunk * cellCount + cell];
                    const std::uint32_t count = slot;
                    slot = sum;
                    sum += count;
                }
                if (sum > first)
                    leaves.push_back({cell, first, sum - first, sum - first, 0, Box()});
            }
            runner.forEachChunk(n, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
                const std::uint32_t *first = start.data() + chunk * cellCount;
                for (std::size_t i = begin; i < end; ++i)
                {
                    const std::uint32_t slot = first[cells[i]] + ranks[i];
                    points[slot] = project<D>(in[i]);
                    input[slot] = static_cast<std::uint32_t>(i);
                }
            });
            // The leaves' boxes in a pass over the sorted points (growing them while counting
            // instead was slower: a point's box update waits on its neighbour's, in memory).
            runner.forEachChunk(leaves.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
                for (std::size_t l = begin; l < end; ++l)
                {
                    LevelNode &leaf = leaves[l];
                    // In a local, as a box in memory might alias the points and be reloaded.
                    Box box;
                    box.setEmpty();
                    for (std::uint32_t i = leaf.first; i < leaf.first + leaf.count; ++i)
                        box.extend(points[i]);
                    leaf.box = box;
                }
            });
            return;
        }

        // Several passes. (1) Each point's prefix, written as a record with the point's index
        // while every radix digit's histogram is counted (per chunk, then summed). (2) A stable
        // LSD radix sort of the records. (3) The runs of equal prefixes are the leaves. (4) One
        // gather of the points in sorted order, leaf by leaf. The records hold the index instead
        // of the point, so the sort moves 8 bytes per point and pass (with a 32-bit prefix)
        // rather than the point and its index.
        tree_detail::PrefixRecords<Prefix> records(n), buffer;
        std::vector<tree_detail::RadixHistograms> chunkHistograms(chunks, tree_detail::RadixHistograms(digits));
        runner.forEachChunk(n, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
            tree_detail::RadixHistograms &histograms = chunkHistograms[chunk];
            for (std::size_t i = begin; i < end; ++i)
            {
                const Prefix prefix = prefixOf(i);
                records[i] = {prefix, static_cast<std::uint32_t>(i)};
                histograms.add(digits, prefix);
            }
        });
        tree_detail::RadixHistograms &histograms = chunkHistograms[0];
        for (std::size_t chunk = 1; chunk < chunks; ++chunk)
            for (std::size_t d = 0; d < histograms.counts.size(); ++d)
                histograms.counts[d] += chunkHistograms[chunk].counts[d];
        tree_detail::radixSort(records, buffer, digits, histograms);
        std::size_t leafCount = 1;
        for (std::size_t i = 1; i < n; ++i)
            leafCount += records[i].prefix != records[i - 1].prefix;
        leaves.resize(leafCount);
        for (std::uint32_t i = 0, leaf = 0; i < n; ++leaf)
        {
            const std::uint32_t begin = i;
            while (i < n && records[i].prefix == records[begin].prefix)
                ++i;
            leaves[leaf] = {records[begin].prefix, begin, i - begin, i - begin, 0, Box()};
        }
        runner.forEachChunk(leafCount, [&](std::size_t, std::size_t firstLeaf, std::size_t endLeaf) {
            for (std::size_t l = firstLeaf; l < endLeaf; ++l)
            {
                LevelNode &leaf = leaves[l];
                // The running box in two vectors that stay in registers (a Box whose address
                // escapes into the leaf list would be stored and reloaded for every point).
                Vector lo = Vector::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
                for (std::size_t i = leaf.first; i < leaf.first + leaf.count; ++i)
                {
                    // The reads of the cloud are random here: ask for them a few points ahead.
#if defined(__GNUC__)
                    if (i + kGatherLookahead < n)
                        __builtin_prefetch(in.row(records[i + kGatherLookahead].index));
#endif
                    const Vector p = project<D>(in[records[i].index]);
                    points[i] = p;
                    input[i] = records[i].index;
                    lo = lo.cwiseMin(p);
                    hi = hi.cwiseMax(p);
                }
                leaf.box = Box(lo, hi);
            }
        });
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
    typename AdaptiveTree<D>::CellAddress AdaptiveTree<D>::cellOfBox(const Box &box) const
    {
        // size / edge is 2^depth up to rounding: the exponent of 1.5 times it.
        const double edge = box.max()[0] - box.min()[0];
        const int depth = edge > 0 ? std::clamp(std::ilogb(1.5 * size_ / edge), 0, kMaxDepth) : kMaxDepth;
        CellAddress address;
        address.depth = depth;
        const double s = cellSize(depth), last = std::ldexp(1.0, depth) - 1;
        for (int axis = 0; axis < D; ++axis)
        {
            const double centre = (box.min()[axis] + box.max()[axis]) / 2;
            address.cell[static_cast<std::size_t>(axis)] =
                static_cast<std::uint32_t>(std::clamp(std::floor((centre - origin_[axis]) / s), 0.0, last));
        }
        return address;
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
    Span<const typename AdaptiveTree<D>::Vector> AdaptiveTree<D>::leafPoints(NodeIndex leaf) const
    {
        const Node &n = node(leaf);
        return {points_.data() + n.begin, n.end - n.begin};
    }

    template <int D>
    Span<const std::uint32_t> AdaptiveTree<D>::leafInputIndices(NodeIndex leaf) const
    {
        const Node &n = node(leaf);
        return {inputIndex_.data() + n.begin, n.end - n.begin};
    }

    template <int D>
    std::size_t AdaptiveTree<D>::memoryBytes() const
    {
        return nodes_.capacity() * sizeof(Node) + points_.capacity() * sizeof(Vector) +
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
        ++nodesAtDepth_[static_cast<std::size_t>(depth)];
        return index;
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::subdivide(Span<const NodeIndex> leaves)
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
        std::vector<std::uint8_t> digits;
        std::vector<Vector> movedPoints;
        std::vector<std::uint32_t> movedInput;
        for (NodeIndex leaf : leaves)
        {
            if (!node(leaf).isLeaf())
                continue;  // listed twice
            const std::uint32_t begin = node(leaf).begin, end = node(leaf).end;
            const int depth = node(leaf).depth;
            // A stable counting sort of the leaf's slots on the next digit of their keys; the
            // range stays put.
            digits.resize(end - begin);
            std::array<std::uint32_t, kChildren + 1> start{};
            for (std::uint32_t i = begin; i < end; ++i)
            {
                digits[i - begin] = static_cast<std::uint8_t>(childDigit(keyOf(points_[i]), depth));
                ++start[digits[i - begin] + 1];
            }
            for (int c = 0; c < kChildren; ++c)
                start[c + 1] += start[c];
            const std::array<std::uint32_t, kChildren + 1> bounds = start;
            movedPoints.resize(end - begin);
            movedInput.resize(end - begin);
            for (std::uint32_t i = begin; i < end; ++i)
            {
                const std::uint32_t slot = start[digits[i - begin]]++;
                movedPoints[slot] = points_[i];
                movedInput[slot] = inputIndex_[i];
            }
            std::copy(movedPoints.begin(), movedPoints.end(), points_.begin() + begin);
            std::copy(movedInput.begin(), movedInput.end(), inputIndex_.begin() + begin);
            --leafCount_;  // the leaf becomes internal; each child below is a new leaf
            NodeIndex lastChild = kNone;
            for (int digit = 0; digit < kChildren; ++digit)
            {
                const std::uint32_t first = begin + bounds[digit], last = begin + bounds[digit + 1];
                if (first == last)
                    continue;
                const NodeIndex child = newNode(leaf, depth + 1, keyOf(points_[first]));
                Node &c = nodes_[static_cast<std::size_t>(child)];
                c.begin = first;
                c.end = last;
                c.count = last - first;
                for (std::uint32_t i = first; i < last; ++i)
                    c.nodeBoundary.extend(points_[i]);
                created.push_back(child);
                ++leafCount_;
                lastChild = child;
            }
            // The leaf's spare slots follow its last child's range.
            Node &parent = nodes_[static_cast<std::size_t>(leaf)];
            if (lastChild != kNone)
                nodes_[static_cast<std::size_t>(lastChild)].spare = parent.spare;
            parent.begin = parent.end = 0;
            parent.spare = 0;
        }
        return created;
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::insert(const PointCloud &cloud)
    {
        return insert(Span<const Point3>(cloud.points));
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::insert(Span<const Point3> cloud)
    {
        return insert(cloud, Span<const NodeIndex>());
    }

    template <int D>
    std::vector<typename AdaptiveTree<D>::NodeIndex> AdaptiveTree<D>::insert(Span<const Point3> cloud,
                                                                             Span<const NodeIndex> hints)
    {
        if (!hints.empty() && hints.size() != cloud.size())
            throw InvalidArgument("insert: " + std::to_string(hints.size()) + " leaf hints for " + std::to_string(cloud.size()) +
                                  " points (one per point, or none)");
        const Box box = domain();
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            const Vector p = project<D>(cloud[i]);
            if (!p.allFinite())
                throw InvalidArgument("insert: point " + std::to_string(i) + " has a non-finite coordinate");
            if (!box.contains(p))
                throw InvalidArgument("insert: point " + std::to_string(i) + " lies outside the tree's domain");
        }
        if (livePoints_ + cloud.size() >= std::numeric_limits<std::uint32_t>::max() / 2)
            throw InvalidArgument("insert: the tree would exceed 2^31 points");
        if (cloud.empty())
            return {};

        // Target leaf of each point, creating the missing branch down to depth_. Points come in
        // runs that share a leaf (a scan's beams sweep a surface): while a point's key has the
        // last target's prefix at that leaf's depth it goes there too, without the descent.
        std::vector<std::pair<NodeIndex, std::uint32_t>> targets;  // (leaf, point index in cloud)
        targets.reserve(cloud.size());
        NodeIndex lastLeaf = kNone;
        Key lastPrefix = 0;
        int lastShift = 0;
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            const Key key = keyOf(project<D>(cloud[i]));
            if (lastLeaf != kNone && (key >> lastShift) == lastPrefix)
            {
                targets.emplace_back(lastLeaf, static_cast<std::uint32_t>(i));
                continue;
            }
            // A hint the tree confirms spares the descent.
            const NodeIndex current = !hints.empty() && isLeafOf(hints[i], key) ? hints[i] : growLeafFor(key);
            targets.emplace_back(current, static_cast<std::uint32_t>(i));
            lastLeaf = current;
            lastShift = D * (kMaxDepth - node(current).depth);
            lastPrefix = key >> lastShift;
        }
        std::stable_sort(targets.begin(), targets.end(), [](const auto &a, const auto &b) { return a.first < b.first; });

        // Each receiving leaf takes its new points into its spare slots. When they do not fit, it
        // moves to the end of the slot arrays first, with a quarter of its new size spare: moving
        // on every insertion copied each receiving leaf whole, every scan, and the garbage it left
        // forced a compaction of the whole map every few scans.
        std::vector<NodeIndex> receiving;
        for (std::size_t t = 0; t < targets.size();)
        {
            const NodeIndex leaf = targets[t].first;
            receiving.push_back(leaf);
            std::size_t u = t;
            while (u < targets.size() && targets[u].first == leaf)
                ++u;
            Node &n = nodes_[static_cast<std::size_t>(leaf)];
            std::size_t room = n.spare;
            if (u - t > room)
            {
                const std::size_t held = n.end - n.begin, size = held + (u - t);
                const std::size_t begin = points_.size(), spare = std::min<std::size_t>(size / 4, kMaxSpare);
                points_.resize(begin + size + spare);
                inputIndex_.resize(begin + size + spare);
                std::copy(points_.begin() + n.begin, points_.begin() + n.end, points_.begin() + begin);
                std::copy(inputIndex_.begin() + n.begin, inputIndex_.begin() + n.end, inputIndex_.begin() + begin);
                n.begin = static_cast<std::uint32_t>(begin);
                n.end = static_cast<std::uint32_t>(begin + held);
                room = size - held + spare;
            }
            Box added;
            added.setEmpty();
            for (std::size_t v = t; v < u; ++v)
            {
                const std::uint32_t i = targets[v].second;
                const Vector p = project<D>(cloud[i]);
                points_[n.end] = p;
                inputIndex_[n.end] = nextInputIndex_ + i;
                ++n.end;
                added.extend(p);
            }
            n.spare = static_cast<std::uint16_t>(room - (u - t));
            // Boxes nest: above the first ancestor whose box holds the new points, all do.
            const auto count = static_cast<std::uint32_t>(u - t);
            bool grow = true;
            for (NodeIndex up = leaf; up != kNone; up = node(up).parent)
            {
                Node &a = nodes_[static_cast<std::size_t>(up)];
                a.count += count;
                grow = grow && !a.nodeBoundary.contains(added);
                if (grow)
                    a.nodeBoundary.extend(added);
            }
            t = u;
        }
        livePoints_ += cloud.size();
        nextInputIndex_ += static_cast<std::uint32_t>(cloud.size());
        compactIfSparse();
        return receiving;
    }

    template <int D>
    typename AdaptiveTree<D>::NodeIndex AdaptiveTree<D>::growLeafFor(Key key)
    {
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
                return current;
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
    }

    template <int D>
    bool AdaptiveTree<D>::isLeafOf(NodeIndex index, Key key) const
    {
        if (index < 0 || static_cast<std::size_t>(index) >= nodes_.size())
            return false;
        const Node &n = node(index);
        // Leaves above depth_ are a branch being grown; below it, the prefix names the cell.
        return n.isLeaf() && n.depth >= depth_ &&
               (key >> (D * (kMaxDepth - n.depth))) == tree_detail::interleaveLow<D>(n.cell, n.depth);
    }

    template <int D>
    void AdaptiveTree<D>::compactIfSparse()
    {
        // A compacted leaf keeps at most a quarter of its points spare, so the slots are then at
        // most 1.25 times the points, well below the bound.
        if (points_.size() > 2 * livePoints_ + 1024)
            compact();
    }

    template <int D>
    void AdaptiveTree<D>::compact()
    {
        LargeArray<Vector> points;
        LargeArray<std::uint32_t> input;
        points.reserve(livePoints_ + livePoints_ / 4);
        input.reserve(livePoints_ + livePoints_ / 4);
        for (Node &n : nodes_)
        {
            if (!n.isLeaf())
                continue;
            const auto begin = static_cast<std::uint32_t>(points.size());
            for (std::uint32_t s = n.begin; s < n.end; ++s)
            {
                points.push_back(points_[s]);
                input.push_back(inputIndex_[s]);
            }
            n.begin = begin;
            n.end = static_cast<std::uint32_t>(points.size());
            n.spare = static_cast<std::uint16_t>(std::min<std::uint32_t>(n.spare, (n.end - n.begin) / 4));
            points.resize(points.size() + n.spare);
            input.resize(input.size() + n.spare);
        }
        points_.swap(points);
        inputIndex_.swap(input);
    }

    template class AdaptiveTree<2>;
    template class AdaptiveTree<3>;
}  // namespace aoctomap
