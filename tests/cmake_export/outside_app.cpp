// An app outside the aoctomap tree: JpsPlanner handed to a SimpleSetup as a PlannerAllocator, the
// tree as validity checker and motion validator, the hull downsampling of the same map, and an
// online map update from a simulated scan at the start. Exit status 0 when the path is exact and
// valid and the other two give points.

#include <aoctomap/downsampling/hull_downsampling.h>
#include <aoctomap/ompl/jps_planner.h>
#include <aoctomap/ompl/tree_checkers.h>
#include <aoctomap/online/scan_update.h>
#include <aoctomap/scenes/perlin_map.h>
#include <aoctomap/scenes/range_sensor.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    aoctomap::PerlinMapOptions options;
    options.points = 35000;
    const aoctomap::PerlinMap map(options);
    const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));
    auto tree =
        std::make_shared<const aoctomap::AdaptiveTree<2>>(map.samplePoints(), aoctomap::TreeResolution::leafSize(0.5), region);

    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(0, 200);
    bounds.setHigh(1, 150);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(
        std::make_shared<aoctomap::ompl_bridge::TreeValidityChecker<2>>(ss.getSpaceInformation(), tree, 0.2));
    ss.getSpaceInformation()->setMotionValidator(
        std::make_shared<aoctomap::ompl_bridge::TreeMotionValidator<2>>(ss.getSpaceInformation(), tree, 0.2));
    const ob::PlannerAllocator allocator = [tree](const ob::SpaceInformationPtr &si) {
        return std::make_shared<aoctomap::ompl_bridge::JpsPlanner<2>>(si, tree);
    };
    ss.setPlannerAllocator(allocator);

    ob::ScopedState<> start(space), goal(space);
    start[0] = map.start().x();
    start[1] = map.start().y();
    goal[0] = map.goal().x();
    goal[1] = map.goal().y();
    ss.setStartAndGoalStates(start, goal);
    const ob::PlannerStatus status = ss.solve(5.0);
    const bool valid = status == ob::PlannerStatus::EXACT_SOLUTION && ss.getSolutionPath().check();
    const aoctomap::AdaptiveTree<2> coarse(map.samplePoints(), aoctomap::TreeResolution::depth(5));
    const std::size_t kept = aoctomap::hullDownsample(coarse).kept.size();
    aoctomap::AdaptiveTree<2> online(aoctomap::PointCloud{}, aoctomap::TreeResolution::leafSize(0.25), region);
    const aoctomap::RangeSensor<2> sensor(aoctomap::planarBeams(720, 270));
    const aoctomap::PointCloud scan = sensor.scan(*tree, map.start(), Eigen::Quaterniond::Identity());
    const std::size_t inserted = aoctomap::updateWithScan(online, scan, map.start()).inserted;
    std::cout << "outside_app: " << status.asString() << ", " << ss.getSolutionPath().length() << " m, valid " << valid
              << "; hull downsampling at depth 5 kept " << kept << " of " << coarse.pointCount() << " points; a scan of "
              << scan.size() << " hits put " << inserted << " points in an online map\n";
    return valid && kept > 0 && inserted > 0 ? 0 : 1;
}
