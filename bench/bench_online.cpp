// bench_online: one map update per simulated scan, updateWithScan (free space cleared along the
// rays, hits added, full leaves compacted) against OctoMap's insertPointCloud (ray casting at the
// same leaf size) on the same frames and origins, in the same run.
//
// Scenes: room_scan1.pcd (full data set, AOCTOMAP_DATA_DIR) and the shapes scene of seed 1, each
// scanned by a 32-ring sensor (HDL-32 elevations, 1024 azimuth steps, 30 m, noise 1 cm) moving
// 0.25 m per frame along x through the middle of the scene; a 720-beam planar sensor (270
// degrees) on Perlin map 1 in 2D, at the map's start, turning 0.2 rad per frame (a straight
// track there would soon run into an obstacle). The 3D map starts as the scene's tree (leaves
// of 0.1 m), the 2D one empty (0.25 m leaves; the Perlin cloud fills its obstacles, which no
// sensor sees); OctoMap's starts empty and takes the same frames. Per scene: medians over the frames of
// the scan's points, the update times and their ratio, and the map's points and bytes at the end.
//
// Usage: bench_online [--frames N] [--csv OUT.csv]

#include "bench_common.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/online/scan_update.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/range_sensor.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <octomap/OcTree.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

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
        ScanUpdateResult result;
        std::size_t mapPoints, mapBytes;
    };

    template <int D>
    std::vector<Frame> runScene(const std::string &name, const PointCloud &cloud, double leaf, const RangeSensor<D> &sensor,
                                const Point3 &firstOrigin, const Point3 &step, double yawStep, int frames, double rayAngle)
    {
        const AdaptiveTree<D> world(cloud, TreeResolution::leafSize(leaf));
        // A 3D scan is surfaces, so the map can start as the scan's tree; the Perlin cloud fills
        // its obstacles, which no sensor sees, so a 2D map starts empty, as OctoMap's does.
        AdaptiveTree<D> map(D == 3 ? cloud : PointCloud{}, TreeResolution::leafSize(leaf), world.domain());
        octomap::OcTree octree(leaf);
        ScanUpdateOptions options;
        options.rayAngle = rayAngle;
        std::vector<Frame> out;
        for (int f = 0; f < frames; ++f)
        {
            std::cerr << "\r" << name << ": frame " << f + 1 << "/" << frames << "   " << std::flush;
            const Point3 origin = firstOrigin + f * step;
            const Eigen::Quaterniond heading(Eigen::AngleAxisd(f * yawStep, Eigen::Vector3d::UnitZ()));
            const PointCloud scan = sensor.scan(world, origin, heading, static_cast<std::uint64_t>(f));
            Frame row{name, f, scan.size(), 0, 0, {}, 0, 0};
            row.updateMs = bench::timeMs([&] { row.result = updateWithScan(map, scan, origin, options); });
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

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description flags("options");
        flags.add_options()("frames", po::value<int>()->default_value(30),
                            "frames per scene, 1 or more")("csv", po::value<std::string>(), "write every frame as CSV");
        po::variables_map values;
        if (!cli::parseOptions("bench_online", "[--frames N] [--csv OUT.csv]", args, flags, values))
            return 0;
        const int frames = cli::atLeast(values, "frames", 1);
        const std::string csvPath = values.count("csv") ? values["csv"].as<std::string>() : "";

        std::vector<Frame> rows;
        const double ringSpacing = 1.33 * M_PI / 180;
        const RangeSensor<3> lidar(ringBeams(hdl32Elevations(), 1024), {30, 0.05, 0.01, 1});
        const std::string room = std::string(AOCTOMAP_DATA_DIR) + "/pointclouds/room_scan1.pcd";
        if (std::filesystem::exists(room))
        {
            const PointCloud cloud = readPointCloud(room);
            const Box3 b = cloud.bounds();
            const Point3 centre = (b.min + b.max) / 2;
            for (const Frame &f : runScene<3>("room_scan1 (3D)", cloud, 0.1, lidar, centre - Point3(4, 0, 0), Point3(0.25, 0, 0),
                                              0.0, frames, ringSpacing / 2))
                rows.push_back(f);
        }
        else
            std::cerr << "bench_online: " << room << " is missing: the room scene is skipped\n";
        {
            ShapesSceneOptions options;
            options.seed = 1;
            const PointCloud cloud = generateShapesScene(options);
            for (const Frame &f : runScene<3>("shapes 1 (3D)", cloud, 0.1, lidar, Point3(5, 20, 1.5), Point3(0.25, 0, 0), 0.0,
                                              frames, ringSpacing / 2))
                rows.push_back(f);
        }
        {
            PerlinMapOptions options;
            options.seed = 1;
            const PerlinMap perlin(options);
            const RangeSensor<2> planar(planarBeams(720, 270), {30, 0.1, 0.01, 1});
            const Point3 start = perlin.start();
            for (const Frame &f : runScene<2>("Perlin 1 (2D)", perlin.samplePoints(), 0.25, planar, start, Point3::Zero(), 0.2,
                                              frames, 0.5 * 270.0 / 719 * M_PI / 180))
                rows.push_back(f);
        }

        std::printf("bench_online on %s: one update per scan, medians over %d frames\n\n", bench::machineName().c_str(), frames);
        std::printf(
            "| scene | scan points | update ms | OctoMap insertPointCloud ms | OctoMap / update | cleared | inserted | map "
            "points (last) | map MB (last) |\n|---|---|---|---|---|---|---|---|---|\n");
        for (std::size_t first = 0; first < rows.size();)
        {
            std::size_t end = first;
            std::vector<double> hits, update, octo, ratio, cleared, inserted;
            while (end < rows.size() && rows[end].scene == rows[first].scene)
            {
                const Frame &f = rows[end++];
                hits.push_back(static_cast<double>(f.hits));
                update.push_back(f.updateMs);
                octo.push_back(f.octomapMs);
                ratio.push_back(f.octomapMs / f.updateMs);
                cleared.push_back(static_cast<double>(f.result.cleared));
                inserted.push_back(static_cast<double>(f.result.inserted));
            }
            const Frame &last = rows[end - 1];
            std::printf("| %s | %.0f | %.2f | %.2f | %.1fx | %.0f | %.0f | %zu | %.1f |\n", rows[first].scene.c_str(),
                        bench::median(hits), bench::median(update), bench::median(octo), bench::median(ratio),
                        bench::median(cleared), bench::median(inserted), last.mapPoints,
                        static_cast<double>(last.mapBytes) / 1e6);
            first = end;
        }
        if (!csvPath.empty())
        {
            std::ofstream csv(csvPath);
            csv << "scene,frame,scan_points,update_ms,octomap_ms,cleared,inserted,near_map,outside,compacted_leaves,compacted_points,"
                   "map_points,map_bytes\n";
            for (const Frame &f : rows)
                csv << f.scene << ',' << f.frame << ',' << f.hits << ',' << f.updateMs << ',' << f.octomapMs << ','
                    << f.result.cleared << ',' << f.result.inserted << ',' << f.result.nearMap << ',' << f.result.outsideDomain
                    << ',' << f.result.compactedLeaves << ',' << f.result.compactedPoints << ',' << f.mapPoints << ','
                    << f.mapBytes << '\n';
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_online", argc, argv, runBench);
}
