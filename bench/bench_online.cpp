// bench_online: one map update per simulated scan, updateWithScan (free space cleared along the
// rays, hits added, full leaves compacted) against OctoMap's insertPointCloud (ray casting at the
// same leaf size) on the same frames and origins, in the same run. Then the planning grid over the
// map kept current (PartitionedGrid::update with the scan's changed cells) against a grid made
// afresh over the updated map, the two compared cell for cell: the base grid of the online loop's
// planner (GridPlanner defaults for a radius of 0.45 m, the 0.2 m robot and its 0.25 m margin).
//
// Scenes: room_scan1.pcd (full data set, AOCTOMAP_DATA_DIR) and the shapes scene of seed 1, each
// scanned by a 32-ring sensor (HDL-32 elevations, 1024 azimuth steps, 30 m, noise 1 cm) moving
// 0.25 m per frame along x through the middle of the scene; a 720-beam planar sensor (270
// degrees) on Perlin map 1 in 2D, at the map's start, turning 0.2 rad per frame (a straight
// track there would soon run into an obstacle). The 3D map starts as the scene's tree (leaves
// of 0.1 m), the 2D one empty (0.25 m leaves; the Perlin cloud fills its obstacles, which no
// sensor sees); OctoMap's starts empty and takes the same frames. Per scene: medians over the frames of
// the scan's points, the update times and their ratio, the grid times and their ratio, and the
// map's points and bytes at the end.
//
// --static-room N: instead, the memory of a map that sees the same room N times (at least 100):
// room_scan1's tree updated by N scans of the same sensor swaying by 0.3 m about the room's
// centre; the tree's bytes (AdaptiveTree::memoryBytes, the arrays' capacity) and points every 100
// frames, and the last bytes over those after frame 100. --csv writes them frame by frame.
//
// Usage: bench_online [--frames N] [--static-room N] [--csv OUT.csv]

#include "bench_common.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/online/scan_update.h"
#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/range_sensor.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <octomap/OcTree.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace po = boost::program_options;
using namespace aoctomap;

namespace
{
    struct Frame
    {
        std::string scene;
        int frame;
        std::size_t hits;
        double updateMs, octomapMs;
        double gridUpdateMs, gridBuildMs;
        bool gridEqual;
        ScanUpdateResult result;
        std::size_t mapPoints, mapBytes;
    };

    template <int D>
    std::vector<Frame> runScene(const std::string &name, const PointCloud &cloud, const Box3 &bounds, double leaf,
                                const RangeSensor<D> &sensor, const Point3 &firstOrigin, const Point3 &step, double yawStep,
                                int frames, double rayAngle)
    {
        using Box = Eigen::AlignedBox<double, D>;
        const AdaptiveTree<D> world(cloud, TreeResolution::leafSize(leaf));
        // A 3D scan is surfaces, so the map can start as the scan's tree; the Perlin cloud fills
        // its obstacles, which no sensor sees, so a 2D map starts empty, as OctoMap's does.
        AdaptiveTree<D> map(D == 3 ? cloud : PointCloud{}, TreeResolution::leafSize(leaf), world.domain());
        octomap::OcTree octree(leaf);
        ScanUpdateOptions options;
        options.rayAngle = rayAngle;
        // The online loop planner's base grid, counted once before the first frame.
        constexpr double kRadius = 0.45;
        const Box region(bounds.min.head<D>(), bounds.max.head<D>());
        PartitionedGridOptions gridOptions;
        gridOptions.depth = defaultGridDepths<D>(map, region, gridOptions.mapping, kRadius, gridOptions.maxCells).base;
        gridOptions.inflation = defaultInflation(kRadius, map.cellSize(gridOptions.depth));
        PartitionedGrid<D> kept(map, region, gridOptions);
        kept.update(map, {});
        std::vector<Frame> out;
        for (int f = 0; f < frames; ++f)
        {
            std::cerr << "\r" << name << ": frame " << f + 1 << "/" << frames << "   " << std::flush;
            const Point3 origin = firstOrigin + f * step;
            const Eigen::Quaterniond heading(Eigen::AngleAxisd(f * yawStep, Eigen::Vector3d::UnitZ()));
            const PointCloud scan = sensor.scan(world, origin, heading, static_cast<std::uint64_t>(f));
            Frame row{name, f, scan.size(), 0, 0, 0, 0, false, {}, 0, 0};
            row.updateMs = bench::timeMs([&] { row.result = updateWithScan(map, scan, origin, options); });
            row.gridUpdateMs = bench::timeMs([&] { kept.update(map, Span<const Box3>(row.result.changedCells)); });
            std::optional<PartitionedGrid<D>> fresh;
            row.gridBuildMs = bench::timeMs([&] { fresh.emplace(map, region, gridOptions); });
            row.gridEqual = kept.grid() == fresh->grid();
            octomap::Pointcloud points;
            for (const Point3 &p : scan.points)
                points.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
            const octomap::point3d sensorOrigin(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                                                static_cast<float>(origin.z()));
            row.octomapMs = bench::timeMs([&] { octree.insertPointCloud(points, sensorOrigin); });
            row.mapPoints = map.pointCount();
            row.mapBytes = map.memoryBytes();
            out.push_back(row);
        }
        std::cerr << "\n";
        return out;
    }

    /// The 3D sensor of both modes: HDL-32 elevations, 1024 azimuth steps, 30 m, 1 cm noise.
    RangeSensor<3> ringLidar()
    {
        return RangeSensor<3>(ringBeams(hdl32Elevations(), 1024), {30, 0.05, 0.01, 1});
    }
    /// Its rays widen by half the ring spacing.
    constexpr double kRingSpacing = 1.33 * M_PI / 180;
    const std::string kRoomScan = std::string(AOCTOMAP_DATA_DIR) + "/pointclouds/room_scan1.pcd";

    /// --static-room: a map that keeps seeing the same room must not keep growing.
    int runStaticRoom(int frames, const std::string &csvPath)
    {
        const PointCloud cloud = readPointCloud(kRoomScan);
        const AdaptiveTree<3> world(cloud, TreeResolution::leafSize(0.1));
        AdaptiveTree<3> map(cloud, TreeResolution::leafSize(0.1), world.domain());
        const Box3 b = cloud.bounds();
        const Point3 centre = (b.min + b.max) / 2;
        const RangeSensor<3> lidar = ringLidar();
        ScanUpdateOptions options;
        options.rayAngle = kRingSpacing / 2;
        std::ofstream csv;
        if (!csvPath.empty())
        {
            csv.open(csvPath);
            csv << "frame,map_points,map_bytes,cleared,inserted,compacted_points\n";
        }
        std::printf("bench_online on %s: room_scan1 seen %d times by a sensor swaying by 0.3 m\n\n", bench::machineName().c_str(),
                    frames);
        std::printf("| frames | map points | map MB | MB / MB after 100 frames |\n|---|---|---|---|\n");
        std::size_t bytesAt100 = 0;
        for (int f = 0; f < frames; ++f)
        {
            std::cerr << "\rstatic room: frame " << f + 1 << "/" << frames << "   " << std::flush;
            const Point3 origin = centre + Point3(0.3 * std::sin(f * 0.1), 0.3 * std::cos(f * 0.13), 0);
            const ScanUpdateResult result = updateWithScan(
                map, lidar.scan(world, origin, Eigen::Quaterniond::Identity(), static_cast<std::uint64_t>(f)), origin, options);
            if (csv)
                csv << f + 1 << ',' << map.pointCount() << ',' << map.memoryBytes() << ',' << result.cleared << ','
                    << result.inserted << ',' << result.compactedPoints << '\n';
            if (f + 1 == 100)
                bytesAt100 = map.memoryBytes();
            if ((f + 1) % 100 == 0)
                std::printf("| %d | %zu | %.1f | %.2f |\n", f + 1, map.pointCount(), static_cast<double>(map.memoryBytes()) / 1e6,
                            static_cast<double>(map.memoryBytes()) / static_cast<double>(bytesAt100));
        }
        std::cerr << "\n";
        return 0;
    }

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description flags("options");
        flags.add_options()("frames", po::value<int>()->default_value(30), "frames per scene, 1 or more")(
            "static-room", po::value<int>(), "instead: the map's bytes over this many scans of the same room (100 or more)")(
            "csv", po::value<std::string>(), "write every frame as CSV");
        po::variables_map values;
        if (!cli::parseOptions("bench_online", "[--frames N] [--static-room N] [--csv OUT.csv]", args, flags, values))
            return 0;
        const int frames = cli::atLeast(values, "frames", 1);
        const std::string csvPath = values.count("csv") ? values["csv"].as<std::string>() : "";
        if (values.count("static-room"))
            return runStaticRoom(cli::atLeast(values, "static-room", 100), csvPath);

        std::vector<Frame> rows;
        const RangeSensor<3> lidar = ringLidar();
        if (std::filesystem::exists(kRoomScan))
        {
            const PointCloud cloud = readPointCloud(kRoomScan);
            const Box3 b = cloud.bounds();
            const Point3 centre = (b.min + b.max) / 2;
            for (const Frame &f : runScene<3>("room_scan1 (3D)", cloud, b, 0.1, lidar, centre - Point3(4, 0, 0),
                                              Point3(0.25, 0, 0), 0.0, frames, kRingSpacing / 2))
                rows.push_back(f);
        }
        else
            std::cerr << "bench_online: " << kRoomScan << " is missing: the room scene is skipped\n";
        {
            ShapesSceneOptions options;
            options.seed = 1;
            const PointCloud cloud = generateShapesScene(options);
            const Box3 box{Point3::Zero(), Point3(options.width, options.depth, options.height)};
            for (const Frame &f : runScene<3>("shapes 1 (3D)", cloud, box, 0.1, lidar, Point3(5, 20, 1.5), Point3(0.25, 0, 0),
                                              0.0, frames, kRingSpacing / 2))
                rows.push_back(f);
        }
        {
            PerlinMapOptions options;
            options.seed = 1;
            const PerlinMap perlin(options);
            const RangeSensor<2> planar(planarBeams(720, 270), {30, 0.1, 0.01, 1});
            const Point3 start = perlin.start();
            for (const Frame &f : runScene<2>("Perlin 1 (2D)", perlin.samplePoints(), perlin.bounds(), 0.25, planar, start,
                                              Point3::Zero(), 0.2, frames, 0.5 * 270.0 / 719 * M_PI / 180))
                rows.push_back(f);
        }

        std::printf("bench_online on %s: one update per scan, medians over %d frames\n\n", bench::machineName().c_str(), frames);
        std::printf(
            "| scene | scan points | update ms | OctoMap insertPointCloud ms | OctoMap / update | grid update ms | new grid ms "
            "| new / update | grids equal | cleared | inserted | map points (last) | map MB (last) |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (std::size_t first = 0; first < rows.size();)
        {
            std::size_t end = first;
            std::vector<double> hits, update, octo, ratio, gridUpdate, gridBuild, gridRatio, cleared, inserted;
            std::size_t equal = 0;
            while (end < rows.size() && rows[end].scene == rows[first].scene)
            {
                const Frame &f = rows[end++];
                hits.push_back(static_cast<double>(f.hits));
                update.push_back(f.updateMs);
                octo.push_back(f.octomapMs);
                ratio.push_back(f.octomapMs / f.updateMs);
                gridUpdate.push_back(f.gridUpdateMs);
                gridBuild.push_back(f.gridBuildMs);
                gridRatio.push_back(f.gridBuildMs / f.gridUpdateMs);
                equal += f.gridEqual ? 1 : 0;
                cleared.push_back(static_cast<double>(f.result.cleared));
                inserted.push_back(static_cast<double>(f.result.inserted));
            }
            const Frame &last = rows[end - 1];
            std::printf("| %s | %.0f | %.2f | %.2f | %.1fx | %.2f | %.2f | %.1fx | %zu/%zu | %.0f | %.0f | %zu | %.1f |\n",
                        rows[first].scene.c_str(), bench::median(hits), bench::median(update), bench::median(octo),
                        bench::median(ratio), bench::median(gridUpdate), bench::median(gridBuild), bench::median(gridRatio),
                        equal, end - first, bench::median(cleared), bench::median(inserted), last.mapPoints,
                        static_cast<double>(last.mapBytes) / 1e6);
            first = end;
        }
        if (!csvPath.empty())
        {
            std::ofstream csv(csvPath);
            csv << "scene,frame,scan_points,update_ms,octomap_ms,grid_update_ms,grid_build_ms,grids_equal,cleared,inserted,near_map,outside,compacted_leaves,compacted_points,"
                   "map_points,map_bytes\n";
            for (const Frame &f : rows)
                csv << f.scene << ',' << f.frame << ',' << f.hits << ',' << f.updateMs << ',' << f.octomapMs << ','
                    << f.gridUpdateMs << ',' << f.gridBuildMs << ',' << (f.gridEqual ? 1 : 0) << ',' << f.result.cleared << ','
                    << f.result.inserted << ',' << f.result.nearMap << ',' << f.result.outsideDomain << ','
                    << f.result.compactedLeaves << ',' << f.result.compactedPoints << ',' << f.mapPoints << ',' << f.mapBytes
                    << '\n';
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_online", argc, argv, runBench);
}
