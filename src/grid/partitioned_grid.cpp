#include "aoctomap/grid/partitioned_grid.h"

#include "aoctomap/error.h"

#include "../tree/chunk_runner.h"
#include "mapping_rules.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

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
        /// An update redraws fewer units than this on the calling thread.
        constexpr std::size_t kParallelUnits = 256;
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
        listUnits();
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
    bool PartitionedGrid<D>::isAway(NodeIndex node) const
    {
        // A unit whose cell lies farther from the region than its marks and their inflation
        // reach (a mark covers at most its own cell and half a cell around it, at the base depth
        // or deeper) draws nothing in the grid: it is never mapped.
        const double reach = *options_.inflation + 2 * tree_->cellSize(baseDepth_);
        const Box near(Vector(region_.min().array() - reach), Vector(region_.max().array() + reach));
        return !near.intersects(tree_->splitBoundary(node));
    }

    template <int D>
    void PartitionedGrid<D>::listUnits() const
    {
        // Units: nodes at the base depth, and leaves above it, in node order (unitSlot searches).
        units_.clear();
        for (std::size_t i = 0; i < tree_->nodes().size(); ++i)
        {
            const auto &node = tree_->nodes()[i];
            if (node.depth == baseDepth_ || (node.depth < baseDepth_ && node.isLeaf()))
                units_.push_back({static_cast<NodeIndex>(i), baseDepth_, 0, 0, isAway(static_cast<NodeIndex>(i))});
        }
    }

    template <int D>
    void PartitionedGrid<D>::ensureUnits() const
    {
        if (!unitsStale_)
            return;
        listUnits();
        marks_.clear();
        for (UnitMarks &unit : units_)
        {
            unit.begin = static_cast<std::uint32_t>(marks_.size());
            applyRule(unit, marks_, nullptr);
            unit.end = static_cast<std::uint32_t>(marks_.size());
        }
        liveMarks_ = marks_.size();
        unitsStale_ = false;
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
        ensureUnits();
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
        ensureUnits();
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
        ensureUnits();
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

    template <int D>
    struct PartitionedGrid<D>::UnitKey
    {
        std::array<std::uint32_t, D> cell;
        int depth;
        bool operator==(const UnitKey &o) const { return depth == o.depth && cell == o.cell; }
        bool operator<(const UnitKey &o) const { return std::tie(depth, cell) < std::tie(o.depth, o.cell); }
    };

    /// The grid cells a unit covers (its marks and grown boxes together), as bits over a window
    /// of the grid around the unit's cell: an update compares a unit's old and new cover word by
    /// word, and touches the counts only where they differ (a surface seen again moves its boxes
    /// by millimetres and mostly covers the same cells).
    template <int D>
    struct PartitionedGrid<D>::Cover
    {
        Cell lo{}, size{};
        std::vector<std::uint64_t> bits;
        /// A 64-bit hash of the marks and grown boxes the cover was drawn from: a unit whose
        /// points changed inside its boxes draws the same, and is not drawn again.
        std::uint64_t source = 0;
    };

    template <int D>
    struct PartitionedGrid<D>::Scratch
    {
        std::vector<Cell> marks;
        std::vector<Box> boxes;
    };

    template <int D>
    struct PartitionedGrid<D>::LiveCounts
    {
        struct KeyHash
        {
            std::size_t operator()(const UnitKey &key) const
            {
                std::uint64_t h = static_cast<std::uint64_t>(key.depth);
                for (const std::uint32_t c : key.cell)
                    h = (h ^ c) * 0x9E3779B97F4A7C15ull;
                return static_cast<std::size_t>(h ^ (h >> 29));
            }
        };
        /// Per cell of grid_ (its linear index): the units covering it.
        std::vector<std::uint32_t> counts;
        std::unordered_map<UnitKey, Cover, KeyHash> units;
    };

    template <int D>
    PartitionedGrid<D>::LiveHolder::LiveHolder() = default;
    template <int D>
    PartitionedGrid<D>::LiveHolder::LiveHolder(const LiveHolder &)
    {
    }
    template <int D>
    PartitionedGrid<D>::LiveHolder::LiveHolder(LiveHolder &&) noexcept = default;
    template <int D>
    typename PartitionedGrid<D>::LiveHolder &PartitionedGrid<D>::LiveHolder::operator=(const LiveHolder &other)
    {
        if (this != &other)
            counts.reset();
        return *this;
    }
    template <int D>
    typename PartitionedGrid<D>::LiveHolder &PartitionedGrid<D>::LiveHolder::operator=(LiveHolder &&) noexcept = default;
    template <int D>
    PartitionedGrid<D>::LiveHolder::~LiveHolder() = default;

    template <int D>
    std::uint64_t PartitionedGrid<D>::sourceOf(NodeIndex node, Scratch &scratch) const
    {
        scratch.marks.clear();
        scratch.boxes.clear();
        applyRule({node, baseDepth_, 0, 0, isAway(node)}, scratch.marks, *options_.inflation > 0 ? &scratch.boxes : nullptr);
        std::uint64_t h = 0xcbf29ce484222325ull;
        const auto mix = [&](std::uint64_t v) {
            h = (h ^ v) * 0x100000001b3ull;
            h ^= h >> 32;
        };
        for (const Cell &mark : scratch.marks)
            for (const int c : mark)
                mix(static_cast<std::uint32_t>(c));
        mix(scratch.marks.size());
        for (const Box &box : scratch.boxes)
            for (int axis = 0; axis < D; ++axis)
            {
                std::uint64_t lo, hi;
                std::memcpy(&lo, &box.min()[axis], sizeof lo);
                std::memcpy(&hi, &box.max()[axis], sizeof hi);
                mix(lo);
                mix(hi);
            }
        return h;
    }

    template <int D>
    void PartitionedGrid<D>::coverOf(NodeIndex node, const Scratch &scratch, Cover &cover) const
    {
        // The window: the unit's cells at the base depth, and as far around as a mark (one cell)
        // or a grown box (the inflation, rounded up) reaches, plus a cell for rounding.
        const auto &n = tree_->node(node);
        const int reach = static_cast<int>(std::ceil(*options_.inflation / grid_.cellSize())) + 2;
        std::size_t cells = 1;
        for (int axis = 0; axis < D; ++axis)
        {
            const std::int64_t first = static_cast<std::int64_t>(n.cell[static_cast<std::size_t>(axis)])
                                       << (baseDepth_ - n.depth);
            cover.lo[axis] = static_cast<int>(first - windowLo_[axis]) - reach;
            cover.size[axis] = (1 << (baseDepth_ - n.depth)) + 2 * reach + 1;
            cells *= static_cast<std::size_t>(cover.size[axis]);
        }
        cover.bits.assign((cells + 63) / 64, 0);
        // Cells of one grid row x = a..b (clipped to the grid by the caller), into the window.
        const auto coverRow = [&](const Cell &row, int a, int b) {
            std::size_t at = 0;
            for (int axis = D - 1; axis >= 1; --axis)
            {
                const int local = row[axis] - cover.lo[axis];
                if (local < 0 || local >= cover.size[axis])
                    throw std::logic_error("PartitionedGrid: a unit's cover leaves its window");
                at = at * static_cast<std::size_t>(cover.size[axis]) + static_cast<std::size_t>(local);
            }
            if (a - cover.lo[0] < 0 || b - cover.lo[0] >= cover.size[0])
                throw std::logic_error("PartitionedGrid: a unit's cover leaves its window");
            at = at * static_cast<std::size_t>(cover.size[0]);
            for (std::size_t bit = at + static_cast<std::size_t>(a - cover.lo[0]);
                 bit <= at + static_cast<std::size_t>(b - cover.lo[0]); ++bit)
                cover.bits[bit >> 6] |= std::uint64_t{1} << (bit & 63);
        };
        const Cell &dims = grid_.dims();
        Cell lo, hi;
        for (const Cell &mark : scratch.marks)
        {
            coveredCells(mark, baseDepth_, lo, hi);
            bool empty = false;
            for (int axis = 0; axis < D; ++axis)
            {
                lo[axis] = std::max(lo[axis], 0);
                hi[axis] = std::min(hi[axis], dims[axis] - 1);
                empty = empty || lo[axis] > hi[axis];
            }
            if (empty)
                continue;
            Cell rowHi = hi;
            rowHi[0] = lo[0];
            OccupancyGrid<D>::forEachCellIn(lo, rowHi, [&](const Cell &row) { coverRow(row, lo[0], hi[0]); });
        }
        for (const Box &box : scratch.boxes)
            grid_.forEachRowNearBox(box.min(), box.max(), *options_.inflation, coverRow);
    }

    template <int D>
    void PartitionedGrid<D>::applyCoverChange(const Cover &cover, const std::uint64_t *before, const std::uint64_t *after)
    {
        std::vector<std::uint32_t> &counts = live_.counts->counts;
        for (std::size_t w = 0; w < cover.bits.size(); ++w)
        {
            std::uint64_t diff = (before ? before[w] : 0) ^ (after ? after[w] : 0);
            while (diff != 0)
            {
                const int bit = __builtin_ctzll(diff);
                diff &= diff - 1;
                const bool added = after && ((after[w] >> bit) & 1u);
                std::size_t local = w * 64 + static_cast<std::size_t>(bit);
                Cell cell;
                for (int axis = 0; axis < D; ++axis)
                {
                    cell[axis] = cover.lo[axis] + static_cast<int>(local % static_cast<std::size_t>(cover.size[axis]));
                    local /= static_cast<std::size_t>(cover.size[axis]);
                }
                std::uint32_t &count = counts[grid_.linearIndex(cell)];
                if (added ? count++ == 0 : --count == 0)
                    grid_.setOccupied(cell, added);
            }
        }
    }

    template <int D>
    void PartitionedGrid<D>::redrawUnits(const std::vector<UnitKey> &keys)
    {
        LiveCounts &live = *live_.counts;
        const Tree &tree = *tree_;
        // Each unit's new cover on the threads (the map of old covers is only read), then the
        // changes applied in the keys' order: the same counts and grid for any thread count.
        struct Redrawn
        {
            bool present = false, same = false;
            Cover cover;
        };
        std::vector<Redrawn> redrawn(keys.size());
        tree_detail::ChunkRunner runner(0, keys.size(), kParallelUnits, "grid update");
        std::vector<Scratch> scratch(runner.chunks());
        runner.forEachChunk(keys.size(), [&](std::size_t chunk, std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k)
            {
                const UnitKey &key = keys[k];
                // The node of that cell now, if the tree still has one there.
                Vector centre;
                for (int axis = 0; axis < D; ++axis)
                    centre[axis] = tree.origin()[axis] + (static_cast<double>(key.cell[static_cast<std::size_t>(axis)]) + 0.5) *
                                                             tree.cellSize(key.depth);
                const NodeIndex node = tree.nodeAt(centre, key.depth);
                Redrawn &out = redrawn[k];
                out.present = node != Tree::kNone;
                if (!out.present)
                    continue;
                out.cover.source = sourceOf(node, scratch[chunk]);
                const auto old = live.units.find(key);
                out.same = old != live.units.end() && old->second.source == out.cover.source;
                if (!out.same)
                    coverOf(node, scratch[chunk], out.cover);
            }
        });
        for (std::size_t k = 0; k < keys.size(); ++k)
        {
            Redrawn &unit = redrawn[k];
            if (unit.same)
                continue;
            const auto old = live.units.find(keys[k]);
            const bool had = old != live.units.end();
            if (!unit.present)
            {
                if (had)
                {
                    applyCoverChange(old->second, old->second.bits.data(), nullptr);
                    live.units.erase(old);
                }
                continue;
            }
            if (!had)
            {
                applyCoverChange(unit.cover, nullptr, unit.cover.bits.data());
                live.units.emplace(keys[k], std::move(unit.cover));
                continue;
            }
            if (old->second.bits != unit.cover.bits)
                applyCoverChange(unit.cover, old->second.bits.data(), unit.cover.bits.data());
            old->second = std::move(unit.cover);
        }
    }

    template <int D>
    void PartitionedGrid<D>::countAll()
    {
        live_.counts->units.clear();
        listUnits();
        allocateGrid();
        live_.counts->counts.assign(grid_.cellCount(), 0);
        std::vector<UnitKey> keys;
        keys.reserve(units_.size());
        for (const UnitMarks &unit : units_)
        {
            const auto &n = tree_->node(unit.node);
            keys.push_back({n.cell, n.depth});
        }
        redrawUnits(keys);
        unitsStale_ = true;  // their marks are made on first need
    }

    template <int D>
    void PartitionedGrid<D>::update(const Tree &tree, Span<const Box3> changedCells)
    {
        if (refinedUnits_ > 0 || !blocked_.empty())
            throw InvalidArgument("PartitionedGrid::update needs a grid with no refined units and no blocks (update the base "
                                  "grid, refine a copy)");
        tree_ = &tree;
        if (!live_.counts)
        {
            live_.counts = std::make_unique<LiveCounts>();
            countAll();
            return;
        }
        // The unit of each changed cell: its node at the base depth, or the cell itself if coarser.
        std::vector<UnitKey> keys;
        keys.reserve(changedCells.size());
        for (const Box3 &cell : changedCells)
        {
            if (cell.empty())
                continue;
            const auto address = tree.cellOfBox(Box(cell.min.head<D>(), cell.max.head<D>()));
            UnitKey key{address.cell, std::min(address.depth, baseDepth_)};
            for (std::uint32_t &c : key.cell)
                c >>= address.depth - key.depth;  // the ancestor at the base depth
            keys.push_back(key);
        }
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        redrawUnits(keys);
        unitsStale_ = true;
    }

    template class PartitionedGrid<2>;
    template class PartitionedGrid<3>;
}  // namespace aoctomap
