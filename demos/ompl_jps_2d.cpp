// The smallest complete use of JpsPlanner: a Perlin map's tree as OMPL's validity checker and
// motion validator, JPS with dynamic partition as the planner of a SimpleSetup.

#include <aoctomap/ompl/jps_planner.h>
#include <aoctomap/ompl/tree_checkers.h>
#include <aoctomap/scenes/perlin_map.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace aoctomap;

int main()
{
    PerlinMapOptions options;
    options.seed = 7;  // 200 x 150 m, 1.2M points
    const PerlinMap map(options);
    const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));
    auto tree = std::make_shared<const AdaptiveTree<2>>(map.samplePoints(), TreeResolution::leafSize(3.0 / 8), region);

    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(0, 200);
    bounds.setHigh(1, 150);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const double robotRadius = 0.2;
    ss.setStateValidityChecker(
        std::make_shared<ompl_bridge::TreeValidityChecker<2>>(ss.getSpaceInformation(), tree, robotRadius));
    ss.getSpaceInformation()->setMotionValidator(
        std::make_shared<ompl_bridge::TreeMotionValidator<2>>(ss.getSpaceInformation(), tree, robotRadius));
    auto jps = std::make_shared<ompl_bridge::JpsPlanner<2>>(ss.getSpaceInformation(), tree);
    jps->setBaseDepth(tree->depth() - 3);  // 3 m cells, partition down to 3/8 m
    ss.setPlanner(jps);

    ob::ScopedState<> start(space), goal(space);
    start[0] = map.start().x();
    start[1] = map.start().y();
    goal[0] = map.goal().x();
    goal[1] = map.goal().y();
    ss.setStartAndGoalStates(start, goal);
    // A plain timed condition: ss.solve(seconds) with 1 s or more has OMPL 1.5 check the clock in
    // a thread that the solve waits for on return, so a query of microseconds would read about 1 ms.
    const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(1.0));
    std::cout << status.asString() << ": " << ss.getSolutionPath().getStateCount() << " states, " << ss.getSolutionPath().length()
              << " m, valid " << ss.getSolutionPath().check() << "\n";
    return status == ob::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
