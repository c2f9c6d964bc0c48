#pragma once
// JpsPlanner: the planning pipeline of GridPlanner (grid from the tree, JPS, dynamic partition on
// failure, shortcutting, the exact check against the points) as an ompl::base::Planner, for
// RealVectorStateSpace of dimension D and the position of SE2 (D = 2) / SE3 (D = 3) states.
//
// - The map region is the space's position bounds; start and goal come from the problem
//   definition (a GoalState, or a sample of a GoalSampleableRegion).
// - The termination condition is polled during the search and between partition rounds.
// - Outcomes: EXACT_SOLUTION (a PathGeometric through the waypoints; SE2/SE3 waypoints keep the
//   start's orientation, the last is the goal state), INVALID_START, INVALID_GOAL, TIMEOUT,
//   UNRECOGNIZED_GOAL_TYPE, and ABORT with a message for "no path at the resolution limit" or an
//   unsupported state space.
// - Parameters (declareParam): mapping ("fixed" | "adaptive"), base_depth (-1: the tree's depth),
//   max_refinements, robot_radius (-1: the TreeValidityChecker's), inflation (-1: the robot radius),
//   shortcut, corridor (the polish corridor in base cells; 0: off, the paper's method).
// - Benchmark columns: expanded, refinements, cells, grid_length.

#include "aoctomap/ompl/state_position.h"
#include "aoctomap/planning/grid_planner.h"

#include <ompl/base/Planner.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aoctomap::ompl_bridge
{
    template <int D>
    class JpsPlanner : public ::ompl::base::Planner
    {
    public:
        JpsPlanner(const ::ompl::base::SpaceInformationPtr &si, std::shared_ptr<const AdaptiveTree<D>> tree);
        ~JpsPlanner() override;

        ::ompl::base::PlannerStatus solve(const ::ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(::ompl::base::PlannerData &data) const override;

        void setMapping(const std::string &mapping);  ///< "fixed" or "adaptive"; throws otherwise
        std::string getMapping() const;
        void setBaseDepth(int depth) { options_.depth = depth, planner_.reset(); }
        int getBaseDepth() const { return options_.depth; }
        void setMaxRefinements(int levels) { options_.maxRefinements = levels, planner_.reset(); }
        int getMaxRefinements() const { return options_.maxRefinements; }
        void setRobotRadius(double radius) { robotRadius_ = radius, planner_.reset(); }
        double getRobotRadius() const { return robotRadius_; }
        /// How far the grid grows obstacles; -1: the robot radius. 0 is the paper's mapping (cells
        /// from the points alone; the exact check catches steps that come too close).
        void setInflation(double inflation) { inflation_ = inflation, planner_.reset(); }
        double getInflation() const { return inflation_; }
        void setShortcut(bool shortcut) { options_.shortcut = shortcut, planner_.reset(); }
        bool getShortcut() const { return options_.shortcut; }
        /// Half-width of the polishing corridor in base cells (GridPlannerOptions::corridorCells);
        /// 0 turns polishing off, infinity polishes on the whole fine grid.
        void setCorridor(double cells)
        {
            if (!(cells >= 0))
                throw ::ompl::Exception("JpsPlanner: corridor must be >= 0 (inf: the whole fine grid), not " + std::to_string(cells));
            options_.corridorCells = cells, planner_.reset();
        }
        double getCorridor() const { return options_.corridorCells; }
        /// Polish also along the any-angle route (GridPlannerOptions::anyAngleRoute).
        void setAnyAngle(bool anyAngle) { options_.anyAngleRoute = anyAngle, planner_.reset(); }
        bool getAnyAngle() const { return options_.anyAngleRoute; }

    private:
        /// The GridPlanner for the current parameters (its base grid is built here, once).
        void buildGridPlanner();

        std::shared_ptr<const AdaptiveTree<D>> tree_;
        GridPlannerOptions options_;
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
