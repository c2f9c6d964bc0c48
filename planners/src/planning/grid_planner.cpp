#include "aoctomap/planning/grid_planner.h"

#include "aoctomap/error.h"
#include "aoctomap/search/any_angle.h"

#include "corridor_grid.h"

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
        case PlanStatus::Exact: return "exact";
        case PlanStatus::NoPath: return "no_path";
        case PlanStatus::InvalidStart: return "invalid_start";
        case PlanStatus::InvalidGoal: return "invalid_goal";
        case PlanStatus::Timeout: return "timeout";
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
                box.append(separator).append(std::to_string(region.min()[a])).append(" .. ").append(std::to_string(region.max()[a]));
            }
            return where + box + "]";
        }
        if (tree.anyPointNear(p, r))
            return "lies within the robot radius " + std::to_string(r) + " of a point";
        return {};
    }

    template std::string endpointProblem<2>(const AdaptiveTree<2> &, const Eigen::AlignedBox<double, 2> &, const Eigen::Vector2d &,
                                            double);
    template std::string endpointProblem<3>(const AdaptiveTree<3> &, const Eigen::AlignedBox<double, 3> &, const Eigen::Vector3d &,
                                            double);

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
            if (!(options.timeLimit > 0))
                throw InvalidArgument("time limit " + std::to_string(options.timeLimit) + " s must be > 0");
            if (options.maxCells == 0)
                throw InvalidArgument("the cell budget (maxCells) must be > 0");
            return options;
        }

        PartitionedGridOptions gridOptions(const GridPlannerOptions &options)
        {
            return {options.mapping, options.depth, options.ratio, options.inflation.value_or(options.radius), options.maxCells};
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
    }  // namespace

    template <int D>
    GridPlanner<D>::GridPlanner(const Tree &tree, const Box &region, const GridPlannerOptions &options)
      : tree_(&tree), options_(checked(options)), base_([&] {
            const auto start = Clock::now();
            PartitionedGrid<D> grid(tree, region, gridOptions(options));
            baseGridMs_ = msSince(start);
            return grid;
        }()),
        jps_(std::make_unique<JumpPointSearch<D>>())
    {
        jps_->prepare(base_.grid());
        if (options_.shortcut && options_.corridorCells > 0)
        {
            const auto start = Clock::now();
            // At the finest level, even below the leaves: the leaves' boxes need not line up with
            // the cells, and finer cells lose less free space around them (Perlin map 19 has a neck
            // that 3/16 m cells open and the 3/8 m leaf size closes).
            fine_ = planning_detail::inflatedLeafGrid<D>(tree, base_.region(), tree.cellSize(finestDepth()), options_.radius);
            polishJps_ = std::make_unique<JumpPointSearch<D>>();
            wholeGrid_ = options_.corridorCells * base_.grid().cellSize() >= base_.region().diagonal().norm();
            if (!wholeGrid_)
            {
                corridor_ = OccupancyGrid<D>(fine_->dims(), fine_->cellSize(), fine_->origin());  // redrawn, not reallocated, per query
                // The corridor grid is redrawn before every polish search and mostly blocked.
                polishJps_->setTransposedCopy(false);
            }
            else if constexpr (D == 2)
                polishJps_->setPrecomputedJumps(true);  // the whole fine grid: static, so its jumps are tabled once
            polishJps_->prepare(*fine_);
            baseGridMs_ += msSince(start);
        }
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
        WorldPath<D> vertices{start};
        for (const Cell &cell : route.vertices)
            vertices.push_back(cells.cellCentre(cell));
        vertices.push_back(goal);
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
        const auto fromStart = planning_detail::visibleFreeCells<D>(tree, grid, start, r);
        const auto fromGoal = planning_detail::visibleFreeCells<D>(tree, grid, goal, r);
        if (fromStart.empty() || fromGoal.empty())
            return false;
        const SearchResult<D> search = polishJps_->search(grid, fromStart.front(), fromGoal.front(), searchOptions);
        result.expanded += search.expanded;
        if (!search.found())
            return false;  // also when stopped: the path found first stands
        WorldPath<D> centres{start};
        for (const Cell &cell : search.path)
            centres.push_back(grid.cellCentre(cell));
        centres.push_back(goal);
        WorldPath<D> shortened;
        if (shortcutPath(tree, centres, r, shortened))
            return false;  // a step too close to a point: the inflated grid should not give one
        WorldPath<D> path = tightenPath(tree, std::move(shortened), r, grid.cellSize());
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

    template <int D>
    PlanResult<D> GridPlanner<D>::plan(const Vector &start, const Vector &goal, const std::function<bool()> &stop)
    {
        const auto began = Clock::now();
        const double r = options_.radius;
        const Tree &tree = *tree_;
        PlanResult<D> result;
        const auto finish = [&](PlanStatus status, std::string message) {
            result.status = status;
            result.message = std::move(message);
            const PartitionedGrid<D> &grid = lastGrid();
            result.cells = grid.grid().cellCount();
            result.cellSize = grid.grid().cellSize();
            result.refinedUnits = grid.refinedUnitCount();
            result.timeMs = msSince(began);
            return result;
        };
        last_.reset();

        if (const std::string problem = endpointProblem(tree, region(), start, r); !problem.empty())
            return finish(PlanStatus::InvalidStart, "the start " + problem);
        if (const std::string problem = endpointProblem(tree, region(), goal, r); !problem.empty())
            return finish(PlanStatus::InvalidGoal, "the goal " + problem);
        if (stop && stop())
            return finish(PlanStatus::Timeout, "the stop request ended the query before it began");
        if (!tree.anyPointNearSegment(start, goal, r))
        {
            // The straight segment clears every point: no grid can give a shorter path.
            result.path = result.gridPath = {start, goal};
            result.length = result.gridLength = (goal - start).norm();
            return finish(PlanStatus::Exact, "");
        }

        const auto deadline = std::isfinite(options_.timeLimit)
                                  ? began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.timeLimit))
                                  : Clock::time_point::max();
        const auto stopNow = [&] { return Clock::now() > deadline || (stop && stop()); };
        SearchOptions searchOptions;
        searchOptions.stop = stopNow;

        const int maxDepth = finestDepth();

        // Refinement works on a copy of the base grid, made when first needed.
        const PartitionedGrid<D> *grid = &base_;
        const auto working = [&]() -> PartitionedGrid<D> & {
            if (!last_)
                last_ = std::make_unique<PartitionedGrid<D>>(base_);
            grid = last_.get();
            return *last_;
        };

        const auto connections = [&](const Vector &p) { return planning_detail::visibleFreeCells<D>(tree, grid->grid(), p, r); };
        // Leaves whose cells lie around p: refined when p connects to no cell.
        const auto leavesAround = [&](const Vector &p) {
            const double s = grid->grid().cellSize();
            return tree.leavesInBox(Box(Vector(p.array() - 1.5 * s - r), Vector(p.array() + 1.5 * s + r)));
        };

        std::vector<Cell> queue;
        bool aligned = false;  // on the fixed-rule grid of the finest level (the last resort)
        while (true)
        {
            if (stopNow())
                return finish(PlanStatus::Timeout, "the time limit or stop request ended the query");
            const OccupancyGrid<D> &cells = grid->grid();
            const std::vector<Cell> fromStart = connections(start), fromGoal = connections(goal);
            SearchResult<D> search;
            if (!fromStart.empty() && !fromGoal.empty())
            {
                search = jps_->search(cells, fromStart.front(), fromGoal.front(), searchOptions);
                result.expanded += search.expanded;
                if (search.status == SearchStatus::Stopped)
                    return finish(PlanStatus::Timeout, "the time limit or stop request ended the search");
            }
            // The floods' grids, sized only when the search failed: a found path allocates none.
            OccupancyGrid<D> reached, startFrontier, goalFrontier;
            if (!search.found())
            {
                reached = OccupancyGrid<D>(cells.dims(), cells.cellSize(), cells.origin());
                startFrontier = goalFrontier = reached;
            }
            if (!search.found() && !fromStart.empty() && !fromGoal.empty())
            {
                // Another pair of connection cells may still be joined: flood from each start
                // connection and take the first goal connection it reaches.
                for (const Cell &from : fromStart)
                {
                    if (reached.occupied(from))
                        continue;
                    flood(cells, from, reached, startFrontier, queue);
                    const auto to = std::find_if(fromGoal.begin(), fromGoal.end(), [&](const Cell &c) { return reached.occupied(c); });
                    if (to != fromGoal.end())
                    {
                        search = jps_->search(cells, from, *to, searchOptions);
                        result.expanded += search.expanded;
                        if (search.status == SearchStatus::Stopped)
                            return finish(PlanStatus::Timeout, "the time limit or stop request ended the search");
                        break;
                    }
                }
            }
            if (!search.found())
            {
                // Dynamic partition: the units that block the border of the region reached from the
                // start, and of the one reached from the goal. Units on both borders (between the two
                // regions) go first; only when none of them can go deeper are all refined.
                const auto blockingUnits = [&](const Vector &side, const std::vector<Cell> &connected, OccupancyGrid<D> &frontier) {
                    for (const Cell &from : connected)
                        flood(cells, from, reached, frontier, queue);
                    std::vector<typename Tree::NodeIndex> units = grid->unitsMarking(frontier);
                    if (connected.empty())
                        for (const auto leaf : leavesAround(side))
                            units.push_back(grid->unitOf(leaf));
                    std::sort(units.begin(), units.end());
                    units.erase(std::unique(units.begin(), units.end()), units.end());
                    return units;
                };
                const auto startUnits = blockingUnits(start, fromStart, startFrontier);
                const auto goalUnits = blockingUnits(goal, fromGoal, goalFrontier);
                std::vector<typename Tree::NodeIndex> between, all;
                std::set_intersection(startUnits.begin(), startUnits.end(), goalUnits.begin(), goalUnits.end(),
                                      std::back_inserter(between));
                std::set_union(startUnits.begin(), startUnits.end(), goalUnits.begin(), goalUnits.end(), std::back_inserter(all));
                std::erase(between, Tree::kNone);
                std::erase(all, Tree::kNone);
                PartitionedGrid<D> &refined = working();
                if (refined.refine(between, maxDepth) == 0 && refined.refine(all, maxDepth) == 0)
                {
                    // At the finest level the adaptive rule's staggered marks can still close a
                    // neck that the aligned cells of that level leave open (a mark covers half a
                    // cell beyond its own on each side). Before giving up, the fixed rule at that
                    // level, which is exact occupancy, gets its turn.
                    if (!aligned && options_.mapping == GridMapping::Adaptive && maxDepth > base_.depth())
                    {
                        aligned = true;
                        PartitionedGridOptions fixedOptions = gridOptions(options_);
                        fixedOptions.mapping = GridMapping::Fixed;
                        fixedOptions.depth = maxDepth;
                        last_ = std::make_unique<PartitionedGrid<D>>(tree, region(), fixedOptions);
                        grid = last_.get();
                        ++result.refinements;
                        continue;
                    }
                    return finish(PlanStatus::NoPath, "no path at the resolution limit (cells of " +
                                                          std::to_string(grid->grid().cellSize()) + " m)");
                }
                ++result.refinements;
                continue;
            }

            // A path through cell centres; check it against the points (and shortcut it).
            WorldPath<D> centres{start};
            for (const Cell &cell : search.path)
                centres.push_back(cells.cellCentre(cell));
            centres.push_back(goal);
            WorldPath<D> shortened;
            std::optional<std::size_t> blocked;
            if (options_.shortcut)
                blocked = shortcutPath(tree, centres, r, shortened);
            else
                for (std::size_t i = 0; i + 1 < centres.size() && !blocked; ++i)
                    if (tree.anyPointNearSegment(centres[i], centres[i + 1], r))
                        blocked = i;
            if (blocked)
            {
                // The grid was optimistic here. Every step of the path that fails: refine the leaves
                // near it; at the limit, block the cells within the radius of the points it came too
                // close to (the grid inflated where it failed), or, with a radius of 0, the cell it
                // enters. All failing steps at once, so a round is not spent per step.
                std::vector<std::size_t> failing;
                std::vector<typename Tree::NodeIndex> leaves;
                for (std::size_t i = *blocked; i + 1 < centres.size(); ++i)
                {
                    const Vector &a = centres[i], &b = centres[i + 1];
                    if (!tree.anyPointNearSegment(a, b, r))
                        continue;
                    failing.push_back(i);
                    const auto near = tree.leavesInBox(Box(Vector(a.cwiseMin(b).array() - r), Vector(a.cwiseMax(b).array() + r)));
                    leaves.insert(leaves.end(), near.begin(), near.end());
                }
                PartitionedGrid<D> &refined = working();
                if (refined.refine(leaves, maxDepth) == 0)
                    for (const std::size_t i : failing)
                    {
                        if (r == 0)
                            refined.block(i + 2 < centres.size() ? centres[i + 1] : centres[i], 0);
                        for (const std::size_t slot : tree.pointsNearSegment(centres[i], centres[i + 1], r))
                            refined.block(tree.point(slot), r);
                    }
                ++result.refinements;
                continue;
            }

            result.gridPath.assign(1, start);
            for (const Cell &cell : jps_->jumpPoints())
                result.gridPath.push_back(cells.cellCentre(cell));
            result.gridPath.push_back(goal);
            result.gridLength = pathLength(centres);
            result.path = options_.shortcut ? tightenPath(tree, std::move(shortened), r, std::min(cells.cellSize(), tree.leafSize())) : result.gridPath;
            // The check that stands behind every reported path, independent of how it was made.
            const PathCheck<D> check = checkPath(tree, result.path, r, region());
            if (!check.valid)
            {
                result.path.clear();
                return finish(PlanStatus::NoPath, "the path failed its final check: " + check.reason);
            }
            result.length = pathLength(result.path);
            if (fine_)
                polish(start, goal, fromStart.front(), fromGoal.front(), searchOptions, result);
            return finish(PlanStatus::Exact, "");
        }
    }

    template class GridPlanner<2>;
    template class GridPlanner<3>;
}  // namespace aoctomap
