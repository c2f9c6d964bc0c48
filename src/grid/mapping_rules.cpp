#include "mapping_rules.h"

#include "aoctomap/grid/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace aoctomap::detail
{
    namespace
    {
        template <int D>
        using Vector = typename AdaptiveTree<D>::Vector;
        template <int D>
        using NodeIndex = typename AdaptiveTree<D>::NodeIndex;

        /// The cells of the tree's root cell at `depth`, one more on each side (the staggered grid
        /// reaches half a cell beyond): inflated marks are clipped to it, as no planning grid
        /// reaches past the root cell, so a radius far larger than the map costs no more than the map.
        template <int D>
        struct TreeCells
        {
            RuleCell<D> lo, hi;

            explicit TreeCells(int depth)
            {
                const auto last = static_cast<int>(std::min<std::int64_t>(std::int64_t{1} << depth, INT32_MAX - 1));
                lo.fill(-1);
                hi.fill(last);
            }
        };

        /// Visits the nodes below `node` (itself included) that sit at `depth`, and the leaves above
        /// `depth` on the way there, with an explicit stack.
        template <int D, typename AtDepth, typename LeafAbove>
        void forEachNodeAt(const AdaptiveTree<D> &tree, NodeIndex<D> node, int depth, AtDepth &&atDepth, LeafAbove &&leafAbove)
        {
            if (tree.node(node).depth >= depth)
            {
                atDepth(node);  // the common case, without a stack
                return;
            }
            std::vector<NodeIndex<D>> stack{node};
            while (!stack.empty())
            {
                const NodeIndex<D> current = stack.back();
                stack.pop_back();
                const auto &n = tree.node(current);
                if (n.depth >= depth)
                    atDepth(current);
                else if (n.isLeaf())
                    leafAbove(current);
                else
                    for (const auto child : n.children)
                        if (child != AdaptiveTree<D>::kNone)
                            stack.push_back(child);
            }
        }

        /// The cells of one depth a node's points fall in, clamped into the node's own cells (points
        /// on a node's far face belong to it).
        template <int D>
        class CellsAtDepth
        {
        public:
            CellsAtDepth(const AdaptiveTree<D> &tree, const typename AdaptiveTree<D>::Node &node, int depth)
              : origin_(tree.origin()), s_(tree.cellSize(depth))
            {
                const double cellsPerNode = std::ldexp(1.0, depth - node.depth);
                for (int axis = 0; axis < D; ++axis)
                {
                    first_[axis] = static_cast<double>(node.cell[axis]) * cellsPerNode;
                    last_[axis] = first_[axis] + cellsPerNode - 1;
                }
            }

            RuleCell<D> operator()(const Vector<D> &p) const
            {
                RuleCell<D> cell;
                for (int axis = 0; axis < D; ++axis)
                    cell[axis] = static_cast<int>(std::clamp(std::floor((p[axis] - origin_[axis]) / s_), first_[axis], last_[axis]));
                return cell;
            }

        private:
            Vector<D> origin_;
            double s_;
            std::array<double, D> first_, last_;
        };

        template <int D>
        std::uint64_t packCell(const RuleCell<D> &cell)
        {
            constexpr int bits = D == 2 ? 32 : 21;
            std::uint64_t key = 0;
            for (int axis = D - 1; axis >= 0; --axis)
                key = (key << bits) | static_cast<std::uint32_t>(cell[axis]);
            return key;
        }

        template <int D>
        RuleCell<D> unpackCell(std::uint64_t key)
        {
            constexpr int bits = D == 2 ? 32 : 21;
            RuleCell<D> cell;
            for (int axis = 0; axis < D; ++axis, key >>= bits)
                cell[axis] = static_cast<int>(key & ((std::uint64_t{1} << bits) - 1));
            return cell;
        }

        template <int D>
        RuleCell<D> cornerOf(RuleCell<D> cell, int q)
        {
            for (int axis = 0; axis < D; ++axis)
                cell[axis] += (q >> axis) & 1;
            return cell;
        }

        /// Both corners of every diagonal pair of quadrants that both hold points: an obstacle
        /// spanning the cell's centre separates the other corners.
        template <int D>
        void markDiagonalPairs(const RuleCell<D> &cell, unsigned quadrants, std::vector<RuleCell<D>> &out)
        {
            constexpr int kChildren = 1 << D;
            for (int q = 0; q < kChildren; ++q)
                if ((quadrants >> q & 1u) && (quadrants >> (q ^ (kChildren - 1)) & 1u))
                    out.push_back(cornerOf<D>(cell, q));
        }

        template <int D>
        void pushUnlessLast(std::vector<RuleCell<D>> &cells, const RuleCell<D> &cell)
        {
            if (cells.empty() || cells.back() != cell)
                cells.push_back(cell);
        }

        template <int D>
        void sortUnique(std::vector<RuleCell<D>> &cells, std::size_t from)
        {
            std::sort(cells.begin() + static_cast<std::ptrdiff_t>(from), cells.end());
            cells.erase(std::unique(cells.begin() + static_cast<std::ptrdiff_t>(from), cells.end()), cells.end());
        }

        /// The adaptive rule from a node's points, grouped by the cells of `depth` they fall in.
        template <int D>
        void adaptiveFromPoints(const AdaptiveTree<D> &tree, NodeIndex<D> index, int depth, double ratio, double inflation,
                                std::vector<RuleCell<D>> &out)
        {
            const double s = tree.cellSize(depth), h = s / 2;
            const double safeHalfWidth = ratio * h;
            // At or past this distance from the centre a point is within the inflation of a face.
            const double faceLimit = h - inflation;
            // The staggered grid: cell c is centred on corner c, so its corner lies half a cell lower.
            const Vector<D> staggeredOrigin = tree.origin() - Vector<D>::Constant(h);
            const TreeCells<D> clip(depth);
            const auto &node = tree.node(index);
            if (node.depth == depth && node.isLeaf() && inflation == 0)
            {
                // A leaf of that very depth, uninflated (the common case): one cell, whose unsafe
                // points mark their quadrants' corners; no list of cells needed.
                const Vector<D> centre = tree.splitBoundary(index).center();
                unsigned quadrants = 0, unsafe = 0;
                for (const Vector<D> &p : tree.leafPoints(index))
                {
                    int q = 0;
                    for (int axis = 0; axis < D; ++axis)
                        q |= (p[axis] >= centre[axis] ? 1 : 0) << axis;
                    quadrants |= 1u << q;
                    if ((p - centre).cwiseAbs().maxCoeff() > safeHalfWidth)
                        unsafe |= 1u << q;
                }
                RuleCell<D> cell;
                for (int axis = 0; axis < D; ++axis)
                    cell[axis] = static_cast<int>(node.cell[axis]);
                for (int q = 0; q < AdaptiveTree<D>::kChildren; ++q)
                    if (unsafe >> q & 1u)
                        out.push_back(cornerOf<D>(cell, q));
                markDiagonalPairs<D>(cell, quadrants, out);
                return;
            }
            const CellsAtDepth<D> cellOf(tree, node, depth);
            // (cell of `depth`, quadrant holding a point) per point, merged per cell below.
            std::vector<std::pair<std::uint64_t, std::uint8_t>> holds;
            holds.reserve(node.count);
            forEachPointBelow(tree, index, [&](const Vector<D> &p) {
                const RuleCell<D> cell = cellOf(p);
                int q = 0;
                double offCentre = 0;
                for (int axis = 0; axis < D; ++axis)
                {
                    const double centre = tree.origin()[axis] + (cell[axis] + 0.5) * s;
                    q |= (p[axis] >= centre ? 1 : 0) << axis;
                    offCentre = std::max(offCentre, std::abs(p[axis] - centre));
                }
                // Points come grouped by leaf, so repeats are mostly consecutive: drop those here.
                const std::uint64_t key = packCell<D>(cell);
                if (!holds.empty() && holds.back().first == key)
                    holds.back().second |= static_cast<std::uint8_t>(1u << q);
                else
                    holds.emplace_back(key, static_cast<std::uint8_t>(1u << q));
                if (offCentre > safeHalfWidth || offCentre >= faceLimit)
                    OccupancyGrid<D>::forEachCellWithin(staggeredOrigin, s, p, inflation, clip.lo, clip.hi,
                                                        [&](const RuleCell<D> &c) { pushUnlessLast<D>(out, c); });
            });
            std::sort(holds.begin(), holds.end());
            for (std::size_t i = 0; i < holds.size();)
            {
                unsigned quadrants = 0;
                std::size_t j = i;
                for (; j < holds.size() && holds[j].first == holds[i].first; ++j)
                    quadrants |= holds[j].second;
                markDiagonalPairs<D>(unpackCell<D>(holds[i].first), quadrants, out);
                i = j;
            }
        }

        /// The adaptive rule for an inner node at `depth`, answered by its children without a look
        /// at the points: a quadrant holds points iff its child exists, and holds an unsafe point
        /// iff the child's NodeBoundary leaves the central box (each face of that box is some
        /// point's coordinate); such a point's staggered cell is the quadrant's corner.
        template <int D>
        void adaptiveFromChildren(const AdaptiveTree<D> &tree, NodeIndex<D> index, double ratio, std::vector<RuleCell<D>> &out)
        {
            const auto &node = tree.node(index);
            const Vector<D> centre = tree.splitBoundary(index).center();
            const double safeHalfWidth = ratio * tree.cellSize(node.depth) / 2;
            const Eigen::AlignedBox<double, D> central(Vector<D>(centre.array() - safeHalfWidth),
                                                       Vector<D>(centre.array() + safeHalfWidth));
            RuleCell<D> cell;
            for (int axis = 0; axis < D; ++axis)
                cell[axis] = static_cast<int>(node.cell[axis]);
            unsigned quadrants = 0;
            for (int q = 0; q < AdaptiveTree<D>::kChildren; ++q)
            {
                const auto child = node.children[q];
                if (child == AdaptiveTree<D>::kNone)
                    continue;
                quadrants |= 1u << q;
                if (!central.contains(tree.node(child).nodeBoundary))
                    out.push_back(cornerOf<D>(cell, q));
            }
            markDiagonalPairs<D>(cell, quadrants, out);
        }
    }  // namespace

    template <int D>
    void adaptiveRuleMarks(const AdaptiveTree<D> &tree, NodeIndex<D> index, int depth, double ratio, double inflation,
                           std::vector<RuleCell<D>> &out)
    {
        const std::size_t from = out.size();
        const auto fromPoints = [&](NodeIndex<D> node) { adaptiveFromPoints<D>(tree, node, depth, ratio, inflation, out); };
        forEachNodeAt<D>(
            tree, index, depth,
            [&](NodeIndex<D> node) {
                // Inflated marks depend on where each unsafe point lies: those need the points.
                if (inflation == 0 && !tree.node(node).isLeaf() && tree.node(node).depth == depth)
                    adaptiveFromChildren<D>(tree, node, ratio, out);
                else
                    fromPoints(node);
            },
            fromPoints);
        sortUnique<D>(out, from);
    }

    template <int D>
    void fixedRuleMarks(const AdaptiveTree<D> &tree, NodeIndex<D> index, int depth, double inflation,
                        std::vector<RuleCell<D>> &out)
    {
        const std::size_t from = out.size();
        const double s = tree.cellSize(depth);
        const TreeCells<D> clip(depth);
        const auto fromPoints = [&](NodeIndex<D> node) {
            const CellsAtDepth<D> cellOf(tree, tree.node(node), depth);
            forEachPointBelow(tree, node, [&](const Vector<D> &p) {
                if (inflation == 0)
                    pushUnlessLast<D>(out, cellOf(p));
                else
                    OccupancyGrid<D>::forEachCellWithin(tree.origin(), s, p, inflation, clip.lo, clip.hi,
                                                        [&](const RuleCell<D> &c) { pushUnlessLast<D>(out, c); });
            });
        };
        forEachNodeAt<D>(
            tree, index, depth,
            [&](NodeIndex<D> node) {
                const auto &n = tree.node(node);
                if (inflation == 0 && n.depth == depth)
                {
                    // A node of that depth is exactly one cell, holding points.
                    RuleCell<D> cell;
                    for (int axis = 0; axis < D; ++axis)
                        cell[axis] = static_cast<int>(n.cell[axis]);
                    out.push_back(cell);
                }
                else
                    fromPoints(node);
            },
            fromPoints);
        sortUnique<D>(out, from);
    }

    template void adaptiveRuleMarks<2>(const AdaptiveTree<2> &, AdaptiveTree<2>::NodeIndex, int, double, double,
                                       std::vector<RuleCell<2>> &);
    template void adaptiveRuleMarks<3>(const AdaptiveTree<3> &, AdaptiveTree<3>::NodeIndex, int, double, double,
                                       std::vector<RuleCell<3>> &);
    template void fixedRuleMarks<2>(const AdaptiveTree<2> &, AdaptiveTree<2>::NodeIndex, int, double,
                                    std::vector<RuleCell<2>> &);
    template void fixedRuleMarks<3>(const AdaptiveTree<3> &, AdaptiveTree<3>::NodeIndex, int, double,
                                    std::vector<RuleCell<3>> &);
}  // namespace aoctomap::detail
