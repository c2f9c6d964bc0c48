#pragma once
// AdaptiveTree<D>: the paper's adaptive quadtree (D = 2) / octree (D = 3), Data Structures 2 and 3
// and Algorithm 1.
//
// - The domain is a cube (square) of edge L with its minimum corner at origin(); it is bisected on
//   every axis at once, so a node at depth d is a cube of edge L / 2^d: its SplitBoundary. Its
//   NodeBoundary is the tight axis-aligned box of the points below it.
// - Sparse: a node exists only where points are. Nodes live in one flat array and refer to their
//   parent and children by index (kNone where a child holds no point).
// - Leaves own their points: a contiguous range of the tree's reordered point array. Internal
//   nodes know how many points lie below them.
// - Construction streams the points: a Morton (Z-order) key per point, an LSD radix sort on the
//   bits that decide the leaf, then one pass that cuts the sorted keys into leaves and parents.
// - Refinement (the paper's dynamic partition) splits chosen leaves one level, and insertion adds
//   points; both touch only the nodes concerned, never rebuild the tree.
//
// A 2D tree reads x and y of each point and ignores z.

#include "aoctomap/detail/huge_page_allocator.h"
#include "aoctomap/point_cloud.h"
#include "aoctomap/span.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace aoctomap
{
    namespace tree_detail
    {
        class ChunkRunner;
    }

    /// How deep the tree goes: a fixed depth, the paper's MCR rule, or a leaf edge.
    struct TreeResolution
    {
        enum class Kind
        {
            Depth,
            Mcr,
            LeafSize
        };
        Kind kind = Kind::Depth;
        double value = 6;  ///< depth, MCR edge p, or leaf edge, by kind
        double k = 2;      ///< MCR factor, k > 1

        static TreeResolution depth(int d) { return {Kind::Depth, static_cast<double>(d), 2}; }
        /// depth = ceil(log2(L / (k p))): leaves of edge <= k p.
        static TreeResolution mcr(double p, double k = 2) { return {Kind::Mcr, p, k}; }
        /// Leaves of exactly this edge: the domain grows to leafSize * 2^depth.
        static TreeResolution leafSize(double s) { return {Kind::LeafSize, s, 2}; }
    };

    /// The paper's MCR rule: depth = ceil(log2(L / (k p))), at least 0. InvalidArgument unless
    /// L > 0, p > 0 and k > 1 (all finite).
    int depthFor(double L, double p, double k);

    /// The paper's adaptive quadtree (D = 2) / octree (D = 3) over a point cloud: sparse nodes in one
    /// flat array, leaves owning contiguous ranges of the reordered points.
    template <int D>
    class AdaptiveTree
    {
        static_assert(D == 2 || D == 3, "AdaptiveTree is defined for 2 and 3 dimensions");

    public:
        using Vector = Eigen::Matrix<double, D, 1>;
        using Box = Eigen::AlignedBox<double, D>;
        using NodeIndex = std::int32_t;
        static constexpr int kChildren = 1 << D;
        /// Bits of each coordinate in a key: the deepest level a node can have.
        static constexpr int kMaxDepth = D == 2 ? 31 : 21;
        static constexpr NodeIndex kNone = -1;

        struct Node
        {
            NodeIndex parent = kNone;
            std::array<NodeIndex, kChildren> children;
            /// Leaves: the range [begin, end) of points(). Internal nodes: unused (0, 0).
            std::uint32_t begin = 0, end = 0;
            /// Points below this node.
            std::uint32_t count = 0;
            std::uint8_t depth = 0;
            /// Leaves: the slots [end, end + spare) are free, for insertions to fill in place (in
            /// the node's padding: no byte more per node).
            std::uint16_t spare = 0;
            /// Integer coordinates of the node's cell among the 2^depth cells per axis.
            std::array<std::uint32_t, D> cell{};
            /// Tight box of the points below (the paper's NodeBoundary).
            Box nodeBoundary;

            bool isLeaf() const
            {
                for (NodeIndex child : children)
                    if (child != kNone)
                        return false;
                return true;
            }
        };

        struct NearestPoint
        {
            std::size_t slot = 0;  ///< into point()
            double distance = std::numeric_limits<double>::infinity();
            bool found() const { return distance < std::numeric_limits<double>::infinity(); }
        };

        /// An empty tree over the unit cube at the origin.
        AdaptiveTree();

        /// Builds the tree over `cloud`. Without a domain the cloud's bounds are used, padded so no
        /// point lies on the far faces (with a leaf size, the origin is also moved down onto a
        /// multiple of it, so leaves sit on the world grid of that edge); a given domain box must hold every point (its longest edge
        /// becomes L, its minimum corner the origin). Throws InvalidArgument for non-finite points,
        /// points outside the domain, an empty or non-finite domain, or a resolution that is out of
        /// range or deeper than kMaxDepth.
        ///
        /// threads: 0 builds on every core (clouds of 2^17 points and more), else on at most that
        /// many; the tree is the same for any value. InvalidArgument for threads < 0.
        AdaptiveTree(const PointCloud &cloud, const TreeResolution &resolution, const std::optional<Box> &domain = {},
                     int threads = 0);
        /// The same over points read in place from rows of numbers (no copy of the input: the
        /// tree keeps only its own reordered points). InvalidArgument, in addition, for columns
        /// other than 2 or 3, or 2 columns in a 3D tree, or a null buffer with points.
        AdaptiveTree(const PointRows<double> &rows, const TreeResolution &resolution, const std::optional<Box> &domain = {},
                     int threads = 0);
        AdaptiveTree(const PointRows<float> &rows, const TreeResolution &resolution, const std::optional<Box> &domain = {},
                     int threads = 0);

        // --- Shape -----------------------------------------------------------------------------
        const Vector &origin() const { return origin_; }
        /// Edge of the root cell.
        double domainSize() const { return size_; }
        Box domain() const { return Box(origin_, origin_ + Vector::Constant(size_)); }
        /// The depth the tree was built at (refinement goes deeper).
        int depth() const { return depth_; }
        /// The deepest node present.
        int maxDepth() const { return maxDepth_; }
        double leafSize() const { return cellSize(depth_); }
        double cellSize(int depth) const;
        /// A cell of the tree by its depth and integer coordinates among the 2^depth per axis.
        struct CellAddress
        {
            int depth = 0;
            std::array<std::uint32_t, D> cell{};
        };
        /// The cell whose SplitBoundary a box is (as splitBoundary() gives it, or a scan update's
        /// changed cells): its edge gives the depth (rounded to the nearest, clamped to
        /// 0..kMaxDepth), its centre the cell (clamped into the domain).
        CellAddress cellOfBox(const Box &box) const;

        bool empty() const { return nodes_.empty(); }
        NodeIndex root() const { return nodes_.empty() ? kNone : 0; }
        Span<const Node> nodes() const { return nodes_; }
        const Node &node(NodeIndex index) const { return nodes_[static_cast<std::size_t>(index)]; }
        std::size_t leafCount() const { return leafCount_; }
        /// Points held (inserted ones included).
        std::size_t pointCount() const { return livePoints_; }
        /// The cell box of a node (the paper's SplitBoundary).
        Box splitBoundary(NodeIndex index) const;

        /// A leaf's points, and for each the index it had in the input cloud (inserted points
        /// continue the numbering after the cloud's).
        Span<const Vector> leafPoints(NodeIndex leaf) const;
        Span<const std::uint32_t> leafInputIndices(NodeIndex leaf) const;
        const Vector &point(std::size_t slot) const { return points_[slot]; }
        /// The input index (see leafInputIndices) of the point at a slot.
        std::uint32_t inputIndex(std::size_t slot) const { return inputIndex_[slot]; }
        /// Approximate heap bytes held by the tree.
        std::size_t memoryBytes() const;

        // --- Queries (const, exact) --------------------------------------------------------------
        /// The leaf whose cell holds p, or kNone (outside the domain, or no points there).
        NodeIndex leafAt(const Vector &p) const;
        /// leafAt of many points: leaves[i] for points[i] (sizes must match: InvalidArgument). The
        /// descents go a level at a time side by side, each node's load started a step before it
        /// is read, so that where the caches do not hold the tree their misses overlap.
        void leavesAt(Span<const Vector> points, Span<NodeIndex> leaves) const;
        /// The node at `depth` whose cell holds p, or kNone (outside the domain, no points there, or
        /// a leaf above that depth holds p).
        NodeIndex nodeAt(const Vector &p, int depth) const;
        /// Leaves whose SplitBoundary intersects the closed box.
        std::vector<NodeIndex> leavesInBox(const Box &box) const;
        /// Calls visit(leafIndex) for every leaf, in Morton order of the build.
        void forEachLeaf(const std::function<void(NodeIndex)> &visit) const;
        /// Calls visit(nodeIndex) for every node whose SplitBoundary intersects the box, parents
        /// before children; visit returns false to skip the node's children.
        void visitNodes(const Box &box, const std::function<bool(NodeIndex)> &visit) const;
        /// The nearest point to p and its distance; not found() on an empty tree.
        NearestPoint nearest(const Vector &p) const;
        /// Whether some point lies within distance r (<= r) of the segment a-b.
        bool anyPointNearSegment(const Vector &a, const Vector &b, double r) const;
        /// The slots (into point()) of every point within distance r (<= r) of the segment a-b; at
        /// most `limit` of them (the first the walk meets), for callers that give up past it.
        std::vector<std::size_t> pointsNearSegment(const Vector &a, const Vector &b, double r,
                                                   std::size_t limit = std::numeric_limits<std::size_t>::max()) const;
        /// Whether some point lies within distance r (<= r) of p.
        bool anyPointNear(const Vector &p, double r) const { return anyPointNearSegment(p, p, r); }

        // --- Changes (local) ---------------------------------------------------------------------
        /// Splits each given leaf one level, its points pushed into the new children. Returns the
        /// new leaves. Throws InvalidArgument (and changes nothing) if an index is not a leaf or a
        /// leaf is already at kMaxDepth.
        std::vector<NodeIndex> subdivide(Span<const NodeIndex> leaves);
        /// Adds points to the tree: each goes into the leaf whose cell holds it, new nodes are made
        /// down to depth() where there were none. Returns the leaves that took points, by index,
        /// each once. Throws InvalidArgument (and changes nothing) for a non-finite point or one
        /// outside the domain.
        std::vector<NodeIndex> insert(const PointCloud &cloud);
        /// The same for points held elsewhere (a reused buffer: a scan update's hits), the input
        /// indices following on in the span's order.
        std::vector<NodeIndex> insert(Span<const Point3> points);
        /// The same with a guess of each point's leaf (leafHints[i] for points[i], kNone when
        /// unknown), such as a scan update has from testing its hits against the map: a right
        /// guess saves the descent from the root, a wrong one (no leaf, or another cell) costs a
        /// check and then the descent. InvalidArgument (changing nothing) unless there is one
        /// hint per point.
        std::vector<NodeIndex> insert(Span<const Point3> points, Span<const NodeIndex> leafHints);
        /// Removes every point of the leaves whose SplitBoundary intersects `box` for which
        /// remove(point, slot) is true (slot: the point's index into point() before the call).
        /// Leaves and ancestors left without points go, and the last nodes move into their places
        /// (the root stays at 0): a NodeIndex held from before is stale after a call that removed
        /// a node (nodeCount() tells). The counts and NodeBoundary boxes of the leaves concerned
        /// and their ancestors are recomputed. Returns the number of points removed.
        std::size_t removePointsIf(const Box &box, const std::function<bool(const Vector &, std::size_t)> &remove);
        /// The same over the given leaves. Throws InvalidArgument (changing nothing) if an index
        /// is not a leaf.
        std::size_t removePointsIf(Span<const NodeIndex> leaves, const std::function<bool(const Vector &, std::size_t)> &remove);
        /// Nodes in nodes(): changes when a removal takes nodes away or an insertion adds some.
        std::size_t nodeCount() const { return nodes_.size(); }

    private:
        using Key = std::uint64_t;

        template <typename T>
        using LargeArray = std::vector<T, detail::HugePageAllocator<T>>;

        /// The most spare slots a leaf keeps (Node::spare's range).
        static constexpr std::uint32_t kMaxSpare = std::numeric_limits<std::uint16_t>::max();

        /// A node of one level during construction: its prefix (the top D * depth bits of its
        /// keys), its range [first, first + count) of points (leaves) or of nodes in the level
        /// below (others), the points below it, its parent's position in the level above, and the
        /// tight box of its points.
        struct LevelNode
        {
            Key prefix;
            std::uint32_t first, count, points, parent;
            Box box;
        };

        /// The constructors' body over any indexable source of Point3 (a cloud or rows).
        template <typename Source>
        void build(const Source &in, const TreeResolution &resolution, const std::optional<Box> &domain, int threads);
        /// The construction's steps after the checks of the cloud: origin_, size_ and the depths
        /// from the resolution and the domain (or the points' bounds); then the nodes from the
        /// sorted leaves, level by level.
        void chooseRootCell(const TreeResolution &resolution, const std::optional<Box> &domain, const Box &bounds, std::size_t n);
        void buildNodes(LargeArray<LevelNode> leaves);
        Key keyOf(const Vector &p) const;
        /// Whether a descent by p's key can start: the tree has a root and p is a finite point of
        /// the domain.
        bool descendsTo(const Vector &p) const { return !nodes_.empty() && p.allFinite() && domain().contains(p); }
        int childDigit(Key key, int parentDepth) const;
        NodeIndex newNode(NodeIndex parent, int depth, Key key);
        /// Fills points_ and inputIndex_ in leaf order and lists the leaves (with their boxes);
        /// Prefix holds D * depth_ bits.
        template <typename Prefix, typename Source>
        void sortIntoLeaves(const Source &in, tree_detail::ChunkRunner &runner, LargeArray<LevelNode> &leaves);
        /// The leaf whose cell holds the key, made (with the missing branch down to depth_)
        /// where there is none.
        NodeIndex growLeafFor(Key key);
        /// Whether the node is a leaf whose cell holds the key.
        bool isLeafOf(NodeIndex index, Key key) const;
        void compact();
        /// compact() once the slots are over twice the points.
        void compactIfSparse();
        /// Drops the dead nodes (emptied leaves and their emptied ancestors, already unlinked from
        /// their parents), moving the last nodes into their places.
        void dropNodes(std::vector<NodeIndex> dead);

        Vector origin_ = Vector::Zero();
        double size_ = 1;
        double keyScale_ = 0;  ///< 2^kMaxDepth / size_
        int depth_ = 0;
        int maxDepth_ = 0;
        /// Nodes at each depth: keeps maxDepth_ exact when a removal drops the deepest nodes.
        std::array<std::uint32_t, kMaxDepth + 1> nodesAtDepth_{};
        LargeArray<Node> nodes_;  // huge-page backed: a deep tree's nodes take tens of MiB
        std::size_t leafCount_ = 0;
        // Slots: points and their input indices, grouped by leaf (a point's key is recomputed
        // from it when needed, cheaper than storing 8 bytes per point). Slots left by leaves that
        // moved on insertion are garbage until the next compaction; a leaf's spare slots follow
        // its points.
        LargeArray<Vector> points_;
        LargeArray<std::uint32_t> inputIndex_;
        std::size_t livePoints_ = 0;
        std::uint32_t nextInputIndex_ = 0;
    };

    extern template class AdaptiveTree<2>;
    extern template class AdaptiveTree<3>;
}  // namespace aoctomap
