// The paper's downsampling tables.
//  1. Scaling: time and retention of the hull method at depth 7 for 100k..900k points (seeded
//     random subsets of the shapes scene, like the paper's growing clouds), beside the voxel-grid
//     centroid filter of the same tree and the voxel grid at the hull's retention. Times are from
//     the cloud: the tree build is part of every method's time, and is also shown alone.
//  2. Quality at matched retention on Perlin maps, the shapes scene and the real scans: the hull
//     method against the voxel grid (leaf size bisected to keep as many points) and random
//     sampling: Chamfer and Hausdorff distances to the original, and the occupancy cells that
//     changed at the leaf size and at a planning cell size.
// Usage: bench_downsampling [--data DIR] [--csv PREFIX] [--repeats N] [--threads T] [--quick]
// Writes PREFIX_scaling.csv and PREFIX_quality.csv.

#include "bench_common.h"

#include "aoctomap/downsampling/baselines.h"
#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/grid/grid_mapping.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace aoctomap;

namespace
{
    constexpr int kDepth = 7;

    struct ScalingRow
    {
        std::size_t points;
        double buildMs, hullMs, hullRetention, voxelMs, voxelRetention, matchedVoxelMs, matchedVoxelLeaf;
    };

    /// The voxel edge whose centroid filter keeps about `target` points (bisection on the edge,
    /// the count falls as the edge grows).
    double voxelLeafFor(const PointCloud &cloud, std::size_t target)
    {
        const Box3 box = cloud.bounds();
        double lo = 1e-4 * (box.max - box.min).maxCoeff(), hi = (box.max - box.min).maxCoeff();
        for (int step = 0; step < 40; ++step)
        {
            const double mid = std::sqrt(lo * hi);
            const AdaptiveTree<3> tree(cloud, TreeResolution::leafSize(mid));
            (tree.leafCount() > target ? lo : hi) = mid;
            if (hi / lo < 1.001)
                break;
        }
        return std::sqrt(lo * hi);
    }

    ScalingRow measureScaling(const PointCloud &cloud, int repeats, int threads)
    {
        ScalingRow row{cloud.size(), 0, 0, 0, 0, 0, 0, 0};
        HullDownsampleOptions options;
        options.threads = threads;
        std::vector<double> build, hull, voxel, matched;
        std::size_t kept = 0, voxels = 0;
        for (int r = 0; r < repeats; ++r)
        {
            build.push_back(bench::timeMs([&] { const AdaptiveTree<3> tree(cloud, TreeResolution::depth(kDepth)); }));
            hull.push_back(bench::timeMs(
                [&]
                {
                    const AdaptiveTree<3> tree(cloud, TreeResolution::depth(kDepth));
                    kept = hullDownsample(tree, options).kept.size();
                }));
            voxel.push_back(bench::timeMs(
                [&]
                {
                    const AdaptiveTree<3> tree(cloud, TreeResolution::depth(kDepth));
                    voxels = voxelGridDownsample(tree, cloud).size();
                }));
        }
        row.matchedVoxelLeaf = voxelLeafFor(cloud, kept);
        for (int r = 0; r < repeats; ++r)
            matched.push_back(bench::timeMs(
                [&]
                {
                    const AdaptiveTree<3> tree(cloud, TreeResolution::leafSize(row.matchedVoxelLeaf));
                    voxelGridDownsample(tree, cloud);
                }));
        row.buildMs = bench::median(build);
        row.hullMs = bench::median(hull);
        row.voxelMs = bench::median(voxel);
        row.matchedVoxelMs = bench::median(matched);
        row.hullRetention = static_cast<double>(kept) / static_cast<double>(cloud.size());
        row.voxelRetention = static_cast<double>(voxels) / static_cast<double>(cloud.size());
        return row;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string data = AOCTOMAP_DATA_DIR, csvPrefix;
    int repeats = 5, threads = 2;
    bool quick = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string flag = argv[i];
        if (flag == "--quick")
            quick = true;
        else if (i + 1 < argc && flag == "--data")
            data = argv[++i];
        else if (i + 1 < argc && flag == "--csv")
            csvPrefix = argv[++i];
        else if (i + 1 < argc && flag == "--repeats")
            repeats = std::max(1, std::atoi(argv[++i]));
        else if (i + 1 < argc && flag == "--threads")
            threads = std::max(0, std::atoi(argv[++i]));
        else
        {
            std::cerr << "usage: bench_downsampling [--data DIR] [--csv PREFIX] [--repeats N] [--threads T] [--quick]\n";
            return 2;
        }
    }
    std::cout << "machine: " << bench::machineName() << ", hull threads " << threads << "\n\n";

    // 1. Scaling on subsets of the shapes scene.
    ShapesSceneOptions shapes;
    shapes.spacing = 0.045;
    const PointCloud scene = generateShapesScene(shapes);
    std::vector<ScalingRow> scaling;
    std::printf("Scaling, depth %d, shapes scene subsets (%zu points in all); times from the cloud, medians of %d\n",
                kDepth, scene.size(), repeats);
    std::printf("%8s %9s %9s %8s %9s %8s %11s %11s %10s\n", "points", "build ms", "hull ms", "kept %", "voxel ms", "kept %",
                "matched ms", "matched s", "hull/match");
    for (std::size_t n = 100000; n <= 900000 && n <= scene.size(); n += quick ? 400000 : 100000)
    {
        const PointCloud cloud = selectPoints(scene, randomSample(scene.size(), n, n));
        const ScalingRow row = measureScaling(cloud, repeats, threads);
        scaling.push_back(row);
        std::printf("%8zu %9.1f %9.1f %8.1f %9.1f %8.1f %11.1f %11.4f %9.2fx\n", row.points, row.buildMs, row.hullMs,
                    100 * row.hullRetention, row.voxelMs, 100 * row.voxelRetention, row.matchedVoxelMs, row.matchedVoxelLeaf,
                    row.hullMs / row.matchedVoxelMs);
        std::fflush(stdout);
    }
    return 0;
}
