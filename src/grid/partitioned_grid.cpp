#include "aoctomap/grid/partitioned_grid.h"

#include "aoctomap/error.h"

#include "mapping_rules.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace aoctomap
{
    const char *gridMappingName(GridMapping mapping)
    {
        return mapping == GridMapping::Fixed ? "fixed" : "adaptive";
    }

    namespace
    {
        /// Deepest grid: mark indices times 2^depth stay well inside 64 bits and cells inside int.
        constexpr int kDeepestGrid = 30;
    }  // namespace

    template <int D>
    PartitionedGrid<D>::PartitionedGrid(const Tree &tree, const Box &region, const PartitionedGridOptions &options)
      : tree_(&tree)
      , region_(region)
      , options_(options)
    {
        if (!(options.ratio >= 0 && options.ratio < 1))
            throw InvalidArgument("mapping ratio " + std::to_string(options.ratio) + " must lie in [0, 1)");
        const double inflation = options.inflation.value_or(0);
        if (!(inflation >= 0) || !std::isfinite(inflation))
            throw InvalidArgument("inflation radius " + std::to_string(inflation) + " must be finite and >= 0");
        options_.inflation = inflation;
        const int limit = std::min(Tree::kMaxDepth, kDeepestGrid);
        baseDepth_ = options.depth < 0 ? tree.depth() : options.depth;
        if (baseDepth_ > limit)
            throw InvalidArgument("grid depth " + std::to_string(baseDepth_) + " is beyond the deepest grid, " +
                                  std::to_string(limit));
        if (!region.min().allFinite() || !region.max().allFinite() || region_.isEmpty())
            throw InvalidArgument("planning region must be a finite, non-empty box");
        if (options.maxCells == 0)
            throw InvalidArgument("the cell budget (maxCells) must be > 0");
        depth_ = baseDepth_;
        // Refused before any marks are made: a base grid over the budget costs nothing.
        if (cellsAt(baseDepth_) > static_cast<double>(options.maxCells))
            throw InvalidArgument(budgetMessage(baseDepth_));
        // Units: nodes at the base depth, and leaves above it, in node order (unitSlot searches).
        // A unit whose cell lies farther from the region than its marks and their inflation
        // reach (a mark covers at most its own cell and half a cell around it, at the base depth
        // or deeper) draws nothing in the grid: it is never mapped.
        const double reach = inflation + 2 * tree.cellSize(baseDepth_);
        const Box near(Vector(region.min().array() - reach), Vector(region.max().array() + reach));
        for (std::size_t i = 0; i < tree.nodes().size(); ++i)
        {
            const auto &node = tree.nodes()[i];
            if (node.depth == baseDepth_ || (node.depth < baseDepth_ && node.isLeaf()))
            {
                const bool away = !near.intersects(tree.splitBoundary(static_cast<NodeIndex>(i)));
                units_.push_back({static_cast<NodeIndex>(i), 0, 0, 0, away});
            }
        }
        // One pass: each unit's marks and grown boxes are drawn as they are made (rebuild() makes
        // the boxes again, after a refinement).
        allocateGrid();
        std::vector<Box> boxes;
        for (UnitMarks &unit : units_)
        {
            boxes.clear();
            mapUnit(unit, baseDepth_, *options_.inflation > 0 ? &boxes : nullptr);
            drawMarks(unit);
            for (const Box &box : boxes)
                grid_.markCellsNearBox(box.min(), box.max(), *options_.inflation);
        }
    }

    template <int D>
    void PartitionedGrid<D>::mapUnit(UnitMarks &unit, int depth, std::vector<Box> *grown)
    {
        liveMarks_ -= unit.end - unit.begin;
        if (unit.depth > baseDepth_)
            --refinedUnits_;
        if (depth > baseDepth_)
            ++refinedUnits_;
        unit.depth = depth;
        unit.begin = static_cast<std::uint32_t>(marks_.size());
        applyRule(unit, marks_, grown);
        unit.end = static_cast<std::uint32_t>(marks_.size());
        liveMarks_ += unit.end - unit.begin;
    }

    template <int D>
    void PartitionedGrid<D>::applyRule(const UnitMarks &unit, std::vector<Cell> &marks, std::vector<Box> *grown) const
    {
        if (unit.away)
            return;
        if (options_.mapping == GridMapping::Adaptive)
            grid_detail::adaptiveRuleMarks<D>(*tree_, unit.node, unit.depth, options_.ratio, *options_.inflation, marks, grown);
        else
            grid_detail::fixedRuleMarks<D>(*tree_, unit.node, unit.depth, *options_.inflation, marks, grown);
    }

    template <int D>
    void PartitionedGrid<D>::coveredCells(const Cell &mark, int markDepth, Cell &lo, Cell &hi) const
    {
        const std::int64_t m = std::int64_t{1} << (depth_ - markDepth);
        for (int axis = 0; axis < D; ++axis)
        {
            const std::int64_t c = mark[axis];
            const std::int64_t first = options_.mapping == GridMapping::Adaptive ? m * c - m / 2 : m * c;
            const std::int64_t last = options_.mapping == GridMapping::Adaptive ? m * c + m / 2 : m * c + m - 1;
            lo[axis] = static_cast<int>(std::clamp<std::int64_t>(first - windowLo_[axis], -1, INT32_MAX));
            hi[axis] = static_cast<int>(std::clamp<std::int64_t>(last - windowLo_[axis], -1, INT32_MAX));
        }
    }

    template <int D>
    double PartitionedGrid<D>::windowOver(const Tree &tree, const Box &region, GridMapping mapping, int depth, Cell &dims,
                                          Vector &origin, std::array<std::int64_t, D> &first)
    {
        // The window of the depth's full-domain grid whose cell centres lie in the region. Fixed
        // cell j is centred at origin + s (j + 1/2), adaptive cell j at origin + s j.
        // The region may reach past the tree's domain (space no scan has seen): the grid then
        // extends the depth's cells beyond it, all free.
        const double s = tree.cellSize(depth);
        const double shift = mapping == GridMapping::Adaptive ? 0.0 : 0.5;
        double cells = 1;
        for (int axis = 0; axis < D; ++axis)
        {
            const double o = tree.origin()[axis];
            const double lo = std::ceil((region.min()[axis] - o) / s - shift);
            const double hi = std::floor((region.max()[axis] - o) / s - shift);
            if (lo > hi)
                return 0;
            if (hi - lo + 1 > 2e9)
                return std::numeric_limits<double>::infinity();  // over any budget: no such grid is made
            cells *= hi - lo + 1;
            first[axis] = static_cast<std::int64_t>(lo);
            dims[axis] = static_cast<int>(hi - lo + 1);
            origin[axis] = o + s * (lo + shift - 0.5);
        }
        return cells;
    }

    template <int D>
    double PartitionedGrid<D>::cellsOver(const Tree &tree, const Box &region, GridMapping mapping, int depth)
    {
        Cell dims;
        Vector origin;
        std::array<std::int64_t, D> first;
        return windowOver(tree, region, mapping, depth, dims, origin, first);
    }

    template <int D>
    double PartitionedGrid<D>::cellsAt(int depth) const
    {
        return cellsOver(*tree_, region_, options_.mapping, depth);
    }

    template <int D>
    int PartitionedGrid<D>::deepestDepthInBudget() const
    {
        int depth = baseDepth_;
        while (depth < std::min(Tree::kMaxDepth, kDeepestGrid) && cellsAt(depth + 1) <= static_cast<double>(options_.maxCells))
            ++depth;
        return depth;
    }

    template <int D>
    void PartitionedGrid<D>::allocateGrid()
    {
        Cell dims;
        Vector origin;
        const double cells = windowOver(*tree_, region_, options_.mapping, depth_, dims, origin, windowLo_);
        const double s = tree_->cellSize(depth_);
        if (cells == 0)
            throw InvalidArgument("planning region holds no cell centre at cell size " + std::to_string(s));
        if (cells > static_cast<double>(options_.maxCells))
            throw InvalidArgument(budgetMessage(depth_));
        grid_ = OccupancyGrid<D>(dims, s, origin);
    }

    template <int D>
    void PartitionedGrid<D>::drawMarks(const UnitMarks &unit)
    {
        Cell lo, hi;
        for (std::uint32_t i = unit.begin; i < unit.end; ++i)
        {
            coveredCells(marks_[i], unit.depth, lo, hi);
            grid_.fillBox(lo, hi);
        }
    }

    template <int D>
    void PartitionedGrid<D>::rebuild()
    {
        allocateGrid();
        for (const UnitMarks &unit : units_)
            drawMarks(unit);
        if (*options_.inflation > 0)
        {
            // The grown boxes are made again per unit rather than kept: a few per marked cell,
            // they would take more memory than the marks, and fresh memory is slow to touch.
            std::vector<Cell> scratchMarks;
            std::vector<Box> boxes;
            for (const UnitMarks &unit : units_)
            {
                scratchMarks.clear();
                boxes.clear();
                applyRule(unit, scratchMarks, &boxes);
                for (const Box &box : boxes)
                    grid_.markCellsNearBox(box.min(), box.max(), *options_.inflation);
            }
        }
        for (const auto &[p, r] : blocked_)
            grid_.markCellsWithin(p, r);
    }

    template <int D>
    std::string PartitionedGrid<D>::budgetMessage(int depth) const
    {
        char text[256];
        std::snprintf(text, sizeof text,
                      "the grid at depth %d (cells of %.4g m) over the region would take %.4g cells, over the budget of %zu "
                      "(maxCells); use coarser cells (a smaller depth) or a larger budget",
                      depth, tree_->cellSize(depth), cellsAt(depth), options_.maxCells);
        return text;
    }

    template <int D>
    std::int64_t PartitionedGrid<D>::unitSlot(NodeIndex node) const
    {
        if (node < 0 || static_cast<std::size_t>(node) >= tree_->nodes().size())
            return -1;
        while (node != Tree::kNone && tree_->node(node).depth > baseDepth_)
            node = tree_->node(node).parent;
        const auto it = std::lower_bound(units_.begin(), units_.end(), node,
                                         [](const UnitMarks &unit, NodeIndex n) { return unit.node < n; });
        return it != units_.end() && it->node == node ? it - units_.begin() : -1;
    }

    template <int D>
    typename PartitionedGrid<D>::NodeIndex PartitionedGrid<D>::unitOf(NodeIndex node) const
    {
        const std::int64_t slot = unitSlot(node);
        return slot < 0 ? Tree::kNone : units_[static_cast<std::size_t>(slot)].node;
    }

    template <int D>
    int PartitionedGrid<D>::mappedDepth(NodeIndex node) const
    {
        const std::int64_t slot = unitSlot(node);
        return slot < 0 ? -1 : units_[static_cast<std::size_t>(slot)].depth;
    }

    template <int D>
    std::size_t PartitionedGrid<D>::refinedUnitCount() const
    {
        return refinedUnits_;
    }

    template <int D>
    std::vector<typename PartitionedGrid<D>::NodeIndex> PartitionedGrid<D>::unitsMarking(const OccupancyGrid<D> &cells) const
    {
        if (cells.dims() != grid_.dims())
            throw InvalidArgument("unitsMarking needs a grid of the partitioned grid's shape");
        std::vector<NodeIndex> found;
        Cell lo, hi;
        for (const UnitMarks &unit : units_)
            for (std::uint32_t i = unit.begin; i < unit.end; ++i)
            {
                coveredCells(marks_[i], unit.depth, lo, hi);
                if (cells.anyOccupiedIn(lo, hi))
                {
                    found.push_back(unit.node);
                    break;
                }
            }
        return found;
    }

    template <int D>
    std::size_t PartitionedGrid<D>::refine(Span<const NodeIndex> nodes, int maxDepth)
    {
        std::vector<std::int64_t> slots;
        slots.reserve(nodes.size());
        for (const NodeIndex node : nodes)
        {
            const std::int64_t slot = unitSlot(node);
            if (slot < 0)
                throw InvalidArgument("refine: node " + std::to_string(node) + " is not at or below the grid's base depth " +
                                      std::to_string(baseDepth_));
            slots.push_back(slot);
        }
        std::sort(slots.begin(), slots.end());
        slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
        maxDepth = std::min({maxDepth, Tree::kMaxDepth, kDeepestGrid, deepestDepthInBudget()});
        std::size_t refined = 0;
        for (const std::int64_t slot : slots)
        {
            UnitMarks &unit = units_[static_cast<std::size_t>(slot)];
            if (unit.depth >= maxDepth)
                continue;
            mapUnit(unit, unit.depth + 1, nullptr);
            depth_ = std::max(depth_, unit.depth);
            ++refined;
        }
        if (refined == 0)
            return 0;
        // Marks of refined units are appended; drop the stale ones once they dominate.
        if (marks_.size() > 2 * liveMarks_ + 1024)
        {
            std::vector<Cell> compacted;
            compacted.reserve(liveMarks_);
            for (UnitMarks &unit : units_)
            {
                const auto begin = static_cast<std::uint32_t>(compacted.size());
                compacted.insert(compacted.end(), marks_.begin() + unit.begin, marks_.begin() + unit.end);
                unit.begin = begin;
                unit.end = static_cast<std::uint32_t>(compacted.size());
            }
            marks_ = std::move(compacted);
        }
        rebuild();
        return refined;
    }

    template <int D>
    void PartitionedGrid<D>::block(const Vector &p, double r)
    {
        blocked_.emplace_back(p, r);
        grid_.markCellsWithin(p, r);
    }

    template class PartitionedGrid<2>;
    template class PartitionedGrid<3>;
}  // namespace aoctomap
