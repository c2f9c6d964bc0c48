#include "aoctomap/ompl/jps_planner.h"

#include "aoctomap/ompl/tree_checkers.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>

namespace aoctomap::ompl_bridge
{
    namespace ob = ::ompl::base;

    namespace
    {
        /// The position bounds of a supported space.
        template <int D>
        Eigen::AlignedBox<double, D> positionBounds(const ob::StateSpace *space)
        {
            const ob::RealVectorBounds &bounds =
                space->getType() == ob::STATE_SPACE_REAL_VECTOR ? space->as<ob::RealVectorStateSpace>()->getBounds()
                : space->getType() == ob::STATE_SPACE_SE2       ? space->as<ob::SE2StateSpace>()->getBounds()
                                                                : space->as<ob::SE3StateSpace>()->getBounds();
            Eigen::AlignedBox<double, D> box;
            for (int a = 0; a < D; ++a)
            {
                box.min()[a] = bounds.low[static_cast<std::size_t>(a)];
                box.max()[a] = bounds.high[static_cast<std::size_t>(a)];
            }
            return box;
        }
    }  // namespace

    template <int D>
    JpsPlanner<D>::JpsPlanner(const ob::SpaceInformationPtr &si, std::shared_ptr<const AdaptiveTree<D>> tree)
      : ob::Planner(si, "JPS")
      , tree_(std::move(tree))
    {
        if (!tree_)
            throw ::ompl::Exception("JpsPlanner: the tree is null");
        options_.corridorCells = defaultCorridorCells<D>();
        options_.detourTolerance = kDefaultDetourTolerance;
        options_.heuristicWeight = defaultHeuristicWeight<D>();
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;  // a GoalState, or a sample of the region
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.directed = true;
        declareParam<std::string>("mapping", this, &JpsPlanner::setMapping, &JpsPlanner::getMapping, "fixed,adaptive");
        declareParam<int>("base_depth", this, &JpsPlanner::setBaseDepth, &JpsPlanner::getBaseDepth, "-1:1:30");
        declareParam<int>("max_refinements", this, &JpsPlanner::setMaxRefinements, &JpsPlanner::getMaxRefinements, "-1:1:12");
        declareParam<double>("robot_radius", this, &JpsPlanner::setRobotRadius, &JpsPlanner::getRobotRadius, "-1.:0.01:10.");
        declareParam<double>("inflation", this, &JpsPlanner::setInflation, &JpsPlanner::getInflation, "-1.:0.01:10.");
        declareParam<bool>("shortcut", this, &JpsPlanner::setShortcut, &JpsPlanner::getShortcut, "0,1");
        declareParam<double>("corridor", this, &JpsPlanner::setCorridor, &JpsPlanner::getCorridor, "0.:0.5:1e9");
        declareParam<bool>("any_angle", this, &JpsPlanner::setAnyAngle, &JpsPlanner::getAnyAngle, "0,1");
        declareParam<double>("max_cells", this, &JpsPlanner::setMaxCells, &JpsPlanner::getMaxCells, "1:1e6:1e12");
        declareParam<double>("heuristic_weight", this, &JpsPlanner::setHeuristicWeight, &JpsPlanner::getHeuristicWeight,
                             "1.:0.05:10.");
        declareParam<double>("detour_tolerance", this, &JpsPlanner::setDetourTolerance, &JpsPlanner::getDetourTolerance,
                             "0.:0.01:1.");
    }

    template <int D>
    JpsPlanner<D>::~JpsPlanner()
    {
        freeWaypoints();
    }

    template <int D>
    void JpsPlanner<D>::freeWaypoints()
    {
        for (ob::State *state : waypoints_)
            si_->freeState(state);
        waypoints_.clear();
    }

    template <int D>
    void JpsPlanner<D>::setMapping(const std::string &mapping)
    {
        if (mapping != "fixed" && mapping != "adaptive")
            throw ::ompl::Exception("JpsPlanner: mapping must be 'fixed' or 'adaptive', not '" + mapping + "'");
        options_.grid.mapping = mapping == "fixed" ? GridMapping::Fixed : GridMapping::Adaptive;
        planner_.reset();
    }

    template <int D>
    std::string JpsPlanner<D>::getMapping() const
    {
        return gridMappingName(options_.grid.mapping);
    }

    template <int D>
    void JpsPlanner<D>::setBaseDepth(int depth)
    {
        assignChecked(baseDepth_, depth, depth >= -1 && depth <= 30, "base_depth", "-1 (chosen from the radius) or 0..30");
    }

    template <int D>
    void JpsPlanner<D>::setMaxRefinements(int levels)
    {
        assignChecked(maxRefinements_, levels, levels >= -1 && levels <= 12, "max_refinements",
                      "-1 (chosen from the radius) or 0..12");
    }

    template <int D>
    void JpsPlanner<D>::setRobotRadius(double radius)
    {
        assignChecked(robotRadius_, radius, radius == -1 || (radius >= 0 && std::isfinite(radius)), "robot_radius",
                      "-1 (the TreeValidityChecker's) or finite and >= 0");
    }

    template <int D>
    void JpsPlanner<D>::setInflation(double inflation)
    {
        assignChecked(inflation_, inflation, inflation == -1 || (inflation >= 0 && std::isfinite(inflation)), "inflation",
                      "-1 (the default: robot radius less half a base cell) or finite and >= 0");
    }

    template <int D>
    void JpsPlanner<D>::setShortcut(bool shortcut)
    {
        assignChecked(options_.shortcut, shortcut, true, "shortcut", "");
    }

    template <int D>
    void JpsPlanner<D>::setAnyAngle(bool anyAngle)
    {
        assignChecked(options_.anyAngleRoute, anyAngle, true, "any_angle", "");
    }

    template <int D>
    void JpsPlanner<D>::setCorridor(double cells)
    {
        assignChecked(options_.corridorCells, cells, cells >= 0, "corridor", ">= 0 (inf: the whole fine grid)");
    }

    template <int D>
    void JpsPlanner<D>::setMaxCells(double cells)
    {
        assignChecked(options_.grid.maxCells, cells, cells >= 1 && cells <= 1e12, "max_cells", "in 1 .. 1e12");
    }

    template <int D>
    void JpsPlanner<D>::setHeuristicWeight(double weight)
    {
        assignChecked(options_.heuristicWeight, weight, weight >= 1 && std::isfinite(weight), "heuristic_weight",
                      "finite and >= 1");
    }

    template <int D>
    void JpsPlanner<D>::setDetourTolerance(double tolerance)
    {
        assignChecked(options_.detourTolerance, tolerance, tolerance >= 0 && std::isfinite(tolerance), "detour_tolerance",
                      "finite and >= 0");
    }

    template <int D>
    void JpsPlanner<D>::setup()
    {
        ob::Planner::setup();
        if (robotRadius_ < 0 && dynamic_cast<const TreeValidityChecker<D> *>(si_->getStateValidityChecker().get()) == nullptr)
            OMPL_WARN("%s: the validity checker is not a TreeValidityChecker and robot_radius is unset: the grid keeps no "
                      "clearance from the points (radius 0); paths are still checked through the SpaceInformation",
                      getName().c_str());
        try
        {
            buildGridPlanner();
        }
        catch (const std::exception &e)
        {
            throw ::ompl::Exception(getName() + ": " + e.what());
        }
    }

    template <int D>
    double JpsPlanner<D>::effectiveRadius() const
    {
        if (robotRadius_ >= 0)
            return robotRadius_;
        const auto *checker = dynamic_cast<const TreeValidityChecker<D> *>(si_->getStateValidityChecker().get());
        return checker ? checker->getRobotRadius() : 0.0;
    }

    template <int D>
    void JpsPlanner<D>::buildGridPlanner()
    {
        planner_.reset();
        if (!StatePosition<D>::supports(si_->getStateSpace().get()))
        {
            OMPL_ERROR("%s: unsupported state space '%s'", getName().c_str(), si_->getStateSpace()->getName().c_str());
            return;
        }
        GridPlannerOptions options = options_;
        options.radius = effectiveRadius();
        const auto bounds = positionBounds<D>(si_->getStateSpace().get());
        const GridDepths automatic =
            defaultGridDepths<D>(*tree_, bounds, options.grid.mapping, options.radius, options.grid.maxCells,
                                 baseDepth_ >= 0 ? std::optional<int>(baseDepth_) : std::nullopt);
        options.grid.depth = automatic.base;
        options.maxRefinements = maxRefinements_ >= 0 ? maxRefinements_ : automatic.refinements;
        if (inflation_ >= 0)
            options.grid.inflation = inflation_;
        planner_ = std::make_unique<GridPlanner<D>>(*tree_, bounds, options);
    }

    template <int D>
    void JpsPlanner<D>::clear()
    {
        ob::Planner::clear();
        last_.reset();
        freeWaypoints();
    }

    template <int D>
    ob::PlannerStatus JpsPlanner<D>::solve(const ob::PlannerTerminationCondition &ptc)
    {
        try
        {
            return solveOnce(ptc);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::ABORT;
        }
    }

    template <int D>
    bool JpsPlanner<D>::passesSpaceInformation(const ::ompl::geometric::PathGeometric &path, std::string &why) const
    {
        // The tree's own checkers on this tree, with no larger radius, ask what GridPlanner's
        // final check of the path already proved (every segment, so every waypoint, clear of the
        // points by the radius), and that the states lie in the bounds. Asking the motion
        // validator again cost a segment query per step: 10% of a 2D Perlin query (median over 17
        // maps); the validity checker, a ball query per waypoint: 1% of a desk scan's.
        const auto ownTree = [&](const auto *checker) {
            return checker && checker->getTree() == tree_ && checker->getRobotRadius() <= planner_->options().radius;
        };
        const bool provenValid = ownTree(dynamic_cast<const TreeValidityChecker<D> *>(si_->getStateValidityChecker().get()));
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            if (provenValid ? !si_->satisfiesBounds(path.getState(i)) : !si_->isValid(path.getState(i)))
            {
                why = "waypoint " + std::to_string(i) + " fails the SpaceInformation's validity checker";
                return false;
            }
        if (ownTree(dynamic_cast<const TreeMotionValidator<D> *>(si_->getMotionValidator().get())))
        {
            for (std::size_t i = 1; i < path.getStateCount(); ++i)
                if (!si_->satisfiesBounds(path.getState(i)))
                {
                    why = "segment " + std::to_string(i - 1) + " ends outside the state space's bounds";
                    return false;
                }
            return true;
        }
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            if (!si_->checkMotion(path.getState(i), path.getState(i + 1)))
            {
                why = "segment " + std::to_string(i) + " fails the SpaceInformation's motion validator";
                return false;
            }
        return true;
    }

    template <int D>
    ob::PlannerStatus JpsPlanner<D>::solveOnce(const ob::PlannerTerminationCondition &ptc)
    {
        if (ptc())
            return ob::PlannerStatus::TIMEOUT;  // before checkValidity(), which sets a fresh planner up
        checkValidity();
        if (!StatePosition<D>::supports(si_->getStateSpace().get()))
        {
            OMPL_ERROR("%s: unsupported state space '%s'", getName().c_str(), si_->getStateSpace()->getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        const StatePosition<D> position(si_->getStateSpace().get());
        if (pdef_->getStartStateCount() == 0)
            return ob::PlannerStatus::INVALID_START;
        const ob::Goal *goal = pdef_->getGoal().get();
        const ob::State *goalState = nullptr;
        ob::ScopedState<> sampled(si_->getStateSpace());
        if (const auto *single = dynamic_cast<const ob::GoalState *>(goal))
            goalState = single->getState();
        else if (const auto *region = dynamic_cast<const ob::GoalSampleableRegion *>(goal))
        {
            // Sampled afresh each solve (not through the planner's input states, which hand each
            // sample out once), up to the region's own sample limit.
            for (unsigned tries = 0; tries < std::max(1u, region->maxSampleCount()) && tries < 1000 && !ptc(); ++tries)
            {
                region->sampleGoal(sampled.get());
                if (si_->isValid(sampled.get()))
                {
                    goalState = sampled.get();
                    break;
                }
            }
        }
        else
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        if (goalState == nullptr)
            return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;

        if (!planner_)
        {
            // A start or goal too close to a point needs no grid: answered before one is built.
            // With the grids built, plan() asks the same and answers with the same message.
            const double radius = effectiveRadius();
            const auto bounds = positionBounds<D>(si_->getStateSpace().get());
            if (pdef_->getStartStateCount() == 1)  // with several, another start may do
                if (const std::string problem = endpointProblem<D>(*tree_, bounds, position(pdef_->getStartState(0)), radius);
                    !problem.empty())
                {
                    OMPL_WARN("%s: the start %s", getName().c_str(), problem.c_str());
                    return ob::PlannerStatus::INVALID_START;
                }
            if (const std::string problem = endpointProblem<D>(*tree_, bounds, position(goalState), radius); !problem.empty())
            {
                OMPL_WARN("%s: the goal %s", getName().c_str(), problem.c_str());
                return ob::PlannerStatus::INVALID_GOAL;
            }
            if (ptc())
                return ob::PlannerStatus::TIMEOUT;  // no time to build the grids
            buildGridPlanner();  // a parameter changed since setup(); the space is supported, so it builds or throws
        }

        freeWaypoints();
        ob::PlannerStatus status = ob::PlannerStatus::INVALID_START;
        for (unsigned s = 0; s < pdef_->getStartStateCount(); ++s)
        {
            const ob::State *start = pdef_->getStartState(s);
            last_ = planner_->plan(position(start), position(goalState), [&] { return ptc(); });
            switch (last_->status)
            {
            case PlanStatus::InvalidStart:
                OMPL_WARN("%s: %s", getName().c_str(), last_->message.c_str());
                continue;  // another start may do
            case PlanStatus::InvalidGoal:
                OMPL_WARN("%s: %s", getName().c_str(), last_->message.c_str());
                return ob::PlannerStatus::INVALID_GOAL;
            case PlanStatus::Timeout:
                return ob::PlannerStatus::TIMEOUT;
            case PlanStatus::NoPath:
                OMPL_INFORM("%s: %s", getName().c_str(), last_->message.c_str());
                status = ob::PlannerStatus::ABORT;
                continue;
            case PlanStatus::Exact:
                break;
            }
            auto path = std::make_shared<::ompl::geometric::PathGeometric>(si_);
            std::vector<ob::State *> states;
            for (std::size_t i = 0; i < last_->path.size(); ++i)
            {
                ob::State *state = si_->allocState();
                si_->copyState(state, i + 1 == last_->path.size() ? goalState : start);
                if (i + 1 < last_->path.size())
                    position.set(state, last_->path[i]);
                path->append(state);  // the path keeps a copy
                states.push_back(state);
            }
            std::string why;
            if (!passesSpaceInformation(*path, why))
            {
                for (ob::State *state : states)
                    si_->freeState(state);
                OMPL_ERROR("%s: the path found on the tree is refused: %s (the checker forbids states the tree's "
                           "points do not explain)",
                           getName().c_str(), why.c_str());
                status = ob::PlannerStatus::ABORT;
                continue;
            }
            waypoints_ = std::move(states);
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        return status;
    }

    template <int D>
    void JpsPlanner<D>::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        if (!last_)
            return;
        data.properties["expanded INTEGER"] = std::to_string(last_->expanded);
        data.properties["refinements INTEGER"] = std::to_string(last_->refinements);
        data.properties["cells INTEGER"] = std::to_string(last_->cells);
        data.properties["grid_length REAL"] = std::to_string(last_->found() ? last_->gridLength : 0.0);
        // The waypoints, each joined to the next.
        for (std::size_t i = 0; i < waypoints_.size(); ++i)
        {
            data.addVertex(ob::PlannerDataVertex(waypoints_[i]));
            if (i > 0)
                data.addEdge(static_cast<unsigned>(i - 1), static_cast<unsigned>(i));
        }
    }

    template class JpsPlanner<2>;
    template class JpsPlanner<3>;
}  // namespace aoctomap::ompl_bridge
