// The README's usage example: a Perlin map, its tree, a few queries, a local refinement and a
// fixed-grid mapping. Prints what it found.

#include <aoctomap/grid/grid_mapping.h>
#include <aoctomap/io/point_cloud_io.h>
#include <aoctomap/scenes/perlin_map.h>
#include <aoctomap/tree/adaptive_tree.h>

#include <iostream>

int main()
{
    aoctomap::PerlinMapOptions options;  // 200 x 150 m, 1.2M points, 45% obstacle
    options.seed = 7;
    aoctomap::PerlinMap map(options);
    aoctomap::PointCloud cloud = map.samplePoints();
    aoctomap::Point3 start = map.start(), goal = map.goal();  // free, >= 1 m from every point

    aoctomap::AdaptiveTree<2> tree(cloud, aoctomap::TreeResolution::mcr(1.5));  // leaves <= 2 x 1.5 m
    auto leaf = tree.leafAt(Eigen::Vector2d(100, 75));                           // kNone where no points
    auto nearest = tree.nearest(Eigen::Vector2d(100, 75));                       // exact
    bool blocked = tree.anyPointNearSegment(start.head<2>(), goal.head<2>(), 0.5);
    if (leaf != aoctomap::AdaptiveTree<2>::kNone)
        tree.subdivide(std::vector{leaf});  // one level deeper, locally

    aoctomap::OccupancyGrid<2> grid = aoctomap::emptyGridOver<2>(tree.domain(), tree.leafSize());
    aoctomap::mapFixed(tree, /*inflation=*/0.5, grid);

    std::cout << cloud.size() << " points, depth " << tree.depth() << ", leaf " << tree.leafSize() << " m, "
              << tree.leafCount() << " leaves; nearest point to the centre " << nearest.distance
              << " m away; straight line start-goal " << (blocked ? "blocked" : "free") << "; "
              << grid.occupiedCount() << " of " << grid.cellCount() << " cells occupied\n";
    return 0;
}
