#pragma once
// JpsPlanner: the planning pipeline of GridPlanner (grid from the tree, JPS, dynamic partition on
// failure, shortcutting, the exact check against the points) as an ompl::base::Planner, for
// RealVectorStateSpace of dimension D and the position of SE2 (D = 2) / SE3 (D = 3) states.
//
// - The map region is the space's position bounds (past the tree's box too: space no scan has
//   seen is free); start and goal come from the problem definition (a GoalState, or a sample
//   of a GoalSampleableRegion).
// - The termination condition is polled during the search and between partition rounds.
// - Outcomes: EXACT_SOLUTION (a PathGeometric through the waypoints; SE2/SE3 waypoints keep the
//   start's orientation, the last is the goal state), INVALID_START, INVALID_GOAL, TIMEOUT,
//   UNRECOGNIZED_GOAL_TYPE, and ABORT with a message for "no path at the resolution limit", an
//   unsupported state space, settings that do not fit the map (the cell budget), or a path that
//   the SpaceInformation's own checkers reject. No exception leaves solve().
// - Every solve() answers on its own: the start states are the problem definition's (each tried
//   in turn), not only those not yet seen, so repeated calls without clear() agree.
// - A reported path passes the tree's exact check with the radius and, through si,
//   isValid() at every waypoint and checkMotion() on every segment: with a validity checker
//   that is not a TreeValidityChecker (one that also forbids a zone, say) a path through the
//   forbidden states is refused with ABORT, never returned.
// - Parameters (declareParam): mapping ("fixed" | "adaptive"), base_depth and max_refinements (-1,
//   the defaults: chosen from the robot radius and the map by defaultGridDepths(), grid_planner.h:
//   base cells of at most r / 2, refined down to r / 4), robot_radius (-1: the
//   TreeValidityChecker's), inflation (-1: the radius less half a base cell), shortcut, corridor (the polish
//   corridor in base cells; 0: off, the paper's method; default 2 in 2D, 0 in 3D, where the fine
//   grid's cost grows with the volume around the path and the shortcut and tightening against
//   the points already shorten it), any_angle, max_cells (the cell budget), heuristic_weight
//   (SearchOptions::heuristicWeight: 1 keeps every search optimal on its grid, w > 1 trades up to
//   that factor of the grid path's cost for speed; default 1 in 2D, 1.1 in 3D,
//   defaultHeuristicWeight() in grid_planner.h), detour_tolerance (0.02: before
//   the search, a path through one waypoint at most 2% longer than the straight segment, so at
//   most 2% longer than the shortest path, is the answer; 0: every blocked query is searched).
// - Benchmark columns: expanded, refinements, cells, grid_length.

#include "aoctomap/ompl/state_position.h"
#include "aoctomap/planning/grid_planner.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aoctomap::ompl_bridge
{
    /// The planning pipeline of GridPlanner as an ompl::base::Planner, for RealVectorStateSpace of
    /// dimension D and the position of SE2 (D = 2) / SE3 (D = 3) states.
    template <int D>
    class JpsPlanner : public ::ompl::base::Planner
    {
    public:
        JpsPlanner(const ::ompl::base::SpaceInformationPtr &si, std::shared_ptr<const AdaptiveTree<D>> tree);
        ~JpsPlanner() override;

        using ::ompl::base::Planner::solve;  // solve(seconds) too, on a JpsPlanner itself
        ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(::ompl::base::PlannerData &data) const override;

        void setMapping(const std::string &mapping);  ///< "fixed" or "adaptive"; throws otherwise
        std::string getMapping() const;
        /// -1 (the default: chosen from the robot radius and the map, defaultGridDepths() in
        /// grid_planner.h) or 0..30; throws ompl::Exception otherwise.
        void setBaseDepth(int depth);
        int getBaseDepth() const { return baseDepth_; }
        /// -1 (the default: down to cells of a quarter of the radius, defaultGridDepths()) or 0..12
        /// levels; throws ompl::Exception otherwise.
        void setMaxRefinements(int levels);
        int getMaxRefinements() const { return maxRefinements_; }
        /// -1 (the TreeValidityChecker's) or a finite radius >= 0; throws ompl::Exception otherwise.
        void setRobotRadius(double radius);
        double getRobotRadius() const { return robotRadius_; }
        /// How far the grid grows obstacles; -1: GridPlanner's default, the robot radius less half a
        /// base cell (defaultInflation in grid_planner.h). 0 is the paper's mapping (cells
        /// from the points alone; the exact check catches steps that come too close). -1 or a
        /// finite value >= 0; throws ompl::Exception otherwise.
        void setInflation(double inflation);
        double getInflation() const { return inflation_; }
        void setShortcut(bool shortcut);
        bool getShortcut() const { return options_.shortcut; }
        /// Half-width of the polishing corridor in base cells (GridPlannerOptions::corridorCells);
        /// 0 turns polishing off, infinity polishes on the whole fine grid (so does any width at
        /// least the region's diagonal, e.g. "1e9" through setParam, whose parser refuses "inf").
        /// Throws ompl::Exception for a negative or NaN value.
        void setCorridor(double cells);
        double getCorridor() const { return options_.corridorCells; }
        /// Polish also along the any-angle route (GridPlannerOptions::anyAngleRoute).
        void setAnyAngle(bool anyAngle);
        bool getAnyAngle() const { return options_.anyAngleRoute; }
        /// The cell budget of every grid (PartitionedGridOptions::maxCells), 1 .. 1e12; throws
        /// ompl::Exception otherwise. A base grid over it makes setup() throw and solve() return ABORT.
        void setMaxCells(double cells);
        double getMaxCells() const { return static_cast<double>(options_.grid.maxCells); }
        /// The searches' heuristic weight (GridPlannerOptions::heuristicWeight), finite and >= 1;
        /// throws ompl::Exception otherwise.
        void setHeuristicWeight(double weight);
        double getHeuristicWeight() const { return options_.heuristicWeight; }
        /// A path through one waypoint within this fraction of the straight line's length is the
        /// answer before any search (GridPlannerOptions::detourTolerance; default 0.02, 0 turns it
        /// off); finite and >= 0, else ompl::Exception.
        void setDetourTolerance(double tolerance);
        double getDetourTolerance() const { return options_.detourTolerance; }

    private:
        /// A setter's body: stores value in member if valid, else throws ompl::Exception naming
        /// the parameter, the value and what is expected; a stored change drops the grids.
        template <typename T, typename V>
        void assignChecked(T &member, V value, bool valid, const char *name, const char *expected)
        {
            if (!valid)
                throw ::ompl::Exception(std::string("JpsPlanner: ") + name + " must be " + expected + ", not " +
                                        std::to_string(value));
            member = static_cast<T>(value);
            planner_.reset();
        }
        /// The GridPlanner for the current parameters (its base grid is built here, once). Throws
        /// aoctomap::Error when the parameters do not fit the map (e.g. the cell budget).
        void buildGridPlanner();
        /// The radius paths keep from the points: robot_radius, or the TreeValidityChecker's.
        double effectiveRadius() const;
        /// solve() without its exception guard.
        ::ompl::base::PlannerStatus solveOnce(const ::ompl::base::PlannerTerminationCondition &ptc);
        /// Whether every waypoint and segment of the path passes the SpaceInformation's validity
        /// checker and motion validator (the tree's, or any other); why not in `why`.
        bool passesSpaceInformation(const ::ompl::geometric::PathGeometric &path, std::string &why) const;

        std::shared_ptr<const AdaptiveTree<D>> tree_;
        GridPlannerOptions options_;
        int baseDepth_ = -1, maxRefinements_ = -1;
        double robotRadius_ = -1;
        double inflation_ = -1;
        std::unique_ptr<GridPlanner<D>> planner_;
        std::optional<PlanResult<D>> last_;
        /// Copies of the last solution's states: the planner data's vertices, owned here until clear()
        /// (the solution path itself may be simplified in place, freeing its states).
        std::vector<::ompl::base::State *> waypoints_;
        void freeWaypoints();
    };

    extern template class JpsPlanner<2>;
    extern template class JpsPlanner<3>;
}  // namespace aoctomap::ompl_bridge
