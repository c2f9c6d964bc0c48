#include "mapping_rules.h"

#include "aoctomap/grid/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace aoctomap::grid_detail
{
    namespace
    {
        template <int D>
        using Vector = typename AdaptiveTree<D>::Vector;
        template <int D>
        using NodeIndex = typename AdaptiveTree<D>::NodeIndex;

        /// The cells of one depth a node's points fall in, clamped into the node's own cells (points
        /// on a node's far face belong to it).
        template <int D>
        class CellsAtDepth
        {
        public:
            CellsAtDepth(const AdaptiveTree<D> &tree, const typename AdaptiveTree<D>::Node &node, int depth)
              : origin_(tree.origin())
              , s_(tree.cellSize(depth))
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
                    cell[axis] =
                        static_cast<int>(std::clamp(std::floor((p[axis] - origin_[axis]) / s_), first_[axis], last_[axis]));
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
        void sortUnique(std::vector<RuleCell<D>> &cells, std::size_t from)
        {
            std::sort(cells.begin() + static_cast<std::ptrdiff_t>(from), cells.end());
            cells.erase(std::unique(cells.begin() + static_cast<std::ptrdiff_t>(from), cells.end()), cells.end());
        }

        /// Sorts entries by key(entry) and merges each run of equal keys into one entry
        /// (merge(into, from)), so every key is left once.
        template <typename Entry, typename Key, typename Merge>
        void sortAndMerge(std::vector<Entry> &entries, Key &&key, Merge &&merge)
        {
            std::sort(entries.begin(), entries.end(), [&](const Entry &a, const Entry &b) { return key(a) < key(b); });
            std::size_t kept = 0;
            for (std::size_t i = 0; i < entries.size(); ++i)
                if (kept > 0 && key(entries[kept - 1]) == key(entries[i]))
                    merge(entries[kept - 1], entries[i]);
                else
                    entries[kept++] = entries[i];
            entries.resize(kept);
        }

        /// Levels below a mark's cell at which its points are boxed for the inflation: boxes of
        /// at most a quarter cell keep the grown region within about half a cell of the points'
        /// own, and each mark cell has at most 4^D of them (fewer than its leaves, when the tree is
        /// built finer than the grid).
        constexpr int kBoxLevels = 2;

        /// The boxes a marked node's points grow by: the NodeBoundaries of its descendants
        /// kBoxLevels below `depth` (the mark's), or of its leaves above that.
        template <int D>
        void appendBoxes(const AdaptiveTree<D> &tree, NodeIndex<D> node, int depth, std::vector<RuleBox<D>> *grown)
        {
            const auto push = [&](NodeIndex<D> n) {
                grown->push_back(tree.node(n).nodeBoundary);
            };
            forEachNodeAt<D>(tree, node, depth + kBoxLevels, push, push);
        }

        /// Whether p lies outside the central box of half-width `safe` around `centre` (a negative
        /// width: every point does), and the quadrant of the cell holding p.
        template <int D>
        std::pair<int, bool> quadrantOf(const Vector<D> &p, const Vector<D> &centre, double safe)
        {
            int q = 0;
            for (int axis = 0; axis < D; ++axis)
                q |= (p[axis] >= centre[axis] ? 1 : 0) << axis;
            return {q, (p - centre).cwiseAbs().maxCoeff() > safe};
        }

        /// The half-width of the central box whose points block nothing: ratio h, and less where
        /// the inflation reaches a face from inside it.
        double safeHalfWidth(double ratio, double h, double inflation)
        {
            return std::min(ratio * h, h - inflation);
        }

        /// The adaptive rule from a node's points, grouped by the cells of `depth` they fall in.
        template <int D>
        void adaptiveFromPoints(const AdaptiveTree<D> &tree, NodeIndex<D> index, int depth, double ratio, double inflation,
                                std::vector<RuleCell<D>> &out, std::vector<RuleBox<D>> *grown)
        {
            constexpr int kChildren = AdaptiveTree<D>::kChildren;
            const double s = tree.cellSize(depth), h = s / 2;
            const double safe = safeHalfWidth(ratio, h, inflation);
            const auto &node = tree.node(index);
            if (node.depth == depth && node.isLeaf())
            {
                // A leaf of that very depth (the common case): one cell, no list of cells needed.
                const Vector<D> centre = tree.splitBoundary(index).center();
                unsigned quadrants = 0, unsafe = 0;
                std::array<RuleBox<D>, kChildren> boxes;
                for (const Vector<D> &p : tree.leafPoints(index))
                {
                    const auto [q, outside] = quadrantOf<D>(p, centre, safe);
                    quadrants |= 1u << q;
                    unsafe |= (outside ? 1u : 0u) << q;
                    boxes[static_cast<std::size_t>(q)].extend(p);
                }
                RuleCell<D> cell;
                for (int axis = 0; axis < D; ++axis)
                    cell[axis] = static_cast<int>(node.cell[axis]);
                for (int q = 0; q < kChildren; ++q)
                    if (unsafe >> q & 1u)
                    {
                        out.push_back(cornerOf<D>(cell, q));
                        if (grown && inflation > 0)
                            grown->push_back(boxes[static_cast<std::size_t>(q)]);
                    }
                markDiagonalPairs<D>(cell, quadrants, out);
                return;
            }
            // A node cut virtually below its depth: its points grouped by (cell, quadrant).
            struct Hold
            {
                std::uint64_t cell;
                int quadrant;
                bool unsafe;
                RuleBox<D> box;
            };
            const CellsAtDepth<D> cellOf(tree, node, depth);
            std::vector<Hold> holds;
            forEachPointBelow(tree, index, [&](const Vector<D> &p) {
                const RuleCell<D> cell = cellOf(p);
                Vector<D> centre;
                for (int axis = 0; axis < D; ++axis)
                    centre[axis] = tree.origin()[axis] + (cell[axis] + 0.5) * s;
                const auto [q, outside] = quadrantOf<D>(p, centre, safe);
                // Points come grouped by leaf, so repeats are mostly consecutive: merge those here.
                const std::uint64_t key = packCell<D>(cell);
                if (holds.empty() || holds.back().cell != key || holds.back().quadrant != q)
                    holds.push_back({key, q, false, RuleBox<D>(p)});
                holds.back().unsafe = holds.back().unsafe || outside;
                holds.back().box.extend(p);
            });
            sortAndMerge(
                holds, [](const Hold &hold) { return std::make_pair(hold.cell, hold.quadrant); },
                [](Hold &into, const Hold &other) {
                    into.unsafe = into.unsafe || other.unsafe;
                    into.box.extend(other.box);
                });
            for (std::size_t i = 0; i < holds.size();)
            {
                const RuleCell<D> cell = unpackCell<D>(holds[i].cell);
                unsigned quadrants = 0;
                std::size_t j = i;
                for (; j < holds.size() && holds[j].cell == holds[i].cell; ++j)
                {
                    quadrants |= 1u << holds[j].quadrant;
                    if (!holds[j].unsafe)
                        continue;
                    out.push_back(cornerOf<D>(cell, holds[j].quadrant));
                    if (grown && inflation > 0)
                        grown->push_back(holds[j].box);
                }
                markDiagonalPairs<D>(cell, quadrants, out);
                i = j;
            }
        }

        /// The adaptive rule for an inner node at `depth`, answered by its children without a look
        /// at the points: a quadrant holds points iff its child exists, and holds an unsafe point
        /// iff the child's NodeBoundary leaves the central box (each face of that box is some
        /// point's coordinate); such a point's staggered cell is the quadrant's corner, and the
        /// child's NodeBoundary is the box of the quadrant's points.
        template <int D>
        void adaptiveFromChildren(const AdaptiveTree<D> &tree, NodeIndex<D> index, double ratio, double inflation,
                                  std::vector<RuleCell<D>> &out, std::vector<RuleBox<D>> *grown)
        {
            const auto &node = tree.node(index);
            const Vector<D> centre = tree.splitBoundary(index).center();
            const double safe = safeHalfWidth(ratio, tree.cellSize(node.depth) / 2, inflation);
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
                const RuleBox<D> &box = tree.node(child).nodeBoundary;
                if ((box.min() - centre).cwiseAbs().maxCoeff() > safe || (box.max() - centre).cwiseAbs().maxCoeff() > safe)
                {
                    out.push_back(cornerOf<D>(cell, q));
                    if (grown && inflation > 0)
                        appendBoxes<D>(tree, child, node.depth, grown);
                }
            }
            markDiagonalPairs<D>(cell, quadrants, out);
        }
    }  // namespace

    template <int D>
    void adaptiveRuleMarks(const AdaptiveTree<D> &tree, NodeIndex<D> index, int depth, double ratio, double inflation,
                           std::vector<RuleCell<D>> &out, std::vector<RuleBox<D>> *grown)
    {
        const std::size_t from = out.size();
        const auto fromPoints = [&](NodeIndex<D> node) {
            adaptiveFromPoints<D>(tree, node, depth, ratio, inflation, out, grown);
        };
        forEachNodeAt<D>(
            tree, index, depth,
            [&](NodeIndex<D> node) {
                if (!tree.node(node).isLeaf() && tree.node(node).depth == depth)
                    adaptiveFromChildren<D>(tree, node, ratio, inflation, out, grown);
                else
                    fromPoints(node);
            },
            fromPoints);
        sortUnique<D>(out, from);
    }

    template <int D>
    void fixedRuleMarks(const AdaptiveTree<D> &tree, NodeIndex<D> index, int depth, double inflation,
                        std::vector<RuleCell<D>> &out, std::vector<RuleBox<D>> *grown)
    {
        const std::size_t from = out.size();
        const auto fromPoints = [&](NodeIndex<D> node) {
            // The points grouped by the cell they fall in, with each cell's box.
            const CellsAtDepth<D> cellOf(tree, tree.node(node), depth);
            std::vector<std::pair<std::uint64_t, RuleBox<D>>> holds;
            forEachPointBelow(tree, node, [&](const Vector<D> &p) {
                const std::uint64_t key = packCell<D>(cellOf(p));
                if (holds.empty() || holds.back().first != key)
                    holds.emplace_back(key, RuleBox<D>(p));
                holds.back().second.extend(p);
            });
            sortAndMerge(
                holds, [](const auto &hold) { return hold.first; },
                [](auto &into, const auto &other) { into.second.extend(other.second); });
            for (const auto &[key, box] : holds)
            {
                out.push_back(unpackCell<D>(key));
                if (grown && inflation > 0)
                    grown->push_back(box);
            }
        };
        forEachNodeAt<D>(
            tree, index, depth,
            [&](NodeIndex<D> node) {
                const auto &n = tree.node(node);
                if (n.depth != depth)
                    return fromPoints(node);
                // A node of that depth is exactly one cell, holding points, boxed by its leaves.
                RuleCell<D> cell;
                for (int axis = 0; axis < D; ++axis)
                    cell[axis] = static_cast<int>(n.cell[axis]);
                out.push_back(cell);
                if (grown && inflation > 0)
                    appendBoxes<D>(tree, node, depth, grown);
            },
            fromPoints);
        sortUnique<D>(out, from);
    }

    template void adaptiveRuleMarks<2>(const AdaptiveTree<2> &, AdaptiveTree<2>::NodeIndex, int, double, double,
                                       std::vector<RuleCell<2>> &, std::vector<RuleBox<2>> *);
    template void adaptiveRuleMarks<3>(const AdaptiveTree<3> &, AdaptiveTree<3>::NodeIndex, int, double, double,
                                       std::vector<RuleCell<3>> &, std::vector<RuleBox<3>> *);
    template void fixedRuleMarks<2>(const AdaptiveTree<2> &, AdaptiveTree<2>::NodeIndex, int, double, std::vector<RuleCell<2>> &,
                                    std::vector<RuleBox<2>> *);
    template void fixedRuleMarks<3>(const AdaptiveTree<3> &, AdaptiveTree<3>::NodeIndex, int, double, std::vector<RuleCell<3>> &,
                                    std::vector<RuleBox<3>> *);
}  // namespace aoctomap::grid_detail
