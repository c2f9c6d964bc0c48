// Scale: the tree build, the fixed mapping and one plan from 10^5 to 10^7 points, on a 3D scene
// (the shapes scene sampled densely, random subsets of it) and on a 2D Perlin map of 1 km x 1 km.
// Time per point should stay flat as n grows 100-fold: no quadratic step. Reports the tree's bytes
// per point and the process's peak RSS. Usage: bench_scale [--csv OUT] [--png OUT] [--max N]

#include "bench_common.h"

#include "aoctomap/downsampling/baselines.h"
#include "aoctomap/grid/grid_mapping.h"
#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/render/line_plot.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

using namespace aoctomap;
namespace po = boost::program_options;

namespace
{
    struct Row
    {
        std::string scene;
        std::size_t points;
        int depth;
        double buildMs, mapMs, planMs;
        std::string planStatus;
        double planLength, bytesPerPoint, peakRssMb;
    };

    double peakRssMb()
    {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
    }

    template <int D>
    Row measure(const std::string &scene, const PointCloud &cloud, const Eigen::AlignedBox<double, D> &region, double leaf,
                double cell, double radius, const Eigen::Matrix<double, D, 1> &start, const Eigen::Matrix<double, D, 1> &goal)
    {
        Row row{scene, cloud.size(), 0, 0, 0, 0, "", 0, 0, 0};
        std::optional<AdaptiveTree<D>> tree;
        std::vector<double> builds;
        for (int r = 0; r < 3; ++r)
        {
            tree.reset();
            builds.push_back(bench::timeMs([&] { tree.emplace(cloud, TreeResolution::leafSize(leaf), region); }));
        }
        row.buildMs = bench::median(builds);
        row.depth = tree->depth();
        row.bytesPerPoint = static_cast<double>(tree->memoryBytes()) / static_cast<double>(cloud.size());
        OccupancyGrid<D> grid = emptyGridOver<D>(tree->domain(), tree->leafSize());
        row.mapMs = bench::timeMs([&] { mapFixed(*tree, 0.0, grid); });
        GridPlannerOptions options;
        options.grid.depth = tree->depth() - static_cast<int>(std::lround(std::log2(cell / leaf)));
        options.radius = radius;
        options.grid.inflation = 0.0;
        // In 3D one partition level: three levels below 0.4 m cells over 40 m would be 10^9 cells.
        options.maxRefinements = D == 3 ? 1 : 3;
        GridPlanner<D> planner(*tree, region, options);
        const PlanResult<D> result = planner.plan(start, goal);
        row.planMs = result.timeMs;
        row.planStatus = planStatusName(result.status);
        row.planLength = result.found() ? result.length : 0;
        row.peakRssMb = peakRssMb();
        return row;
    }

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description flags("options");
        flags.add_options()("csv", po::value<std::string>(), "write the table as CSV")(
            "png", po::value<std::string>(), "draw the build time per point against the number of points")(
            "max", po::value<std::size_t>()->default_value(10'000'000),
            "run the sizes up to N of 100000, 300000, 1000000, 3000000, 10000000 points; 100000 or more");
        po::variables_map values;
        if (!cli::parseOptions("bench_scale", "[--csv OUT] [--png OUT] [--max N]", args, flags, values))
            return 0;
        const std::string csvPath = values.count("csv") ? values["csv"].as<std::string>() : "";
        const std::string pngPath = values.count("png") ? values["png"].as<std::string>() : "";
        const std::size_t maxPoints = cli::atLeast<std::size_t>(values, "max", 100'000);
        std::vector<std::size_t> sizes;
        for (std::size_t n : {100'000ul, 300'000ul, 1'000'000ul, 3'000'000ul, 10'000'000ul})
            if (n <= maxPoints)
                sizes.push_back(n);
        std::vector<Row> rows;

        // 3D: the shapes scene (40 x 40 x 10 m) sampled 8 mm apart, about 10^7 points; seeded subsets.
        std::cerr << "generating the dense shapes scene...\n";
        ShapesSceneOptions shapes;
        shapes.spacing = 0.05 * std::sqrt(253039.0 / static_cast<double>(sizes.back()));
        const PointCloud dense = generateShapesScene(shapes);
        const Eigen::AlignedBox3d box3(Eigen::Vector3d::Zero(), Eigen::Vector3d(shapes.width, shapes.depth, shapes.height));
        for (std::size_t n : sizes)
        {
            std::cerr << "\r3D shapes, " << n << " points     " << std::flush;
            const PointCloud cloud = selectPoints(dense, randomSample(dense.size(), std::min(n, dense.size()), 1));
            rows.push_back(
                measure<3>("shapes 3D", cloud, box3, 0.1, 0.4, 0.1, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(39, 39, 9)));
        }
        // 2D: Perlin maps of 1 km x 1 km, n points each (the paper's map has 40 points per m^2; 10^7
        // here is 10 per m^2).
        for (std::size_t n : sizes)
        {
            std::cerr << "\r2D Perlin 1 km, " << n << " points     " << std::flush;
            PerlinMapOptions options;
            options.width = options.height = 1000;
            options.points = n;
            options.firstPeriod = 160;
            const PerlinMap map(options);
            const PointCloud cloud = map.samplePoints();
            const Eigen::AlignedBox2d box2(Eigen::Vector2d::Zero(), Eigen::Vector2d(1000, 1000));
            // Leaves of about 2 spacings; robot radius 1.5 spacings (samples of a blob must not let it through).
            const double spacing = 1000.0 / std::sqrt(static_cast<double>(n));
            const double leaf = std::exp2(std::round(std::log2(2 * spacing)));
            rows.push_back(measure<2>("Perlin 2D 1 km", cloud, box2, leaf, 8 * leaf, 1.5 * spacing, map.start().head<2>(),
                                      map.goal().head<2>()));
        }
        std::cerr << "\n";

        std::printf(
            "machine: %s; build on every core, median of 3; map: fixed mapping at the leaf size; plan: one "
            "GridPlanner query corner to corner (base cells of 8 leaves in 2D, 4 in 3D; 3 partition levels in 2D, 1 in 3D)\n",
            bench::machineName().c_str());
        std::printf(
            "| scene | points | depth | build (ms) | build ns/pt | map (ms) | plan (ms) | plan | length (m) | tree B/pt | "
            "peak RSS (MB) |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const Row &r : rows)
            std::printf("| %s | %zu | %d | %.1f | %.1f | %.2f | %.2f | %s | %.1f | %.1f | %.0f |\n", r.scene.c_str(), r.points,
                        r.depth, r.buildMs, 1e6 * r.buildMs / static_cast<double>(r.points), r.mapMs, r.planMs,
                        r.planStatus.c_str(), r.planLength, r.bytesPerPoint, r.peakRssMb);
        if (!csvPath.empty())
        {
            std::ofstream csv(csvPath);
            csv << "scene,points,depth,build_ms,build_ns_per_point,map_ms,plan_ms,plan_status,plan_length,tree_bytes_per_point,"
                   "peak_rss_mb\n";
            for (const Row &r : rows)
                csv << r.scene << ',' << r.points << ',' << r.depth << ',' << r.buildMs << ','
                    << 1e6 * r.buildMs / static_cast<double>(r.points) << ',' << r.mapMs << ',' << r.planMs << ',' << r.planStatus
                    << ',' << r.planLength << ',' << r.bytesPerPoint << ',' << r.peakRssMb << '\n';
        }
        if (!pngPath.empty())
        {
            std::vector<PlotSeries> series;
            const Rgb colours[] = {{30, 90, 220}, {220, 90, 30}};
            int k = 0;
            for (const std::string scene : {"shapes 3D", "Perlin 2D 1 km"})
            {
                PlotSeries s{scene + ": build ns per point", colours[k++], {}, {}};
                for (const Row &r : rows)
                    if (r.scene == scene)
                    {
                        s.x.push_back(std::log10(static_cast<double>(r.points)));
                        s.y.push_back(1e6 * r.buildMs / static_cast<double>(r.points));
                    }
                series.push_back(s);
            }
            Image image(900, 520);
            LinePlotOptions options;
            options.title = "Tree build time per point against log10(points): flat means linear";
            options.xLabel = "log10(points)";
            options.yLabel = "ns per point";
            options.yMin = 0.0;
            drawLinePlot(image, 0, 0, 900, 520, options, series);
            image.writePng(pngPath);
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_scale", argc, argv, runBench);
}
