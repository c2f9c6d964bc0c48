// The README's planning example: a Perlin map, a tree at the MCR, the paper's pipeline (adaptive
// grid, JPS, dynamic partition, shortcutting, the check against the points) for one query.

#include <aoctomap/planning/grid_planner.h>
#include <aoctomap/scenes/perlin_map.h>

#include <iostream>

int main()
{
    aoctomap::PerlinMapOptions options;  // 200 x 150 m, 1.2M points, 45% obstacle
    options.seed = 7;
    const aoctomap::PerlinMap map(options);
    const aoctomap::PointCloud cloud = map.samplePoints();
    const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));

    // Leaves of 3/8 m (the finest cells the partition may reach), grid cells of 3 m.
    const aoctomap::AdaptiveTree<2> tree(cloud, aoctomap::TreeResolution::leafSize(3.0 / 8), region);
    aoctomap::GridPlannerOptions planning;
    planning.grid.mapping = aoctomap::GridMapping::Adaptive;
    planning.grid.depth = tree.depth() - 3;                    // cells of 3 m
    planning.maxRefinements = 3;                               // dynamic partition down to 3/8 m
    planning.radius = 0.2;                                     // paths keep more than 0.2 m from every point
    planning.grid.inflation = 0.0;                             // the paper's mapping: cells from the points alone
    aoctomap::GridPlanner<2> planner(tree, region, planning);  // const tree: planners may share it

    const aoctomap::PlanResult<2> result = planner.plan(map.start().head<2>(), map.goal().head<2>());
    std::cout << aoctomap::planStatusName(result.status) << ": " << result.path.size() << " waypoints, " << result.length
              << " m (" << result.gridLength << " m through cell centres), " << result.refinements << " partition rounds, "
              << result.timeMs << " ms; grid built in " << planner.baseGridMs() << " ms\n";
    return result.found() ? 0 : 1;
}
