// The paper's downsampling tables.
//  1. Scaling: time and retention of the hull method at depth 7 for 100k..900k points (seeded
//     random subsets of the 1.2M-point Perlin map, the paper's map), beside the voxel-grid
//     centroid filter of the same tree and the voxel grid at the hull's retention. Times are from
//     the cloud: the tree build is part of every method's time, and is also shown alone.
//  2. Quality at matched retention on Perlin maps, the shapes scene and the real scans: the hull
//     method against the voxel grid (leaf size bisected to keep as many points) and random
//     sampling: Chamfer and Hausdorff distances to the original, and the occupancy cells that
//     changed at the leaf size and at a planning cell size.
// Usage: bench_downsampling [--data DIR] [--csv PREFIX] [--png FILE] [--repeats N] [--threads T] [--quick]
// Writes PREFIX_scaling.csv and PREFIX_quality.csv, and with --png the original / voxel grid / hull
// picture of a window of the Perlin map.

#include "bench_common.h"

#include "aoctomap/downsampling/baselines.h"
#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/grid/grid_mapping.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/render/image.h"
#include "aoctomap/render/text.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <tuple>

using namespace aoctomap;
namespace po = boost::program_options;

namespace
{
    constexpr int kDepth = 7;

    template <int D>
    using Tree = AdaptiveTree<D>;

    struct ScalingRow
    {
        std::size_t points;
        double buildMs, hullMs, hullRetention, voxelMs, voxelRetention, matchedVoxelMs, matchedVoxelLeaf;
    };

    template <int D>
    ScalingRow measureScaling(const PointCloud &cloud, int repeats, int threads)
    {
        ScalingRow row{cloud.size(), 0, 0, 0, 0, 0, 0, 0};
        HullDownsampleOptions options;
        options.threads = threads;
        std::vector<double> build, hull, voxel, matched;
        std::size_t kept = 0, voxels = 0;
        for (int r = 0; r < repeats; ++r)
        {
            build.push_back(bench::timeMs([&] { const Tree<D> tree(cloud, TreeResolution::depth(kDepth)); }));
            hull.push_back(bench::timeMs([&] {
                const Tree<D> tree(cloud, TreeResolution::depth(kDepth));
                kept = hullDownsample(tree, options).kept.size();
            }));
            voxel.push_back(bench::timeMs([&] {
                const Tree<D> tree(cloud, TreeResolution::depth(kDepth));
                voxels = voxelGridDownsample(tree, cloud).size();
            }));
        }
        row.matchedVoxelLeaf = voxelEdgeForCount<D>(cloud, kept);
        for (int r = 0; r < repeats; ++r)
            matched.push_back(bench::timeMs([&] {
                const Tree<D> tree(cloud, TreeResolution::leafSize(row.matchedVoxelLeaf));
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

    struct Scene
    {
        std::string name;
        PointCloud cloud;
        int dim;
        double planningCell;
    };

    struct MethodQuality
    {
        std::size_t kept = 0;
        double ms = 0;
        CloudDistances distances;
        /// Occupied cells of the original lost and cells newly occupied, at the leaf size and
        /// at the planning cell size.
        std::size_t leafLost = 0, leafAdded = 0, planLost = 0, planAdded = 0;
    };

    struct QualityRow
    {
        std::string scene;
        int dim;
        std::size_t points;
        double leafSize, planningCell, voxelLeaf;
        std::size_t leafCells, planCells;
        MethodQuality hull, voxel, random;
        /// The voxel-grid centroid filter on the hull's own depth-7 leaves (tree build included),
        /// the anchor of the hull's time.
        double sameLeavesVoxelMs = 0;
    };

    template <int D>
    std::pair<std::size_t, std::size_t> occupancyChange(const Tree<D> &tree, const PointCloud &sample, double cell)
    {
        OccupancyGrid<D> before = emptyGridOver<D>(tree.domain(), cell);
        OccupancyGrid<D> after = before;
        mapFixed(tree, 0.0, before);
        mapFixed(Tree<D>(sample, TreeResolution::depth(tree.depth()), tree.domain()), 0.0, after);
        std::size_t lost = 0, added = 0;
        for (std::size_t i = 0; i < before.cellCount(); ++i)
        {
            const auto at = before.cellAt(i);
            lost += before.occupied(at) && !after.occupied(at) ? 1 : 0;
            added += after.occupied(at) && !before.occupied(at) ? 1 : 0;
        }
        return {lost, added};
    }

    template <int D>
    void fillQuality(const Scene &scene, const Tree<D> &tree, const PointCloud &sample, MethodQuality &q)
    {
        q.kept = sample.size();
        q.distances = cloudDistances(scene.cloud, sample);
        std::tie(q.leafLost, q.leafAdded) = occupancyChange<D>(tree, sample, tree.leafSize());
        std::tie(q.planLost, q.planAdded) = occupancyChange<D>(tree, sample, scene.planningCell);
    }

    template <int D>
    QualityRow measureQuality(const Scene &scene, int threads, int repeats)
    {
        QualityRow row{scene.name, D, scene.cloud.size(), 0, scene.planningCell, 0, 0, 0, {}, {}, {}, 0};
        const Tree<D> tree(scene.cloud, TreeResolution::depth(kDepth));
        row.leafSize = tree.leafSize();
        {
            OccupancyGrid<D> grid = emptyGridOver<D>(tree.domain(), tree.leafSize());
            mapFixed(tree, 0.0, grid);
            row.leafCells = grid.occupiedCount();
            OccupancyGrid<D> plan = emptyGridOver<D>(tree.domain(), scene.planningCell);
            mapFixed(tree, 0.0, plan);
            row.planCells = plan.occupiedCount();
        }
        HullDownsampleOptions options;
        options.threads = threads;
        HullDownsampleResult hull;
        // Medians of alternating runs, so that both see the same state of a noisy machine.
        std::vector<double> hullMs, voxelMs;
        for (int r = 0; r < repeats; ++r)
        {
            hullMs.push_back(
                bench::timeMs([&] { hull = hullDownsample(Tree<D>(scene.cloud, TreeResolution::depth(kDepth)), options); }));
            voxelMs.push_back(
                bench::timeMs([&] { voxelGridDownsample(Tree<D>(scene.cloud, TreeResolution::depth(kDepth)), scene.cloud); }));
        }
        row.hull.ms = bench::median(hullMs);
        row.sameLeavesVoxelMs = bench::median(voxelMs);
        fillQuality<D>(scene, tree, selectPoints(scene.cloud, hull.kept), row.hull);

        row.voxelLeaf = voxelEdgeForCount<D>(scene.cloud, hull.kept.size());
        PointCloud voxels;
        row.voxel.ms = bench::timeMs(
            [&] { voxels = voxelGridDownsample(Tree<D>(scene.cloud, TreeResolution::leafSize(row.voxelLeaf)), scene.cloud); });
        fillQuality<D>(scene, tree, voxels, row.voxel);

        std::vector<std::uint32_t> picked;
        row.random.ms = bench::timeMs([&] { picked = randomSample(scene.cloud.size(), hull.kept.size(), 1); });
        fillQuality<D>(scene, tree, selectPoints(scene.cloud, picked), row.random);
        return row;
    }

    /// Three panels of a window of a 2D scene: the original points, the voxel grid and the hull
    /// method at the same retention, each point a dot.
    void writeComparisonPng(const std::vector<const PointCloud *> &clouds, const std::vector<std::string> &titles,
                            const Box3 &window, const std::string &path)
    {
        const int panel = 700, gap = 12, titleHeight = 44;
        const WorldView view(window, panel, 0);
        Image image(static_cast<int>(clouds.size()) * (view.width() + gap) - gap, view.height() + titleHeight);
        for (std::size_t k = 0; k < clouds.size(); ++k)
        {
            const int x0 = static_cast<int>(k) * (view.width() + gap);
            image.fillRect(x0, titleHeight, x0 + view.width() - 1, titleHeight + view.height() - 1, {246, 246, 246});
            for (const Point3 &p : clouds[k]->points)
            {
                if (p.x() < window.min.x() || p.x() > window.max.x() || p.y() < window.min.y() || p.y() > window.max.y())
                    continue;
                image.fillCircle(x0 + view.px(p.x()), titleHeight + view.py(p.y()), 1.6, {30, 60, 120});
            }
            drawText(image, x0 + view.width() / 2.0, 30, titles[k], 22, {0, 0, 0}, TextAlign::Centre);
        }
        image.writePng(path);
    }

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("data", po::value<std::string>()->default_value(AOCTOMAP_DATA_DIR),
                              "data directory (the real scans in DIR/pointclouds)")(
            "csv", po::value<std::string>(), "write PREFIX_scaling.csv and PREFIX_quality.csv")(
            "png", po::value<std::string>(), "write the original / voxel grid / hull picture of a Perlin map window")(
            "repeats", po::value<int>()->default_value(5), "timed runs per scaling size and per scene (medians), 1 or more")(
            "threads", po::value<int>()->default_value(2),
            "hull method's threads, 0 for every core")("quick", "3 scaling sizes instead of 9, and one real scan at most");
        po::variables_map values;
        if (!cli::parseOptions("bench_downsampling",
                               "[--data DIR] [--csv PREFIX] [--png FILE] [--repeats N] [--threads T] [--quick]", args, options,
                               values))
            return 0;
        const std::string data = values["data"].as<std::string>();
        const std::string csvPrefix = values.count("csv") ? values["csv"].as<std::string>() : "";
        const std::string png = values.count("png") ? values["png"].as<std::string>() : "";
        const int repeats = cli::atLeast(values, "repeats", 1), threads = cli::atLeast(values, "threads", 0);
        const bool quick = values.count("quick") > 0;
        std::cout << "machine: " << bench::machineName() << ", hull threads " << threads << "\n\n";

        // 1. Scaling on seeded subsets of the 1.2M-point Perlin map (2D, the paper's map).
        PerlinMapOptions perlinOptions;
        const PerlinMap perlin(perlinOptions);
        const PointCloud perlinCloud = perlin.samplePoints();
        std::vector<ScalingRow> scaling;
        std::printf("Scaling, depth %d, subsets of the Perlin map (%zu points); times from the cloud, medians of %d\n", kDepth,
                    perlinCloud.size(), repeats);
        std::printf("%8s %9s %9s %8s %9s %8s %11s %11s %10s\n", "points", "build ms", "hull ms", "kept %", "voxel ms", "kept %",
                    "matched ms", "matched s", "hull/match");
        for (std::size_t n = 100000; n <= 900000; n += quick ? 400000 : 100000)
        {
            std::fprintf(stderr, "\rscaling %zu/900k   ", n / 1000);
            const PointCloud cloud = selectPoints(perlinCloud, randomSample(perlinCloud.size(), n, n));
            const ScalingRow row = measureScaling<2>(cloud, repeats, threads);
            scaling.push_back(row);
            std::printf("%8zu %9.1f %9.1f %8.1f %9.1f %8.1f %11.1f %11.4f %9.2fx\n", row.points, row.buildMs, row.hullMs,
                        100 * row.hullRetention, row.voxelMs, 100 * row.voxelRetention, row.matchedVoxelMs, row.matchedVoxelLeaf,
                        row.hullMs / row.matchedVoxelMs);
            std::fflush(stdout);
        }
        std::fprintf(stderr, "\n");

        // 2. Quality at matched retention.
        std::vector<Scene> scenes;
        scenes.push_back({"perlin 1.2M", perlinCloud, 2, 2.6});
        {
            PerlinMapOptions small;
            small.points = 35000;
            scenes.push_back({"perlin 35k", PerlinMap(small).samplePoints(), 2, 2.6});
        }
        scenes.push_back({"shapes", generateShapesScene(ShapesSceneOptions{}), 3, 0.5});
        for (const char *file : {"room_scan1.pcd", "office1.pcd", "capture0001.pcd", "redwood_livingroom_fragment.pcd",
                                 "frag_115.ply", "octomap_scan.dat", "geb079.bt"})
        {
            const std::string path = data + "/pointclouds/" + file;
            if (quick && scenes.size() >= 4)
                break;
            if (std::filesystem::exists(path))
                scenes.push_back({file, readPointCloud(path), 3, 0.2});
        }
        std::vector<QualityRow> quality;
        std::printf("\nQuality at the hull's retention (depth %d; voxel edge bisected to keep as many points; random "
                    "sampling seeded; vox ms: the voxel grid on the hull's own leaves, both with the tree build)\n",
                    kDepth);
        std::printf("%-32s %8s %7s %8s %8s %6s | %9s %9s %9s | %9s %9s %9s | %13s %13s | %13s %13s\n", "scene", "points",
                    "kept %", "hull ms", "vox ms", "h / v", "chamf hul", "chamf vox", "chamf rnd", "haus hull", "haus vox",
                    "haus rnd", "leaf lost h/v", "leaf added v", "plan lost h/v", "plan added v");
        for (std::size_t k = 0; k < scenes.size(); ++k)
        {
            const Scene &scene = scenes[k];
            std::fprintf(stderr, "\rquality %zu/%zu %s          ", k + 1, scenes.size(), scene.name.c_str());
            const QualityRow row =
                scene.dim == 2 ? measureQuality<2>(scene, threads, repeats) : measureQuality<3>(scene, threads, repeats);
            quality.push_back(row);
            std::printf("%-32s %8zu %7.1f %8.1f %8.1f %6.1f | %9.4f %9.4f %9.4f | %9.4f %9.4f %9.4f | %6zu/%-6zu %13zu | "
                        "%6zu/%-6zu %13zu\n",
                        row.scene.c_str(), row.points, 100.0 * row.hull.kept / row.points, row.hull.ms, row.sameLeavesVoxelMs,
                        row.hull.ms / row.sameLeavesVoxelMs, row.hull.distances.chamfer, row.voxel.distances.chamfer,
                        row.random.distances.chamfer, row.hull.distances.hausdorff, row.voxel.distances.hausdorff,
                        row.random.distances.hausdorff, row.hull.leafLost, row.voxel.leafLost, row.voxel.leafAdded,
                        row.hull.planLost, row.voxel.planLost, row.voxel.planAdded);
            std::fflush(stdout);
        }
        std::fprintf(stderr, "\n");

        if (!png.empty())
        {
            // The paper's downsampling figure on a window of the Perlin map.
            const Scene &scene = scenes.front();
            const Tree<2> tree(scene.cloud, TreeResolution::depth(kDepth));
            const PointCloud hull = selectPoints(scene.cloud, hullDownsample(tree).kept);
            const PointCloud voxels =
                voxelGridDownsample(Tree<2>(scene.cloud, TreeResolution::leafSize(quality.front().voxelLeaf)), scene.cloud);
            Box3 window;
            window.extend(Point3(82, 62, 0));
            window.extend(Point3(94, 71, 0));
            char hullTitle[64], voxelTitle[64];
            std::snprintf(voxelTitle, sizeof voxelTitle, "voxel grid %.2f m: %zu points", quality.front().voxelLeaf,
                          voxels.size());
            std::snprintf(hullTitle, sizeof hullTitle, "hull, depth %d: %zu points", kDepth, hull.size());
            writeComparisonPng({&scene.cloud, &voxels, &hull},
                               {"original: " + std::to_string(scene.cloud.size()) + " points", voxelTitle, hullTitle}, window,
                               png);
            std::cout << "\npicture: " << png << "\n";
        }

        if (!csvPrefix.empty())
        {
            std::ofstream csv(csvPrefix + "_scaling.csv");
            csv << "points,build_ms,hull_ms,hull_retention,voxel_ms,voxel_retention,matched_voxel_ms,matched_voxel_leaf\n";
            for (const ScalingRow &r : scaling)
                csv << r.points << ',' << r.buildMs << ',' << r.hullMs << ',' << r.hullRetention << ',' << r.voxelMs << ','
                    << r.voxelRetention << ',' << r.matchedVoxelMs << ',' << r.matchedVoxelLeaf << '\n';
            std::ofstream q(csvPrefix + "_quality.csv");
            q << "scene,dim,points,leaf_size,planning_cell,leaf_cells,planning_cells,voxel_leaf,same_leaves_voxel_ms";
            for (const char *m : {"hull", "voxel", "random"})
                for (const char *f : {"kept", "ms", "chamfer", "hausdorff", "mean_original_to_sample", "leaf_lost", "leaf_added",
                                      "plan_lost", "plan_added"})
                    q << ',' << m << '_' << f;
            q << '\n';
            for (const QualityRow &r : quality)
            {
                q << '"' << r.scene << "\"," << r.dim << ',' << r.points << ',' << r.leafSize << ',' << r.planningCell << ','
                  << r.leafCells << ',' << r.planCells << ',' << r.voxelLeaf << ',' << r.sameLeavesVoxelMs;
                for (const MethodQuality *m : {&r.hull, &r.voxel, &r.random})
                    q << ',' << m->kept << ',' << m->ms << ',' << m->distances.chamfer << ',' << m->distances.hausdorff << ','
                      << m->distances.meanOriginalToSample << ',' << m->leafLost << ',' << m->leafAdded << ',' << m->planLost
                      << ',' << m->planAdded;
                q << '\n';
            }
            std::cout << "CSV: " << csvPrefix << "_scaling.csv, " << csvPrefix << "_quality.csv\n";
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_downsampling", argc, argv, runBench);
}
