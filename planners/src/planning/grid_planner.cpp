#include "aoctomap/planning/grid_planner.h"

#include "aoctomap/error.h"
#include "aoctomap/search/any_angle.h"

#include "corridor_grid.h"
#include "detour.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <string>

namespace aoctomap
{
    const char *planStatusName(PlanStatus status)
    {
        switch (status)
        {
        case PlanStatus::Exact:
            return "exact";
        case PlanStatus::NoPath:
            return "no_path";
        case PlanStatus::InvalidStart:
            return "invalid_start";
        case PlanStatus::InvalidGoal:
            return "invalid_goal";
        case PlanStatus::Timeout:
            return "timeout";
        }
        return "unknown";
    }

    template <int D>
    std::string endpointProblem(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region,
                                const Eigen::Matrix<double, D, 1> &p, double r)
    {
        if (!p.allFinite())
            return "is not finite";
        if (!region.contains(p))
        {
            std::string where = "at (", box = ") lies outside the map region [";
            for (int a = 0; a < D; ++a)
            {
                const char *separator = a ? ", " : "";
                where.append(separator).append(std::to_string(p[a]));
                box.append(separator)
                    .append(std::to_string(region.min()[a]))
                    .append(" .. ")
                    .append(std::to_string(region.max()[a]));
            }
            return where + box + "]";
        }
        if (tree.anyPointNear(p, r))
            return "lies within the robot radius " + std::to_string(r) + " of a point";
        return {};
    }

    template std::string endpointProblem<2>(const AdaptiveTree<2> &, const Eigen::AlignedBox<double, 2> &,
                                            const Eigen::Vector2d &, double);
    template std::string endpointProblem<3>(const AdaptiveTree<3> &, const Eigen::AlignedBox<double, 3> &,
                                            const Eigen::Vector3d &, double);

    double defaultInflation(double radius, double cellSize)
    {
        return std::max(0.0, radius - cellSize / 2);
    }

    template <int D>
    GridDepths defaultGridDepths(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region, GridMapping mapping,
                                 double radius, std::size_t maxCells, std::optional<int> base)
    {
        const bool sized = radius > 0;
        int depth = base.value_or(sized ? 0 : tree.depth());
        if (!base)
        {
            while (sized && depth < tree.depth() && tree.cellSize(depth) > radius / 2)
                ++depth;
            while (depth > 0 && PartitionedGrid<D>::cellsOver(tree, region, mapping, depth) > static_cast<double>(maxCells))
                --depth;
        }
        if (!sized)
            return {depth, 3};
        int finest = depth + 1;
        while (finest < AdaptiveTree<D>::kMaxDepth && tree.cellSize(finest + 1) >= radius / 4)
            ++finest;
        return {depth, std::min(finest - depth, 3)};
    }

    template GridDepths defaultGridDepths<2>(const AdaptiveTree<2> &, const Eigen::AlignedBox<double, 2> &, GridMapping, double,
                                             std::size_t, std::optional<int>);
    template GridDepths defaultGridDepths<3>(const AdaptiveTree<3> &, const Eigen::AlignedBox<double, 3> &, GridMapping, double,
                                             std::size_t, std::optional<int>);

    namespace
    {
        using Clock = std::chrono::steady_clock;

        double msSince(Clock::time_point start)
        {
            return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        }

        const GridPlannerOptions &checked(const GridPlannerOptions &options)
        {
            if (!(options.radius >= 0) || !std::isfinite(options.radius))
                throw InvalidArgument("robot radius " + std::to_string(options.radius) + " must be finite and >= 0");
            // The inflation is checked where it is used, by PartitionedGrid.
            if (options.maxRefinements < 0)
                throw InvalidArgument("max refinements " + std::to_string(options.maxRefinements) + " must be >= 0");
            if (!(options.minCellSize >= 0) || !std::isfinite(options.minCellSize))
                throw InvalidArgument("minimum cell size " + std::to_string(options.minCellSize) + " must be finite and >= 0");
            if (!(options.corridorCells >= 0))
                throw InvalidArgument("corridor half-width " + std::to_string(options.corridorCells) +
                                      " base cells must be >= 0 (infinity: the whole fine grid)");
            if (!(options.heuristicWeight >= 1) || !std::isfinite(options.heuristicWeight))
                throw InvalidArgument("heuristic weight " + std::to_string(options.heuristicWeight) + " must be finite and >= 1");
            if (!(options.detourTolerance >= 0) || !std::isfinite(options.detourTolerance))
                throw InvalidArgument("detour tolerance " + std::to_string(options.detourTolerance) + " must be finite and >= 0");
            if (!(options.timeLimit > 0))
                throw InvalidArgument("time limit " + std::to_string(options.timeLimit) + " s must be > 0");
            return options;
        }

        /// The base grid's options with the inflation resolved (defaultInflation when unset).
        template <int D>
        PartitionedGridOptions gridOptions(const AdaptiveTree<D> &tree, const GridPlannerOptions &options)
        {
            PartitionedGridOptions grid = options.grid;
            if (!grid.inflation)
            {
                const int depth = grid.depth < 0 ? tree.depth() : std::min(grid.depth, AdaptiveTree<D>::kMaxDepth);
                grid.inflation = defaultInflation(options.radius, tree.cellSize(depth));
            }
            return grid;
        }

        /// Floods the free cells face-connected to `from` (diagonal steps need their side cells free,
        /// so face steps reach the same cells) into `reached`, and collects into `frontier` the
        /// occupied cells beside them. Cells already reached are not flooded again.
        template <int D>
        void flood(const OccupancyGrid<D> &grid, const typename OccupancyGrid<D>::Cell &from, OccupancyGrid<D> &reached,
                   OccupancyGrid<D> &frontier, std::vector<typename OccupancyGrid<D>::Cell> &queue)
        {
            if (grid.occupied(from) || reached.occupied(from))
                return;
            queue.assign(1, from);
            reached.setOccupied(from);
            while (!queue.empty())
            {
                const auto cell = queue.back();
                queue.pop_back();
                for (int axis = 0; axis < D; ++axis)
                    for (const int step : {-1, 1})
                    {
                        auto next = cell;
                        next[axis] += step;
                        if (!grid.inside(next) || reached.occupied(next))
                            continue;
                        if (grid.occupied(next))
                            frontier.setOccupied(next);
                        else
                        {
                            reached.setOccupied(next);
                            queue.push_back(next);
                        }
                    }
            }
        }

        /// The vertices of [start, cells..., goal] that begin or end a straight run: start, goal, the
        /// first and last cell and the cells where the step changes. The steps of a run are
        /// collinear, so one segment check covers the run.
        template <int D>
        std::vector<std::size_t> runEnds(const std::vector<typename OccupancyGrid<D>::Cell> &cells)
        {
            std::vector<std::size_t> ends{0};
            for (std::size_t v = 1; v <= cells.size(); ++v)
            {
                const bool inner = v >= 2 && v + 1 <= cells.size();
                bool turns = !inner;
                for (int axis = 0; axis < D && !turns; ++axis)
                    turns = cells[v - 1][axis] - cells[v - 2][axis] != cells[v][axis] - cells[v - 1][axis];
                if (turns)
                    ends.push_back(v);
            }
            ends.push_back(cells.size() + 1);
            return ends;
        }

        /// Every path this planner shortcuts or tightens runs from a query's start to its goal, and
        /// is searched only once their straight segment was found blocked: shortcutPath and
        /// tightenPath are told so.
        constexpr bool kEndsBlocked = true;

        /// The shortcut of a path through cell centres, run on its straight runs' ends; the index of
        /// the first vertex of a blocked run, or nothing.
        template <int D>
        std::optional<std::size_t> shortcutRuns(const AdaptiveTree<D> &tree, const WorldPath<D> &centres,
                                                const std::vector<std::size_t> &ends, double r, WorldPath<D> &out)
        {
            WorldPath<D> corners;
            corners.reserve(ends.size());
            for (const std::size_t v : ends)
                corners.push_back(centres[v]);
            if (const auto blocked = shortcutPath(tree, corners, r, out, nullptr, kEndsBlocked))
                return ends[*blocked];
            return std::nullopt;
        }

        /// start, the centres of `cells` on `grid`, goal.
        template <int D>
        WorldPath<D> throughCells(const Eigen::Matrix<double, D, 1> &start, const OccupancyGrid<D> &grid,
                                  const std::vector<typename OccupancyGrid<D>::Cell> &cells,
                                  const Eigen::Matrix<double, D, 1> &goal)
        {
            WorldPath<D> path;
            path.reserve(cells.size() + 2);
            path.push_back(start);
            for (const auto &cell : cells)
                path.push_back(grid.cellCentre(cell));
            path.push_back(goal);
            return path;
        }
    }  // namespace

    template <int D>
    GridPlanner<D>::GridPlanner(const Tree &tree, const Box &region, const GridPlannerOptions &options)
      : tree_(&tree)
      , options_(checked(options))
      , base_([&] {
          const auto start = Clock::now();
          PartitionedGrid<D> grid(tree, region, gridOptions(tree, options));
          baseGridMs_ = msSince(start);
          return grid;
      }())
      , jps_(std::make_unique<JumpPointSearch<D>>())
    {
        jps_->prepare(base_.grid());
        if (options_.shortcut && options_.corridorCells > 0)
            buildPolishGrid();
    }

    template <int D>
    void GridPlanner<D>::buildPolishGrid()
    {
        const auto start = Clock::now();
        // At the finest level, even below the leaves: the leaves' boxes need not line up with
        // the cells, and finer cells lose less free space around them (Perlin map 19 has a neck
        // that 3/16 m cells open and the 3/8 m leaf size closes).
        fine_ = planning_detail::inflatedLeafGrid<D>(*tree_, base_.region(), tree_->cellSize(finestDepth()), options_.radius);
        polishJps_ = std::make_unique<JumpPointSearch<D>>();
        wholeGrid_ = options_.corridorCells * base_.grid().cellSize() >= base_.region().diagonal().norm();
        if (!wholeGrid_)
        {
            corridor_ =
                OccupancyGrid<D>(fine_->dims(), fine_->cellSize(), fine_->origin());  // redrawn, not reallocated, per query
            // The corridor grid is redrawn before every polish search and mostly blocked.
            polishJps_->setOptions({D == 2, JumpScan::Cells});
        }
        else if constexpr (D == 2)
            polishJps_->setOptions({true, JumpScan::Tables});  // the whole fine grid: static, so its jumps are tabled once
        polishJps_->prepare(*fine_);
        polishStale_ = false;
        baseGridMs_ += msSince(start);
    }

    template <int D>
    void GridPlanner<D>::updateMap(Span<const Box3> changedCells)
    {
        base_.update(*tree_, changedCells);
        last_.reset();
        // The search's copies of the grid and the polish grid wait for the next query: a map
        // changes every frame, a query comes on a few.
        searchStale_ = true;
        polishStale_ = fine_.has_value();
    }

    template <int D>
    int GridPlanner<D>::finestDepth() const
    {
        int depth = std::min(base_.depth() + options_.maxRefinements, base_.deepestDepthInBudget());
        while (depth > base_.depth() && tree_->cellSize(depth) < options_.minCellSize)
            --depth;
        return depth;
    }

    template <int D>
    void GridPlanner<D>::polish(const Vector &start, const Vector &goal, const Cell &startCell, const Cell &goalCell,
                                const SearchOptions &searchOptions, PlanResult<D> &result)
    {
        const WorldPath<D> found = result.path, straight{start, goal};
        polishAlong(start, goal, {&found, &straight}, searchOptions, result);
        if (!options_.anyAngleRoute || wholeGrid_)
            return;  // the whole fine grid holds every route already
        // The route in the plane: Lazy Theta* between the connection cells on the grid the path
        // was found on. Its corridor leaves out the straight line, which would let the fine search
        // wander back to the octile route.
        const OccupancyGrid<D> &cells = lastGrid().grid();
        if (!anyAngle_)
            anyAngle_ = std::make_unique<AnyAngleSearch<D>>();
        const AnyAngleResult<D> route = anyAngle_->search(cells, startCell, goalCell, searchOptions);
        result.expanded += route.expanded;
        if (!route.found())
            return;
        const WorldPath<D> vertices = throughCells(start, cells, route.vertices, goal);
        if (polishAlong(start, goal, {&vertices}, searchOptions, result))
            result.anyAngleRoute = true;
    }

    template <int D>
    bool GridPlanner<D>::polishAlong(const Vector &start, const Vector &goal, std::initializer_list<const WorldPath<D> *> routes,
                                     const SearchOptions &searchOptions, PlanResult<D> &result)
    {
        const Tree &tree = *tree_;
        const double r = options_.radius;
        if (!wholeGrid_)
            planning_detail::restrictToCorridor<D>(*fine_, routes, options_.corridorCells * base_.grid().cellSize(), corridor_);
        const OccupancyGrid<D> &grid = wholeGrid_ ? *fine_ : corridor_;
        const auto fromStart = planning_detail::visibleFreeCells<D>(tree, grid, start, r, 1);
        const auto fromGoal = planning_detail::visibleFreeCells<D>(tree, grid, goal, r, 1);
        if (fromStart.empty() || fromGoal.empty())
            return false;
        const SearchResult<D> search = polishJps_->search(grid, fromStart.front(), fromGoal.front(), searchOptions);
        result.expanded += search.expanded;
        if (!search.found())
            return false;  // also when stopped: the path found first stands
        const WorldPath<D> centres = throughCells(start, grid, search.path, goal);
        WorldPath<D> shortened;
        if (shortcutRuns(tree, centres, runEnds<D>(search.path), r, shortened))
            return false;  // a step too close to a point: the inflated grid should not give one
        WorldPath<D> path = tightenPath(tree, std::move(shortened), r, grid.cellSize(), 4, kEndsBlocked);
        const double length = pathLength(path);
        if (length >= result.length || !checkPath(tree, path, r, region()).valid)
            return false;
        result.path = std::move(path);
        result.length = length;
        result.polished = true;
        return true;
    }

    template <int D>
    GridPlanner<D>::~GridPlanner() = default;
    template <int D>
    GridPlanner<D>::GridPlanner(GridPlanner &&) noexcept = default;
    template <int D>
    GridPlanner<D> &GridPlanner<D>::operator=(GridPlanner &&) noexcept = default;

    template <int D>
    const PartitionedGrid<D> &GridPlanner<D>::lastGrid() const
    {
        return last_ ? *last_ : base_;
    }

    /// One plan() call: its endpoints, clock, the grid searched this round and the floods' memory.
    template <int D>
    struct GridPlanner<D>::Query
    {
        Vector start, goal;
        Clock::time_point began;
        std::function<bool()> stopNow;  // the time limit or the caller's stop request
        SearchOptions searchOptions;    // polls stopNow
        int maxDepth = 0;
        const PartitionedGrid<D> *grid = nullptr;
        bool aligned = false;                   // on the fixed-rule grid of the finest level (the last resort)
        std::vector<Cell> fromStart, fromGoal;  // where start and goal join this round's grid
        std::vector<Cell> queue;                // the floods' stack
        // The floods' grids, sized only when a search fails: a found path allocates none.
        OccupancyGrid<D> reached, startFrontier, goalFrontier;
        PlanResult<D> result;
    };

    template <int D>
    PlanResult<D> GridPlanner<D>::plan(const Vector &start, const Vector &goal, const std::function<bool()> &stop)
    {
        Query query;
        query.start = start;
        query.goal = goal;
        query.began = Clock::now();
        query.grid = &base_;
        if (searchStale_)
            jps_->prepare(base_.grid());
        searchStale_ = false;
        last_.reset();
        std::optional<Ending> ending = answerBeforeSearch(query, stop);
        if (!ending)
        {
            const auto deadline =
                std::isfinite(options_.timeLimit)
                    ? query.began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.timeLimit))
                    : Clock::time_point::max();
            query.stopNow = [deadline, &stop] {
                return Clock::now() > deadline || (stop && stop());
            };
            query.searchOptions.stop = query.stopNow;
            query.searchOptions.heuristicWeight = options_.heuristicWeight;
            query.maxDepth = finestDepth();
            ending = searchRounds(query);
        }
        PlanResult<D> &result = query.result;
        result.status = ending->status;
        result.message = std::move(ending->message);
        const PartitionedGrid<D> &grid = lastGrid();
        result.cells = grid.grid().cellCount();
        result.cellSize = grid.grid().cellSize();
        result.refinedUnits = grid.refinedUnitCount();
        result.timeMs = msSince(query.began);
        return std::move(result);
    }

    template <int D>
    auto GridPlanner<D>::answerBeforeSearch(Query &query, const std::function<bool()> &stop) const -> std::optional<Ending>
    {
        const Tree &tree = *tree_;
        const double r = options_.radius;
        if (const std::string problem = endpointProblem(tree, region(), query.start, r); !problem.empty())
            return Ending{PlanStatus::InvalidStart, "the start " + problem};
        if (const std::string problem = endpointProblem(tree, region(), query.goal, r); !problem.empty())
            return Ending{PlanStatus::InvalidGoal, "the goal " + problem};
        if (stop && stop())
            return Ending{PlanStatus::Timeout, "the stop request ended the query before it began"};
        PlanResult<D> &result = query.result;
        // The straight segment's check stops at its first blocking point, or, with the detour on,
        // collects the ones the detour starts from.
        const std::size_t limit = options_.detourTolerance > 0 ? planning_detail::kMaxDetourBlockers + 1 : 1;
        const std::vector<std::size_t> onLine = tree.pointsNearSegment(query.start, query.goal, r, limit);
        if (onLine.empty())
        {
            // The straight segment clears every point: no grid can give a shorter path.
            result.path = result.gridPath = {query.start, query.goal};
            result.length = result.gridLength = (query.goal - query.start).norm();
            return Ending{PlanStatus::Exact, ""};
        }
        if (options_.detourTolerance == 0)
            return std::nullopt;
        const auto waypoint =
            planning_detail::detourWaypoint<D>(tree, region(), query.start, query.goal, r, options_.detourTolerance, onLine);
        if (!waypoint)
            return std::nullopt;
        // Both segments passed the exact query (AdaptiveTree::pointsNearSegment, the one checkPath
        // asks) and all three vertices lie in the region: the path is checked, as the straight
        // one above is. Checking it again was a third of a detour's time on the desk scans.
        WorldPath<D> path{query.start, *waypoint, query.goal};
        result.path = result.gridPath = std::move(path);
        result.length = result.gridLength = pathLength(result.path);
        result.detour = true;
        return Ending{PlanStatus::Exact, ""};
    }

    template <int D>
    auto GridPlanner<D>::searchRounds(Query &query) -> Ending
    {
        while (true)
        {
            if (query.stopNow())
                return {PlanStatus::Timeout, "the time limit or stop request ended the query"};
            SearchResult<D> search = searchConnections(query);
            if (search.status == SearchStatus::Stopped)
                return {PlanStatus::Timeout, "the time limit or stop request ended the search"};
            if (!search.found())
            {
                if (!partition(query))
                    return {PlanStatus::NoPath,
                            "no path at the resolution limit (cells of " + std::to_string(query.grid->grid().cellSize()) + " m)"};
                ++query.result.refinements;
                continue;
            }
            const WorldPath<D> centres = throughCells(query.start, query.grid->grid(), search.path, query.goal);
            WorldPath<D> shortened;
            if (repairFailedSteps(query, search.path, centres, shortened))
            {
                ++query.result.refinements;
                continue;
            }
            return acceptPath(query, centres, std::move(shortened));
        }
    }

    template <int D>
    PartitionedGrid<D> &GridPlanner<D>::workingGrid(Query &query)
    {
        // Refinement works on a copy of the base grid, made when first needed.
        if (!last_)
            last_ = std::make_unique<PartitionedGrid<D>>(base_);
        query.grid = last_.get();
        return *last_;
    }

    template <int D>
    SearchResult<D> GridPlanner<D>::searchConnections(Query &query)
    {
        const OccupancyGrid<D> &cells = query.grid->grid();
        // The nearest connection of each endpoint first; all of them only when that search fails.
        const auto connect = [&](std::size_t limit) {
            query.fromStart = planning_detail::visibleFreeCells<D>(*tree_, cells, query.start, options_.radius, limit);
            query.fromGoal = planning_detail::visibleFreeCells<D>(*tree_, cells, query.goal, options_.radius, limit);
        };
        connect(1);
        // The floods' grids, fresh for a round whose search fails.
        const auto clearFloods = [&] {
            query.reached = OccupancyGrid<D>(cells.dims(), cells.cellSize(), cells.origin());
            query.startFrontier = query.goalFrontier = query.reached;
        };
        if (query.fromStart.empty() || query.fromGoal.empty())
        {
            connect(std::size_t(-1));  // partition() floods from every connection there is
            clearFloods();
            return {};
        }
        SearchResult<D> search = jps_->search(cells, query.fromStart.front(), query.fromGoal.front(), query.searchOptions);
        query.result.expanded += search.expanded;
        if (search.found() || search.status == SearchStatus::Stopped)
            return search;
        // Another pair of connection cells may still be joined: flood from each start connection
        // and take the first goal connection it reaches.
        connect(std::size_t(-1));
        clearFloods();
        for (const Cell &from : query.fromStart)
        {
            if (query.reached.occupied(from))
                continue;
            flood(cells, from, query.reached, query.startFrontier, query.queue);
            const auto to = std::find_if(query.fromGoal.begin(), query.fromGoal.end(),
                                         [&](const Cell &c) { return query.reached.occupied(c); });
            if (to != query.fromGoal.end())
            {
                search = jps_->search(cells, from, *to, query.searchOptions);
                query.result.expanded += search.expanded;
                return search;
            }
        }
        return search;
    }

    template <int D>
    bool GridPlanner<D>::partition(Query &query)
    {
        const Tree &tree = *tree_;
        const OccupancyGrid<D> &cells = query.grid->grid();  // the floods are this round's (searchConnections)
        // Dynamic partition: the units that block the border of the region reached from the start,
        // and of the one reached from the goal. Units on both borders (between the two regions) go
        // first; only when none of them can go deeper are all refined.
        const auto blockingUnits = [&](const Vector &side, const std::vector<Cell> &connected, OccupancyGrid<D> &frontier) {
            for (const Cell &from : connected)
                flood(cells, from, query.reached, frontier, query.queue);
            std::vector<typename Tree::NodeIndex> units = query.grid->unitsMarking(frontier);
            if (connected.empty())
            {
                // No connection at all: the leaves whose cells lie around the endpoint.
                const double s = cells.cellSize(), r = options_.radius;
                for (const auto leaf :
                     tree.leavesInBox(Box(Vector(side.array() - 1.5 * s - r), Vector(side.array() + 1.5 * s + r))))
                    units.push_back(query.grid->unitOf(leaf));
            }
            std::sort(units.begin(), units.end());
            units.erase(std::unique(units.begin(), units.end()), units.end());
            return units;
        };
        const auto startUnits = blockingUnits(query.start, query.fromStart, query.startFrontier);
        const auto goalUnits = blockingUnits(query.goal, query.fromGoal, query.goalFrontier);
        std::vector<typename Tree::NodeIndex> between, all;
        std::set_intersection(startUnits.begin(), startUnits.end(), goalUnits.begin(), goalUnits.end(),
                              std::back_inserter(between));
        std::set_union(startUnits.begin(), startUnits.end(), goalUnits.begin(), goalUnits.end(), std::back_inserter(all));
        std::erase(between, Tree::kNone);
        std::erase(all, Tree::kNone);
        PartitionedGrid<D> &refined = workingGrid(query);
        if (refined.refine(between, query.maxDepth) > 0 || refined.refine(all, query.maxDepth) > 0)
            return true;
        // At the finest level the adaptive rule's staggered marks can still close a neck that the
        // aligned cells of that level leave open (a mark covers half a cell beyond its own on each
        // side). Before giving up, the fixed rule at that level, which is exact occupancy, gets its
        // turn.
        if (query.aligned || options_.grid.mapping != GridMapping::Adaptive || query.maxDepth <= base_.depth())
            return false;
        query.aligned = true;
        PartitionedGridOptions fixedOptions = gridOptions(*tree_, options_);
        fixedOptions.mapping = GridMapping::Fixed;
        fixedOptions.depth = query.maxDepth;
        last_ = std::make_unique<PartitionedGrid<D>>(tree, region(), fixedOptions);
        query.grid = last_.get();
        return true;
    }

    template <int D>
    bool GridPlanner<D>::repairFailedSteps(Query &query, const std::vector<Cell> &cells, const WorldPath<D> &centres,
                                           WorldPath<D> &shortened)
    {
        const Tree &tree = *tree_;
        const double r = options_.radius;
        const std::vector<std::size_t> ends = runEnds<D>(cells);
        std::optional<std::size_t> blocked;
        if (options_.shortcut)
            blocked = shortcutRuns(tree, centres, ends, r, shortened);
        else
            for (std::size_t k = 0; k + 1 < ends.size() && !blocked; ++k)
                if (tree.anyPointNearSegment(centres[ends[k]], centres[ends[k + 1]], r))
                    blocked = ends[k];
        if (!blocked)
            return false;
        // The grid was optimistic here. Every step of the path that fails: refine the leaves near
        // it; at the limit, block the cells within the radius of the points it came too close to
        // (the grid inflated where it failed), or, with a radius of 0, the cell it enters. All
        // failing steps at once, so a round is not spent per step.
        std::vector<std::size_t> failing;
        const auto findFailing = [&](std::size_t from) {
            for (std::size_t i = from; i + 1 < centres.size(); ++i)
                if (tree.anyPointNearSegment(centres[i], centres[i + 1], r))
                    failing.push_back(i);
        };
        findFailing(*blocked);
        if (failing.empty())
        {
            // A run failed as a whole while each of its steps passes (rounding, along a point at
            // the radius from the line): the steps decide, as they would without the runs.
            blocked.reset();
            if (options_.shortcut)
                blocked = shortcutPath(tree, centres, r, shortened, nullptr, kEndsBlocked);
            if (!blocked)
                return false;
            findFailing(*blocked);
        }
        std::vector<typename Tree::NodeIndex> leaves;
        for (const std::size_t i : failing)
        {
            const Vector &a = centres[i], &b = centres[i + 1];
            const auto near = tree.leavesInBox(Box(Vector(a.cwiseMin(b).array() - r), Vector(a.cwiseMax(b).array() + r)));
            leaves.insert(leaves.end(), near.begin(), near.end());
        }
        PartitionedGrid<D> &refined = workingGrid(query);
        if (refined.refine(leaves, query.maxDepth) == 0)
            for (const std::size_t i : failing)
            {
                if (r == 0)
                    refined.block(i + 2 < centres.size() ? centres[i + 1] : centres[i], 0);
                for (const std::size_t slot : tree.pointsNearSegment(centres[i], centres[i + 1], r))
                    refined.block(tree.point(slot), r);
            }
        return true;
    }

    template <int D>
    auto GridPlanner<D>::acceptPath(Query &query, const WorldPath<D> &centres, WorldPath<D> shortened) -> Ending
    {
        const Tree &tree = *tree_;
        const double r = options_.radius;
        const OccupancyGrid<D> &cells = query.grid->grid();
        PlanResult<D> &result = query.result;
        result.gridPath = throughCells(query.start, cells, jps_->jumpPoints(), query.goal);
        result.gridLength = pathLength(centres);
        // One pass of the tightening, its corners sliding in steps of two cells: on the scans
        // (bench_plan_3d, JPS alone) the passes after the first and the steps of one cell took 8%
        // of a desk scan's median query and 4% of a building's, for at most 1.1% of length (the
        // median path's unchanged). The polish, when on, tightens its own path finer.
        const double slide = 2 * std::min(cells.cellSize(), tree.leafSize());
        result.path = options_.shortcut ? tightenPath(tree, shortened, r, slide, 1, kEndsBlocked) : result.gridPath;
        // The check that stands behind every reported path, independent of how it was made.
        PathCheck<D> check = checkPath(tree, result.path, r, region());
        if (!check.valid && options_.shortcut)
        {
            // The tightening takes the pieces of checked segments as seen without asking again;
            // should rounding ever make one fail, the shortcut path (every segment checked) stands.
            result.path = std::move(shortened);
            check = checkPath(tree, result.path, r, region());
        }
        if (!check.valid)
        {
            result.path.clear();
            return {PlanStatus::NoPath, "the path failed its final check: " + check.reason};
        }
        result.length = pathLength(result.path);
        if (polishStale_)
            buildPolishGrid();
        if (fine_)
            polish(query.start, query.goal, query.fromStart.front(), query.fromGoal.front(), query.searchOptions, result);
        return {PlanStatus::Exact, ""};
    }

    template class GridPlanner<2>;
    template class GridPlanner<3>;
}  // namespace aoctomap
