#pragma once
// GridPlanner<D>: the paper's planning method end to end, on a const AdaptiveTree.
//
//   tree -> grid (fixed or adaptive mapping, PartitionedGrid) -> JPS -> on failure: dynamic
//   partition and plan again -> world path through cell centres -> optional shortcutting ->
//   check against the raw points with the robot radius.
//
// - A straight segment from start to goal that clears every point by the radius is the answer,
//   before any search; then, with GridPlannerOptions::detourTolerance, a path through one
//   waypoint within that tolerance of the straight segment's length.
// - Start and goal are points, not cells: each connects to the nearest free cell of its own cell
//   and the 3^D - 1 around it whose centre it sees (a straight segment clear of the points by the
//   radius). A start or goal outside the region or within the radius of a point is invalid.
// - Dynamic partition (docs/design.md section 4): when JPS finds no path, the cells reachable from the
//   start's and from the goal's connections are flooded, and the leaves whose marks block a cell
//   bordering either flood are mapped one level deeper (PartitionedGrid::refine); without a
//   connection, the leaves around that endpoint. Rounds repeat until a path is
//   found, no blocking leaf can go deeper (maxRefinements levels below the base, and cells no
//   smaller than minCellSize), or the time limit or stop callback ends the query. With the
//   adaptive mapping, the last resort before "no path" is the fixed rule at the finest level: the
//   adaptive rule's staggered marks can close a neck there that aligned cells leave open.
// - A path through cell centres can fail its check where the grid is optimistic: the adaptive
//   grid on a diagonal step across a cell's centre, or any grid inflated by less than the radius.
//   The leaves near the failing step are then refined, or, at the limit, the cells within the
//   radius of the points it came too close to are blocked (the grid inflated where it failed), and
//   the query goes on: a path that fails the check is never reported.
// - Polishing (GridPlannerOptions::corridorCells): a second JPS on a fine grid restricted to a
//   corridor around the found path (optionally another around the route an any-angle search
//   takes on the same grid), or on the whole fine grid; the shortest checked path wins, so it
//   never makes a path worse.
// - Each query starts from the base grid; refinements are not kept between queries.
// Not thread-safe (one JPS workspace per planner); several planners may share one tree.

#include "aoctomap/grid/partitioned_grid.h"
#include "aoctomap/planning/path_check.h"
#include "aoctomap/search/jps.h"

#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace aoctomap
{
    template <int D>
    class AnyAngleSearch;

    enum class PlanStatus
    {
        Exact,
        NoPath,
        InvalidStart,
        InvalidGoal,
        Timeout
    };

    /// "exact", "no_path", "invalid_start", "invalid_goal", "timeout".
    const char *planStatusName(PlanStatus status);

    /// Why p cannot be a start or goal ("is not finite", "at (x, y) lies outside the map region
    /// [...]", "lies within the robot radius r of a point"), or empty when it can. Needs the tree
    /// only: callers can answer a bad query before building any grid.
    template <int D>
    std::string endpointProblem(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region,
                                const Eigen::Matrix<double, D, 1> &p, double r);

    struct GridPlannerOptions
    {
        /// The base grid: mapping rule, depth (-1: the tree's depth, cells of the leaf size; a
        /// tree built deeper than the grid, leaves at the MCR, keeps the segment checks cheap and
        /// gives the partition its levels), ratio, inflation and the cell budget of every grid the
        /// planner makes (refinement and the polish grid stop at the deepest level within it).
        /// Unset, the inflation is defaultInflation(radius, base cell edge): r - s / 2. Any value
        /// >= 0 is allowed: the paper maps cells by the points alone (0); steps that come too
        /// close are caught by the check and handled like other failed steps.
        PartitionedGridOptions grid;
        /// Robot radius r: paths keep more than r from every point.
        double radius = 0;
        /// Levels below the base depth a leaf may be refined to; 0 turns the partition off.
        int maxRefinements = 3;
        /// The MCR: no refinement makes cells smaller than this (0: no such limit).
        double minCellSize = 0;
        /// Seconds per query, partition included.
        double timeLimit = std::numeric_limits<double>::infinity();
        bool shortcut = true;
        /// Polishing (with shortcut on): once a path is found, JPS runs again on a grid of the
        /// finest partition level inflated by the radius (built once, with the base grid), free
        /// only within this many base cells of the path or of the straight line from start to
        /// goal, and the shorter of the two checked paths is kept. The coarse grid fixes the
        /// route; the fine corridor lets it hug the corners and take the narrow gaps near it. 0
        /// turns it off (the paper's method as published). A corridor at least as wide as the
        /// region (infinity, or from OMPL's string parameters any large value such as 1e9) is the
        /// whole fine grid: a route the coarse grid closes can win too. That grid never changes,
        /// so in 2D its jumps are tabled when the planner is built (JumpScan::Tables, 16 bytes a
        /// fine cell).
        double corridorCells = 2;
        /// Polishing also tries the route of an any-angle search (Lazy Theta*, search/any_angle.h)
        /// on the grid the path was found on, in a corridor of its own. JPS measures routes in
        /// octile steps, which overcharge some directions by up to 8%, so where two routes differ
        /// by less it may take the one that is longer in the plane. The shorter checked path wins.
        /// Off by default: it costs a second search per query for a gain on few paths
        /// (docs/benchmarks.md); a route the coarse grid closes it cannot find.
        bool anyAngleRoute = false;
        /// The heuristic weight of every search of a query (SearchOptions::heuristicWeight): 1, the
        /// default here (JpsPlanner takes defaultHeuristicWeight(): 1.1 in 3D), finds the optimal
        /// path on each grid; w > 1 a path whose grid cost is at most w times that optimum, sooner
        /// (the shortcut and tightening then shorten it as any other).
        double heuristicWeight = 1;
        /// After the straight segment and before any grid: a path through one waypoint at most
        /// (1 + t) times as long as the segment from start to goal is the answer. No path is
        /// shorter than that segment, so such a path is within (1 + t) of the shortest one. 0 (the
        /// default here) leaves every blocked query to the grid search; JpsPlanner takes
        /// kDefaultDetourTolerance. How the waypoint is sought, and what it may cost a query it
        /// cannot answer (five segment checks at most): planning/detour.h.
        double detourTolerance = 0;
    };

    /// The detour tolerance (GridPlannerOptions::detourTolerance) JpsPlanner uses unless told
    /// otherwise: paths within 2% of the shortest, where one waypoint is enough.
    inline constexpr double kDefaultDetourTolerance = 0.02;

    /// The polish corridor (GridPlannerOptions::corridorCells) JpsPlanner and the Python planner use
    /// when the caller chooses none: 2 base cells in 2D, off in 3D. In 3D the corridor polish
    /// searches a fine grid whose cells grow with the volume around the path: on a room scan (r =
    /// 0.2 m) it took a query from 0.05 to 0.67 ms for 0.5% of length; the shortcut and the
    /// tightening against the points stay on.
    template <int D>
    constexpr double defaultCorridorCells()
    {
        return D == 2 ? 2.0 : 0.0;
    }

    /// The heuristic weight (GridPlannerOptions::heuristicWeight) JpsPlanner uses unless told
    /// otherwise: 1 in 2D (every search optimal on its grid), 1.1 in 3D. A 3D search in open space
    /// expands the many cells of equal f around the line; at 1.1, on the 109 scan and shapes
    /// queries of bench_plan_3d that needed a search, the buildings' median search went from 2.7 to
    /// 0.45 ms and their total halved, and the paths after the tightening stayed within 1.07 of
    /// RRT*'s and BIT*'s best after 1 s (1.055 at weight 1; median 1.000 either way). At 1.25 the
    /// worst was 1.14.
    template <int D>
    constexpr double defaultHeuristicWeight()
    {
        return D == 2 ? 1.0 : 1.1;
    }

    /// The inflation a base grid of cells of edge s gets when none is chosen: r - s / 2 (0 when
    /// that is negative). A fixed-rule cell within the inflation of a point is occupied, and a
    /// free cell holds a ball of radius s / 2 around its centre, so every free centre lies more
    /// than r from every point: as much growth as the centres need and no more. Inflating by the
    /// full r closed the gaps of up to s / 2 more, which sent paths around: on a desk scan (r =
    /// 0.05 m, s = r / 2) one query took 3.92 m against 3.18 m, and the search expanded 3.6x the
    /// cells. Steps between centres may still pass closer (diagonals past a corner, the adaptive
    /// rule's staggered marks); the exact check catches them (GridPlanner's repair).
    double defaultInflation(double radius, double cellSize);

    /// The base depth and refinement levels GridPlannerOptions gets when a caller chooses neither
    /// (JpsPlanner's defaults), from the robot radius r and the map (the region's grid counted
    /// as PartitionedGrid makes it with that mapping):
    /// - base cells: the tree's coarsest cell edge of at most r / 2, but no finer than the tree's
    ///   leaves; coarser while the grid over the region would exceed the cell budget. Coarser
    ///   cells close the doors of a building to the inflated grid, and a path found around them
    ///   is not refined (the partition refines only where the search fails); bench_plan_3d
    ///   measures the trade;
    /// - refinement: down to the finest cell edge of at least r / 4 (at least one level, at most
    ///   three), where the inflated grid loses little of the free space;
    /// - with r = 0: the leaves, and 3 levels.
    /// A given `base` is kept, and only the refinement is chosen.
    struct GridDepths
    {
        int base = 0;
        int refinements = 0;
    };
    template <int D>
    GridDepths defaultGridDepths(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region, GridMapping mapping,
                                 double radius, std::size_t maxCells, std::optional<int> base = std::nullopt);

    template <int D>
    struct PlanResult
    {
        using Vector = Eigen::Matrix<double, D, 1>;

        PlanStatus status = PlanStatus::NoPath;
        /// Why the query ended without a path, or empty.
        std::string message;
        /// Start, waypoints, goal (after shortcutting, if on). Empty unless Exact.
        WorldPath<D> path;
        /// The path through the cell centres JPS found (start and goal included), before shortcutting.
        WorldPath<D> gridPath;
        double length = std::numeric_limits<double>::infinity();
        double gridLength = std::numeric_limits<double>::infinity();
        /// Partition rounds (each refines leaves or blocks a cell, then plans again).
        std::size_t refinements = 0;
        /// Mapping units (PartitionedGrid) mapped deeper than the base at the end.
        std::size_t refinedUnits = 0;
        /// Cells of the grid searched last, and its cell edge.
        std::size_t cells = 0;
        double cellSize = 0;
        /// JPS expansions over all rounds.
        std::size_t expanded = 0;
        /// Whether the corridor polish found the path reported (it is kept only when shorter), and
        /// whether along the any-angle route (GridPlannerOptions::anyAngleRoute).
        bool polished = false;
        bool anyAngleRoute = false;
        /// Whether the path is the one-waypoint detour (GridPlannerOptions::detourTolerance).
        bool detour = false;
        double timeMs = 0;

        bool found() const { return status == PlanStatus::Exact; }
    };

    /// The paper's planning method end to end, on a const AdaptiveTree.
    template <int D>
    class GridPlanner
    {
    public:
        using Tree = AdaptiveTree<D>;
        using Vector = typename Tree::Vector;
        using Box = typename Tree::Box;
        using Cell = typename OccupancyGrid<D>::Cell;

        /// Builds the base grid over `region` (past the tree's domain too: unseen space is free). Throws
        /// InvalidArgument for options out of range (negative radius or refinements, ...) and for
        /// a base grid over the cell budget (options.grid.maxCells). The tree
        /// must outlive the planner and change only as updateMap() is told.
        GridPlanner(const Tree &tree, const Box &region, const GridPlannerOptions &options = {});
        ~GridPlanner();
        GridPlanner(GridPlanner &&) noexcept;
        GridPlanner &operator=(GridPlanner &&) noexcept;

        /// The tree changed in these cells (ScanUpdateResult::changedCells): the base grid is
        /// redrawn there (PartitionedGrid::update; the first call counts the whole grid once), so
        /// the next query plans on the map as it is now without building a grid. The polish grid,
        /// if any, is built again at the next query that finds a path.
        void updateMap(Span<const Box3> changedCells);

        /// One query. `stop` is polled during the search and between rounds (an OMPL termination
        /// condition plugs in here); it ends the query as Timeout, like the time limit.
        PlanResult<D> plan(const Vector &start, const Vector &goal, const std::function<bool()> &stop = {});

        const GridPlannerOptions &options() const { return options_; }
        const Tree &tree() const { return *tree_; }
        const Box &region() const { return base_.region(); }
        /// The grid every query starts from.
        const PartitionedGrid<D> &baseGrid() const { return base_; }
        /// The grid the last query ended on (its refinements included).
        const PartitionedGrid<D> &lastGrid() const;
        /// Milliseconds the base grid (and, with polishing, the fine grid) took to build; the
        /// fine grid's builds after updateMap() add to it.
        double baseGridMs() const { return baseGridMs_; }

    private:
        struct Query;  // one plan() call's state
        struct Ending
        {
            PlanStatus status;
            std::string message;
        };

        // plan()'s phases, in order.
        /// Bad endpoints, a stop before the start, or the straight segment; nullopt: search.
        std::optional<Ending> answerBeforeSearch(Query &query, const std::function<bool()> &stop) const;
        /// Search, partition and repair rounds until a path is accepted or the query ends.
        Ending searchRounds(Query &query);
        /// JPS between the endpoints' connection cells on this round's grid (another pair when
        /// the first fails); a failed search leaves the floods for partition().
        SearchResult<D> searchConnections(Query &query);
        /// Dynamic partition after a failed search; false when nothing can go deeper.
        bool partition(Query &query);
        /// Checks (and shortcuts) the path through the cell centres (start, `cells`, goal), a check
        /// per straight run; true when a step failed and the grid was refined or blocked around it.
        bool repairFailedSteps(Query &query, const std::vector<Cell> &cells, const WorldPath<D> &centres,
                               WorldPath<D> &shortened);
        /// The final check and the polish of a path whose steps all passed.
        Ending acceptPath(Query &query, const WorldPath<D> &centres, WorldPath<D> shortened);
        /// The copy of the base grid that this query refines (made when first needed).
        PartitionedGrid<D> &workingGrid(Query &query);

        /// The polish grid (fine_) and its search, built with the base grid and after updateMap().
        void buildPolishGrid();
        /// The deepest level refinement may reach: maxRefinements below the base, cells >= the MCR.
        int finestDepth() const;
        /// The corridor polish of a found path (GridPlannerOptions::corridorCells and anyAngleRoute);
        /// startCell and goalCell are where start and goal join the grid the path was found on.
        void polish(const Vector &start, const Vector &goal, const Cell &startCell, const Cell &goalCell,
                    const SearchOptions &searchOptions, PlanResult<D> &result);
        /// JPS on the fine grid within the corridor around the routes; true when that gave a
        /// checked path shorter than result's, which then takes it.
        bool polishAlong(const Vector &start, const Vector &goal, std::initializer_list<const WorldPath<D> *> routes,
                         const SearchOptions &searchOptions, PlanResult<D> &result);

        const Tree *tree_;
        GridPlannerOptions options_;
        double baseGridMs_ = 0;  // before base_: set while base_ is built
        PartitionedGrid<D> base_;
        std::unique_ptr<PartitionedGrid<D>> last_;
        std::unique_ptr<JumpPointSearch<D>> jps_;
        // Polishing: the fine grid over the region (built once), the corridor grid of the last
        // query, and a JPS workspace of their size.
        std::optional<OccupancyGrid<D>> fine_;
        bool wholeGrid_ = false;    // the corridor covers the region: polish on fine_ itself
        bool polishStale_ = false;  // the map changed since fine_ was built
        bool searchStale_ = false;  // the map changed since jps_ was prepared
        OccupancyGrid<D> corridor_;
        std::unique_ptr<JumpPointSearch<D>> polishJps_;
        std::unique_ptr<AnyAngleSearch<D>> anyAngle_;
    };

    extern template class GridPlanner<2>;
    extern template class GridPlanner<3>;
}  // namespace aoctomap
