#include "aoctomap/ompl/jps_planner.h"

#include "aoctomap/ompl/tree_checkers.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

namespace aoctomap::ompl_bridge
{
    namespace ob = ::ompl::base;

    namespace
    {
        /// The position bounds of a supported space.
        template <int D>
        Eigen::AlignedBox<double, D> positionBounds(const ob::StateSpace *space)
        {
            const ob::RealVectorBounds &bounds = space->getType() == ob::STATE_SPACE_REAL_VECTOR
                                                     ? space->as<ob::RealVectorStateSpace>()->getBounds()
                                                 : space->getType() == ob::STATE_SPACE_SE2
                                                     ? space->as<ob::SE2StateSpace>()->getBounds()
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
      : ob::Planner(si, "JPS"), tree_(std::move(tree))
    {
        if (!tree_)
            throw ::ompl::Exception("JpsPlanner: the tree is null");
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.directed = true;
        declareParam<std::string>("mapping", this, &JpsPlanner::setMapping, &JpsPlanner::getMapping, "fixed,adaptive");
        declareParam<int>("base_depth", this, &JpsPlanner::setBaseDepth, &JpsPlanner::getBaseDepth, "-1:1:30");
        declareParam<int>("max_refinements", this, &JpsPlanner::setMaxRefinements, &JpsPlanner::getMaxRefinements, "0:1:12");
        declareParam<double>("robot_radius", this, &JpsPlanner::setRobotRadius, &JpsPlanner::getRobotRadius, "-1.:0.01:10.");
        declareParam<double>("inflation", this, &JpsPlanner::setInflation, &JpsPlanner::getInflation, "-1.:0.01:10.");
        declareParam<bool>("shortcut", this, &JpsPlanner::setShortcut, &JpsPlanner::getShortcut, "0,1");
        declareParam<double>("corridor", this, &JpsPlanner::setCorridor, &JpsPlanner::getCorridor, "0.:0.5:10.");
        declareParam<bool>("any_angle", this, &JpsPlanner::setAnyAngle, &JpsPlanner::getAnyAngle, "0,1");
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
        options_.mapping = mapping == "fixed" ? GridMapping::Fixed : GridMapping::Adaptive;
        planner_.reset();
    }

    template <int D>
    std::string JpsPlanner<D>::getMapping() const
    {
        return gridMappingName(options_.mapping);
    }

    template <int D>
    void JpsPlanner<D>::setup()
    {
        ob::Planner::setup();
        buildGridPlanner();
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
        options.radius = robotRadius_;
        if (robotRadius_ < 0)
        {
            const auto *checker = dynamic_cast<const TreeValidityChecker<D> *>(si_->getStateValidityChecker().get());
            options.radius = checker ? checker->getRobotRadius() : 0.0;
        }
        if (inflation_ >= 0)
            options.inflation = inflation_;
        planner_ = std::make_unique<GridPlanner<D>>(*tree_, positionBounds<D>(si_->getStateSpace().get()), options);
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
        checkValidity();
        if (!planner_)
            buildGridPlanner();  // a parameter changed since setup()
        if (!planner_)
        {
            OMPL_ERROR("%s: not set up for state space '%s'", getName().c_str(), si_->getStateSpace()->getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        const StatePosition<D> position(si_->getStateSpace().get());
        const ob::State *start = pis_.nextStart();
        if (start == nullptr)
            return ob::PlannerStatus::INVALID_START;
        const ob::Goal *goal = pdef_->getGoal().get();
        const ob::State *goalState = nullptr;
        if (const auto *single = dynamic_cast<const ob::GoalState *>(goal))
            goalState = single->getState();
        else if (dynamic_cast<const ob::GoalSampleableRegion *>(goal) != nullptr)
            goalState = pis_.nextGoal(ptc);
        else
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        if (goalState == nullptr)
            return ptc() ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;

        freeWaypoints();
        last_ = planner_->plan(position(start), position(goalState), [&] { return ptc(); });
        switch (last_->status)
        {
        case PlanStatus::InvalidStart:
            OMPL_WARN("%s: %s", getName().c_str(), last_->message.c_str());
            return ob::PlannerStatus::INVALID_START;
        case PlanStatus::InvalidGoal:
            OMPL_WARN("%s: %s", getName().c_str(), last_->message.c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        case PlanStatus::Timeout:
            return ob::PlannerStatus::TIMEOUT;
        case PlanStatus::NoPath:
            OMPL_INFORM("%s: %s", getName().c_str(), last_->message.c_str());
            return ob::PlannerStatus::ABORT;
        case PlanStatus::Exact:
            break;
        }
        auto path = std::make_shared<::ompl::geometric::PathGeometric>(si_);
        for (std::size_t i = 0; i < last_->path.size(); ++i)
        {
            ob::State *state = si_->allocState();
            si_->copyState(state, i + 1 == last_->path.size() ? goalState : start);
            if (i + 1 < last_->path.size())
                position.set(state, last_->path[i]);
            path->append(state);  // the path keeps a copy
            waypoints_.push_back(state);
        }
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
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
