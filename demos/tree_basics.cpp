// The README's usage example: a Perlin map, its tree, a few queries, a local refinement and a
// fixed-grid mapping. Prints what it found.

#include <aoctomap/grid/grid_mapping.h>
#include <aoctomap/io/point_cloud_io.h>
#include <aoctomap/scenes/perlin_map.h>
#include <aoctomap/search/jps.h>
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
    auto leaf = tree.leafAt(Eigen::Vector2d(100, 75));                          // kNone where no points
    auto nearest = tree.nearest(Eigen::Vector2d(100, 75));                      // exact
    bool blocked = tree.anyPointNearSegment(start.head<2>(), goal.head<2>(), 0.5);
    if (leaf != aoctomap::AdaptiveTree<2>::kNone)
        tree.subdivide(std::vector{leaf});  // one level deeper, locally

    // The grid on the tree's leaf cells, over the map (the tree's cube domain reaches past it).
    const Eigen::AlignedBox2d region(tree.origin(), map.bounds().max.head<2>());
    aoctomap::OccupancyGrid<2> grid = aoctomap::emptyGridOver<2>(region, tree.leafSize());
    aoctomap::mapFixed(tree, /*inflation=*/0.5, grid);

    aoctomap::JumpPointSearch<2> jps;  // reuse it: its per-cell records are allocated once
    auto from = grid.cellOf(start.head<2>()), to = grid.cellOf(goal.head<2>());
    grid.setOccupied(from, false);  // the robot's own cell and the goal's count as free
    grid.setOccupied(to, false);
    aoctomap::SearchResult<2> path = jps.search(grid, from, to);

    std::cout << cloud.size() << " points, depth " << tree.depth() << ", leaf " << tree.leafSize() << " m, " << tree.leafCount()
              << " leaves; nearest point to the centre " << nearest.distance << " m away; straight line start-goal "
              << (blocked ? "blocked" : "free") << "; " << grid.occupiedCount() << " of " << grid.cellCount()
              << " cells occupied; JPS: " << aoctomap::searchStatusName(path.status) << ", " << path.path.size()
              << " cells, cost " << path.cost << " cells, " << path.expanded << " jump points expanded\n";
    return 0;
}
