// PCL's own VoxelGrid (pcl::VoxelGrid<pcl::PointXYZ>) beside the library's voxel-grid centroid
// filter, on the same clouds at the same voxel edge: the seeded Perlin subsets of
// bench_downsampling at the edge that matches the hull method's retention, and the real scans at
// 5 cm. Times are medians, the cloud already in each library's own type (PCL gets float32 points,
// as PointXYZ has them, so a point on a voxel face may bin differently: the counts are printed).
// Built only with -DAOCTOMAP_BENCH_PCL=ON (needs libpcl-dev). Usage: bench_pcl_voxel [--repeats N]

#include "bench_common.h"

#include "aoctomap/downsampling/baselines.h"
#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/perlin_map.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace aoctomap;
namespace po = boost::program_options;

namespace
{
    template <int D>
    void compare(const std::string &name, const PointCloud &cloud, double edge, int repeats)
    {
        pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
        input->reserve(cloud.size());
        for (const Point3 &p : cloud.points)
            input->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
        std::vector<double> ours, theirs;
        std::size_t ourCount = 0, theirCount = 0;
        for (int r = 0; r < repeats; ++r)
        {
            ours.push_back(bench::timeMs(
                [&] { ourCount = voxelGridDownsample(AdaptiveTree<D>(cloud, TreeResolution::leafSize(edge)), cloud).size(); }));
            theirs.push_back(bench::timeMs([&] {
                pcl::VoxelGrid<pcl::PointXYZ> filter;
                filter.setInputCloud(input);
                filter.setLeafSize(static_cast<float>(edge), static_cast<float>(edge), static_cast<float>(edge));
                pcl::PointCloud<pcl::PointXYZ> output;
                filter.filter(output);
                theirCount = output.size();
            }));
        }
        const double a = bench::median(ours), b = bench::median(theirs);
        std::printf("%-34s %9zu %8.4f | %9zu %9.2f | %9zu %9.2f | %6.2fx\n", name.c_str(), cloud.size(), edge, ourCount, a,
                    theirCount, b, b / a);
        std::fflush(stdout);
    }

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("repeats", po::value<int>()->default_value(7),
                              "timed runs per cloud and library (medians), 1 or more");
        po::variables_map values;
        if (!cli::parseOptions("bench_pcl_voxel", "[--repeats N]", args, options, values))
            return 0;
        const int repeats = cli::atLeast(values, "repeats", 1);
        std::cout << "machine: " << bench::machineName() << "\n";
        std::printf("%-34s %9s %8s | %9s %9s | %9s %9s | %7s\n", "cloud", "points", "edge m", "ours out", "ours ms", "PCL out",
                    "PCL ms", "PCL/ours");
        const PointCloud perlin = PerlinMap(PerlinMapOptions{}).samplePoints();
        for (std::size_t n = 100000; n <= 900000; n += 200000)
        {
            const PointCloud cloud = selectPoints(perlin, randomSample(perlin.size(), n, n));
            const std::size_t kept = hullDownsample(AdaptiveTree<2>(cloud, TreeResolution::depth(7))).kept.size();
            compare<2>("perlin " + std::to_string(n / 1000) + "k (hull's retention)", cloud, voxelEdgeForCount<2>(cloud, kept),
                       repeats);
        }
        for (const char *file : {"room_scan1.pcd", "office1.pcd", "capture0001.pcd", "octomap_scan.dat"})
        {
            const std::string path = std::string(AOCTOMAP_DATA_DIR) + "/pointclouds/" + file;
            if (std::filesystem::exists(path))
                compare<3>(file, readPointCloud(path), 0.05, repeats);
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_pcl_voxel", argc, argv, runBench);
}
