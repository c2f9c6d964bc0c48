// The paper's tree tables: build time for depths 4..8 on four scenes (Perlin 35k, the shapes scene,
// room_scan1.pcd, office1.pcd) with octomap::OcTree::updateNode on the same points at the same leaf
// size beside each, memory per point, and fixed-grid mapping and one-level partition times per
// depth; then the 1.2M-point Perlin map at depth 8 as a throughput figure.
// Usage: bench_tree [--data DIR] [--csv OUT] [--repeats N]

#include "bench_common.h"

#include "aoctomap/grid/adaptive_mapping.h"
#include "aoctomap/grid/grid_mapping.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <octomap/OcTree.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

using namespace aoctomap;
namespace po = boost::program_options;

namespace
{
    struct Scene
    {
        std::string name;
        PointCloud cloud;
        int dim;
    };

    struct Row
    {
        std::string scene;
        std::size_t points;
        int depth;
        double leafSize, buildMs, parallelBuildMs, octomapMs, bytesPerPoint, octomapBytesPerPoint, mappingMs, adaptiveMs,
            adaptiveFromChildrenMs, partitionMs;
    };

    double octomapBuildMs(const PointCloud &cloud, double resolution, double &bytesPerPoint)
    {
        // The median of three builds, each into a fresh tree (as each of ours is).
        std::vector<double> ms;
        for (int run = 0; run < 3; ++run)
        {
            octomap::OcTree map(resolution);
            ms.push_back(bench::timeMs([&] {
                for (const Point3 &p : cloud.points)
                    map.updateNode(
                        octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), true);
            }));
            bytesPerPoint = static_cast<double>(map.memoryUsage()) / static_cast<double>(cloud.size());
        }
        return bench::median(ms);
    }

    template <int D>
    Row measure(const Scene &scene, int depth, int repeats, bool withOctomap)
    {
        Row row{scene.name, scene.cloud.size(), depth, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        std::vector<double> build, parallelBuild, mapping, adaptive, fromChildren, partition;
        for (int r = 0; r < repeats; ++r)
        {
            std::optional<AdaptiveTree<D>> tree;
            // One core, then every core (the default); both give the same tree.
            build.push_back(bench::timeMs([&] { tree.emplace(scene.cloud, TreeResolution::depth(depth), std::nullopt, 1); }));
            tree.reset();
            parallelBuild.push_back(bench::timeMs([&] { tree.emplace(scene.cloud, TreeResolution::depth(depth)); }));
            row.leafSize = tree->leafSize();
            row.bytesPerPoint = static_cast<double>(tree->memoryBytes()) / static_cast<double>(scene.cloud.size());
            OccupancyGrid<D> grid = emptyGridOver<D>(tree->domain(), tree->leafSize());
            mapping.push_back(bench::timeMs([&] { mapFixed(*tree, 0.0, grid); }));
            OccupancyGrid<D> staggered = adaptiveGridFor(*tree, depth);
            adaptive.push_back(bench::timeMs([&] { mapAdaptive(*tree, AdaptiveMappingOptions{}, staggered); }));
            // The grid one level up, where the nodes' children answer instead of their points.
            OccupancyGrid<D> coarse = adaptiveGridFor(*tree, depth - 1);
            fromChildren.push_back(bench::timeMs([&] {
                mapAdaptive(*tree, AdaptiveMappingOptions{depth - 1, 0.5, 0.0}, coarse);
            }));
            std::vector<typename AdaptiveTree<D>::NodeIndex> leaves;
            tree->forEachLeaf([&](auto leaf) { leaves.push_back(leaf); });
            partition.push_back(bench::timeMs([&] { tree->subdivide(leaves); }));
        }
        row.buildMs = bench::median(build);
        row.parallelBuildMs = bench::median(parallelBuild);
        row.mappingMs = bench::median(mapping);
        row.adaptiveMs = bench::median(adaptive);
        row.adaptiveFromChildrenMs = bench::median(fromChildren);
        row.partitionMs = bench::median(partition);
        if (withOctomap)
            row.octomapMs = octomapBuildMs(scene.cloud, row.leafSize, row.octomapBytesPerPoint);
        return row;
    }

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("data", po::value<std::string>()->default_value(AOCTOMAP_DATA_DIR),
                              "data directory (the scans in DIR/pointclouds)")(
            "csv", po::value<std::string>(), "write the table as CSV")("repeats", po::value<int>()->default_value(5),
                                                                       "builds per scene and depth (medians), 1 or more");
        po::variables_map values;
        if (!cli::parseOptions("bench_tree", "[--data DIR] [--csv OUT] [--repeats N]", args, options, values))
            return 0;
        const std::string data = values["data"].as<std::string>();
        const std::string csvPath = values.count("csv") ? values["csv"].as<std::string>() : "";
        const int repeats = cli::atLeast(values, "repeats", 1);

        std::vector<Scene> scenes;
        scenes.push_back({"perlin-35k", PerlinMap(PerlinMap::small(1)).samplePoints(), 2});
        scenes.push_back({"shapes", generateShapesScene(ShapesSceneOptions{}), 3});
        for (const char *file : {"room_scan1.pcd", "office1.pcd"})
        {
            const std::string path = data + "/pointclouds/" + file;
            if (std::filesystem::exists(path))
                scenes.push_back({file, readPointCloud(path), 3});
            else
                std::cerr << "skipping " << path << " (not found)\n";
        }

        std::vector<Row> rows;
        const std::size_t total = scenes.size() * 5 + 1;
        for (const Scene &scene : scenes)
            for (int depth = 4; depth <= 8; ++depth)
            {
                std::cerr << "\r[" << rows.size() + 1 << "/" << total << "] " << scene.name << " depth " << depth << "   "
                          << std::flush;
                rows.push_back(scene.dim == 2 ? measure<2>(scene, depth, repeats, true)
                                              : measure<3>(scene, depth, repeats, true));
            }
        std::cerr << "\r[" << total << "/" << total << "] perlin-1.2M depth 8        " << std::flush;
        const Scene big{"perlin-1.2M", PerlinMap(PerlinMapOptions{}).samplePoints(), 2};
        rows.push_back(measure<2>(big, 8, repeats, true));
        std::cerr << "\n";

        const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
        std::printf("machine: %s; median of %d builds; octomap: OcTree::updateNode(point, true) per point, median of 3; "
                    "clouds under 2^17 points build on one core either way\n",
                    bench::machineName().c_str(), repeats);
        std::printf("| scene | points | depth | leaf (m) | build, 1 core (ms) | Mpts/s | build, %u cores (ms) | octomap (ms) | "
                    "speedup, 1 core | speedup, %u cores | B/pt | octomap B/pt | fixed map (ms) | adaptive map (ms) | "
                    "adaptive map, depth - 1 (ms) | partition (ms) |\n",
                    cores, cores);
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const Row &r : rows)
            std::printf(
                "| %s | %zu | %d | %.3f | %.2f | %.1f | %.2f | %.1f | %.1fx | %.1fx | %.1f | %.1f | %.3f | %.2f | %.3f | %.2f |\n",
                r.scene.c_str(), r.points, r.depth, r.leafSize, r.buildMs, r.points / r.buildMs / 1e3, r.parallelBuildMs,
                r.octomapMs, r.octomapMs / r.buildMs, r.octomapMs / r.parallelBuildMs, r.bytesPerPoint, r.octomapBytesPerPoint,
                r.mappingMs, r.adaptiveMs, r.adaptiveFromChildrenMs, r.partitionMs);
        if (!csvPath.empty())
        {
            std::ofstream csv(csvPath);
            csv << "scene,points,depth,leaf_size,build_ms,parallel_build_ms,octomap_ms,speedup,parallel_speedup,bytes_per_point,octomap_bytes_per_point,mapping_ms,"
                   "adaptive_mapping_ms,adaptive_mapping_from_children_ms,partition_ms\n";
            for (const Row &r : rows)
                csv << r.scene << ',' << r.points << ',' << r.depth << ',' << r.leafSize << ',' << r.buildMs << ','
                    << r.parallelBuildMs << ',' << r.octomapMs << ',' << r.octomapMs / r.buildMs << ','
                    << r.octomapMs / r.parallelBuildMs << ',' << r.bytesPerPoint << ',' << r.octomapBytesPerPoint << ','
                    << r.mappingMs << ',' << r.adaptiveMs << ',' << r.adaptiveFromChildrenMs << ',' << r.partitionMs << '\n';
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_tree", argc, argv, runBench);
}
