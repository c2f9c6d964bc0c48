// The README's downsampling example: a real scan through the paper's Algorithm 3 at depth 7, the
// kept points and their hull meshes written out, and the voxel grid at the same retention beside
// it. Usage: downsample_scan [CLOUD] [OUT_DIR]

#include <aoctomap/downsampling/baselines.h>
#include <aoctomap/downsampling/hull_downsampling.h>
#include <aoctomap/io/mesh_io.h>
#include <aoctomap/io/point_cloud_io.h>

#include "cli.h"

#include <iostream>
#include <string>
#include <vector>

namespace
{
    namespace po = boost::program_options;

    int run(const std::vector<std::string> &args)
    {
        po::options_description flags("options");
        flags.add_options()("cloud", po::value<std::string>()->default_value(AOCTOMAP_DATA_DIR "/pointclouds/room_scan1.pcd"),
                            "the scan (.xyz .ply .pcd .bt ...)")("out-dir", po::value<std::string>()->default_value("."),
                                                                 "where downsampled.pcd and hulls.ply are written");
        po::variables_map values;
        if (!aoctomap::cli::parseOptions("downsample_scan", "[CLOUD] [OUT_DIR]", args, flags, values, {"cloud", "out-dir"}))
            return 0;
        const std::string in = values["cloud"].as<std::string>();
        const std::string out = values["out-dir"].as<std::string>();
        const aoctomap::PointCloud cloud = aoctomap::readPointCloud(in);

        const aoctomap::AdaptiveTree<3> tree(cloud, aoctomap::TreeResolution::depth(7));
        aoctomap::HullDownsampleOptions options;
        options.meshes = true;  // also the hull surface of each leaf's kept points
        const aoctomap::HullDownsampleResult hull = aoctomap::hullDownsample(tree, options);
        const aoctomap::PointCloud kept = aoctomap::selectPoints(cloud, hull.kept);  // input points only
        aoctomap::writePointCloud(out + "/downsampled.pcd", kept);
        aoctomap::writeMesh(out + "/hulls.ply", hull.mesh);

        // The baseline: one centroid per voxel, voxels of 0.1 m on the world grid.
        const aoctomap::PointCloud voxels =
            aoctomap::voxelGridDownsample(aoctomap::AdaptiveTree<3>(cloud, aoctomap::TreeResolution::leafSize(0.1)), cloud);
        const aoctomap::CloudDistances hullError = aoctomap::cloudDistances(cloud, kept);
        const aoctomap::CloudDistances voxelError = aoctomap::cloudDistances(cloud, voxels);

        std::cout << in << ": " << cloud.size() << " points\n"
                  << "hull, depth 7: " << kept.size() << " kept, " << hull.mesh.triangles.size() << " mesh triangles, Chamfer "
                  << hullError.chamfer << " m, Hausdorff " << hullError.hausdorff << " m\n"
                  << "voxel grid 0.1 m: " << voxels.size() << " points, Chamfer " << voxelError.chamfer << " m, Hausdorff "
                  << voxelError.hausdorff << " m\n";
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return aoctomap::cli::runProgram("downsample_scan", argc, argv, run);
}
