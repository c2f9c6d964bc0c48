#pragma once
// PartitionedGrid<D>: the grid a planner searches under the paper's dynamic partition.
//
// The grid is drawn from mapping units: the tree's nodes at the base depth (and leaves above it).
// Each unit is mapped at a depth of its own, at first the base depth: the points below it mark
// cells of that depth's grid by the fixed or the adaptive rule (grid_mapping.h,
// adaptive_mapping.h). refine() maps chosen units one level deeper. The grid is always at the
// finest depth present; a cell marked at a coarser depth stands for all the finer cells it covers:
// - fixed (tree-aligned cells): coarse cell c covers the fine cells m c .. m c + m - 1 per axis;
// - adaptive (staggered cells centred on tree corners): coarse cell c covers the fine cells whose
//   centres lie in its closed box, m c - m/2 .. m c + m/2 (neighbouring boxes share their
//   boundary cells),
// with m = 2^(grid depth - unit depth).
//
// Refinement is virtual: a unit "mapped at depth d" has its points grouped by the cells of depth d
// they fall in, whether or not the tree has nodes there; the tree itself is not changed, so one
// const tree can serve many planners and queries. So the tree can be built as deep as its queries
// want (leaves at the MCR keep segment checks cheap) while the grid starts coarse. Marks are kept
// per unit: a refinement recomputes only the refined units, then redraws the grid from the marks.
//
// A tree that changes (online updates) keeps its grid current through update(), which maps again
// only the units in the changed cells.
//
// The grid covers `region`, which may reach past the tree's domain (space no scan has seen is
// free): it holds exactly the cells whose centres lie in the region, so a path through cell
// centres stays inside it.

#include "aoctomap/grid/occupancy_grid.h"
#include "aoctomap/point_cloud.h"
#include "aoctomap/span.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aoctomap
{
    enum class GridMapping
    {
        Fixed,
        Adaptive
    };

    /// "fixed" or "adaptive".
    const char *gridMappingName(GridMapping mapping);

    struct PartitionedGridOptions
    {
        GridMapping mapping = GridMapping::Adaptive;
        /// Depth of the base grid; -1: the tree's build depth. Shallower than the leaves, the units
        /// are inner nodes; deeper, every leaf is cut virtually.
        int depth = -1;
        /// Adaptive rule: half-width of the central safe box as a fraction of the half edge, [0, 1).
        double ratio = 0.5;
        /// How far obstacles grow (the robot radius), >= 0; unset: 0 for a grid of its own, the
        /// robot radius in a planner's options (GridPlannerOptions::grid). The points grow as
        /// boxes: a cell is marked when it lies within the inflation of the box of some points
        /// below one of the unit's marks (fixed rule: a cell holding points; adaptive rule: a
        /// quadrant holding an unsafe point). The boxes are the NodeBoundaries of the tree's nodes
        /// two levels below the mark's cell (a quarter of its edge), or of its leaves where those
        /// are coarser; a leaf that the mapped depth cuts is boxed per piece. So every cell within
        /// the inflation of a point is marked, and a few more (within about half a cell of the disc
        /// a point would mark), at one row interval per row a grown box spans instead of a disc of
        /// cells per point.
        std::optional<double> inflation;
        /// The cell budget: no grid of more cells is made (a bit each, and a planner's search
        /// records). A base grid over it is refused (InvalidArgument naming the size); refinement
        /// stops at the deepest level within it. The default, 2^24, is 2 MB of bits: 4096^2 cells
        /// in 2D, 256^3 in 3D.
        std::size_t maxCells = std::size_t{1} << 24;
    };

    /// The grid a planner searches under the paper's dynamic partition.
    template <int D>
    class PartitionedGrid
    {
    public:
        using Tree = AdaptiveTree<D>;
        using NodeIndex = typename Tree::NodeIndex;
        using Cell = typename OccupancyGrid<D>::Cell;
        using Vector = typename Tree::Vector;
        using Box = typename Tree::Box;

        /// Maps every unit at the base depth. Throws InvalidArgument for options out of range, a
        /// base depth beyond what the grid can hold, or a region that holds no cell centre. The
        /// tree must outlive the grid and change only as update() is told.
        PartitionedGrid(const Tree &tree, const Box &region, const PartitionedGridOptions &options = {});

        const Tree &tree() const { return *tree_; }
        const Box &region() const { return region_; }
        /// The options it was made with, the inflation resolved (set).
        const PartitionedGridOptions &options() const { return options_; }
        const OccupancyGrid<D> &grid() const { return grid_; }
        int baseDepth() const { return baseDepth_; }
        /// Depth of grid(): the finest depth a unit is mapped at.
        int depth() const { return depth_; }
        /// The unit a node belongs to: its ancestor at the base depth, or itself if it is a leaf
        /// above it; kNone for an inner node above the base depth or an index out of range.
        NodeIndex unitOf(NodeIndex node) const;
        /// The depth the unit of a node is mapped at; -1 when unitOf() is kNone.
        int mappedDepth(NodeIndex node) const;
        /// Units mapped deeper than the base depth.
        std::size_t refinedUnitCount() const;
        /// Cells of the grid of a depth over the region (0: none; may exceed any budget).
        double cellsAt(int depth) const;
        /// The same for any tree, region and mapping, before a grid is made (to choose a depth).
        static double cellsOver(const Tree &tree, const Box &region, GridMapping mapping, int depth);
        /// The deepest depth (>= the base) whose grid over the region fits the cell budget.
        int deepestDepthInBudget() const;

        /// Units with a mark covering an occupied cell of `cells`, a grid of grid()'s shape.
        std::vector<NodeIndex> unitsMarking(const OccupancyGrid<D> &cells) const;

        /// Maps the unit of each given node (any node at or below the base depth, or a leaf) one
        /// level deeper than it is mapped now, each unit once, skipping units already at maxDepth
        /// (at most Tree::kMaxDepth), and redraws grid(). Returns how many units were refined.
        /// Throws InvalidArgument (changing nothing) if a node has no unit.
        std::size_t refine(Span<const NodeIndex> nodes, int maxDepth);

        /// Keeps the grid cells within r of p (r = 0: the cell holding p) occupied from now on, at
        /// every depth: a planner's learned obstacle, e.g.\ the points a path through cell centres
        /// came too close to.
        void block(const Vector &p, double r);

        /// Keeps grid() current after the tree (the same object, or one it was moved into) changed
        /// in `changedCells`: the SplitBoundary of every leaf that lost or gained points since the
        /// last update, or since the grid was made (ScanUpdateResult::changedCells). Only the units
        /// in those cells are mapped again: each cell of the grid counts the units whose marks or
        /// grown boxes cover it, so a unit's old marks come off without redrawing its neighbours.
        /// The grid is then the one a new PartitionedGrid over the tree would draw. The first
        /// update counts every unit (more than a new grid costs, and 4 bytes a cell); each one
        /// after costs what the changed units draw. Copies do not carry the counts: a copy's first update
        /// counts again. InvalidArgument (changing nothing) for a grid with refined units or
        /// blocks: update the base grid and refine a copy, as GridPlanner does. After an update the
        /// first unitOf(), mappedDepth() or unitsMarking() lists the units again: until then the
        /// grid's const use is not for several threads at once.
        void update(const Tree &tree, Span<const Box3> changedCells);

    private:
        // update()'s state, defined where it is used.
        struct UnitKey;     // a unit by its cell
        struct Cover;       // the cells one unit covers
        struct Scratch;     // one thread's marks and boxes
        struct LiveCounts;  // the per-cell counts and per-unit covers
        /// Owns the counts; a copy starts without them.
        struct LiveHolder
        {
            std::unique_ptr<LiveCounts> counts;
            LiveHolder();
            LiveHolder(const LiveHolder &);
            LiveHolder(LiveHolder &&) noexcept;
            LiveHolder &operator=(const LiveHolder &);
            LiveHolder &operator=(LiveHolder &&) noexcept;
            ~LiveHolder();
        };

        struct UnitMarks
        {
            NodeIndex node;
            int depth;
            std::uint32_t begin, end;  ///< range of marks_
            bool away;                 ///< too far from the region to draw a cell: never mapped
        };

        /// Maps the unit at a depth (its marks appended to marks_), and with `grown` appends its
        /// grown boxes.
        void mapUnit(UnitMarks &unit, int depth, std::vector<Box> *grown);
        /// The unit's rule at its depth: appends its marks, and with `grown` its grown boxes
        /// (nothing for a unit away from the region).
        void applyRule(const UnitMarks &unit, std::vector<Cell> &marks, std::vector<Box> *grown) const;
        /// Index into units_ of the unit a node belongs to, or -1.
        std::int64_t unitSlot(NodeIndex node) const;
        /// units_ listed from the tree (unmapped), each marked away or not.
        void listUnits() const;
        /// After an update(): units_ and their marks made again from the tree, on first need.
        void ensureUnits() const;
        /// Whether a unit's cell lies too far from the region to draw a cell.
        bool isAway(NodeIndex node) const;
        /// update()'s first call: every unit counted from the tree, the grid drawn from the counts.
        void countAll();
        /// The units of these cells mapped again from the tree (on the threads) and their covers'
        /// changes applied to the counts and the grid, one unit after another.
        void redrawUnits(const std::vector<UnitKey> &keys);
        /// Maps a unit into the scratch marks and boxes; returns their hash.
        std::uint64_t sourceOf(NodeIndex node, Scratch &scratch) const;
        /// The cells a unit covers, over its window, from the marks and boxes sourceOf() made.
        void coverOf(NodeIndex node, const Scratch &scratch, Cover &cover) const;
        /// The counts (and the bits of cells whose count leaves or reaches 0) moved from one cover
        /// of a window to another (null: nothing).
        void applyCoverChange(const Cover &cover, const std::uint64_t *before, const std::uint64_t *after);
        /// grid_ empty at depth_, after the budget check.
        void allocateGrid();
        void drawMarks(const UnitMarks &unit);
        /// grid_ drawn again from every unit's marks, grown boxes and blocks.
        void rebuild();
        /// The window of the depth's grid over the region: its dims, origin and first full-domain
        /// index; returns its cells (0 when the region holds no cell centre).
        static double windowOver(const Tree &tree, const Box &region, GridMapping mapping, int depth, Cell &dims, Vector &origin,
                                 std::array<std::int64_t, D> &first);
        std::string budgetMessage(int depth) const;
        /// The inclusive range of grid() cells a mark of the given depth covers.
        void coveredCells(const Cell &mark, int markDepth, Cell &lo, Cell &hi) const;

        const Tree *tree_;
        Box region_;
        PartitionedGridOptions options_;
        int baseDepth_ = 0, depth_ = 0;
        // The units and their marks; after an update() they are listed again on first need
        // (refinement, unitOf, ...), so they are mutable.
        mutable std::vector<UnitMarks> units_;  ///< in node order
        mutable std::vector<Cell> marks_;
        mutable std::size_t liveMarks_ = 0;
        mutable bool unitsStale_ = false;
        LiveHolder live_;
        std::size_t refinedUnits_ = 0;  ///< units mapped deeper than baseDepth_: planners read it after every query
        std::vector<std::pair<Vector, double>> blocked_;
        OccupancyGrid<D> grid_;
        std::array<std::int64_t, D> windowLo_{};  ///< full-domain index of grid() cell 0
    };

    extern template class PartitionedGrid<2>;
    extern template class PartitionedGrid<3>;
}  // namespace aoctomap
