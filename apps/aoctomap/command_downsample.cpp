// aoctomap downsample: the hull method (the paper's Algorithm 3) or a baseline on a cloud file.

#include "cli.h"

#include "aoctomap/downsampling/baselines.h"
#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/io/mesh_io.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/render/mesh_view.h"

#include <chrono>
#include <cmath>
#include <iostream>

namespace aoctomap::cli
{
    namespace
    {
        struct Downsampled
        {
            PointCloud cloud;
            TriangleMesh mesh;
            int depth = 0;
            double leafSize = 0;
        };

        template <int D>
        Downsampled run(const po::variables_map &values, const PointCloud &cloud, const std::string &method,
                        const TreeResolution &resolution)
        {
            Downsampled out;
            if (method == "random")
            {
                const double ratio = values["ratio"].as<double>();
                const auto keep = static_cast<std::size_t>(std::llround(ratio * static_cast<double>(cloud.size())));
                out.cloud = selectPoints(cloud, randomSample(cloud.size(), keep, values["seed"].as<std::uint64_t>()));
                return out;
            }
            const AdaptiveTree<D> tree(cloud, resolution);
            out.depth = tree.depth();
            out.leafSize = tree.leafSize();
            if (method == "voxel")
            {
                out.cloud = voxelGridDownsample(tree, cloud);
                return out;
            }
            HullDownsampleOptions options;
            options.threads = values["threads"].as<int>();
            // A 3D picture shows the hull surfaces, so --image asks for them too.
            options.meshes = values.count("mesh") > 0 || (D == 3 && values.count("image") > 0);
            HullDownsampleResult result = hullDownsample(tree, options);
            out.cloud = selectPoints(cloud, result.kept);
            out.mesh = std::move(result.mesh);
            return out;
        }
    }  // namespace

    int commandDownsample(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("in", po::value<std::string>()->required(), "input cloud (.xyz .ply .pcd .bt ...)")(
            "out", po::value<std::string>()->required(), "output cloud (.xyz .ply .pcd)")("depth", po::value<int>(),
                                                                                          "tree depth of the leaves (default 7)")(
            "leaf", po::value<double>(), "leaf edge in metres")("method", po::value<std::string>()->default_value("hull"),
                                                                "hull (Algorithm 3), voxel (centroid per leaf) or random")(
            "ratio", po::value<double>(), "random: the fraction of points to keep, in [0, 1]")(
            "seed", po::value<std::uint64_t>()->default_value(1),
            "random: the seed")("threads", po::value<int>()->default_value(0), "hull: worker threads, 0 for every core")(
            "dim", po::value<int>()->default_value(3), "2 (quadtree, z ignored by the tree) or 3 (octree)")(
            "mesh", po::value<std::string>(), "hull, 3D: write the hull surface of each leaf's kept points (.ply or .off)")(
            "image", po::value<std::string>(), "PNG: the hull surfaces (hull, 3D) or a top view of the kept points");
        po::variables_map values;
        if (!parseOptions("downsample",
                          "--in FILE --out FILE [--depth D | --leaf S] [--method hull|voxel|random] [--ratio R] "
                          "[--threads T] [--dim 2|3] [--mesh OUT.ply] [--image PNG]",
                          args, options, values))
            return 0;
        const std::string method = values["method"].as<std::string>();
        if (method != "hull" && method != "voxel" && method != "random")
            throw UsageError("--method " + method + ": expected hull, voxel or random");
        if (values.count("depth") && values.count("leaf"))
            throw UsageError("give --depth or --leaf, not both");
        if (method == "random")
        {
            if (!values.count("ratio"))
                throw UsageError("--method random needs --ratio R (the fraction to keep)");
            const double ratio = values["ratio"].as<double>();
            if (!(ratio >= 0 && ratio <= 1))
                throw UsageError("--ratio " + shortestNumber(ratio) + ": expected a fraction in [0, 1]");
            if (values.count("depth") || values.count("leaf"))
                throw UsageError("--method random takes no --depth or --leaf");
        }
        else if (values.count("ratio"))
            throw UsageError("--ratio is for --method random; hull and voxel keep what their leaves give");
        const int dim = values["dim"].as<int>();
        if (dim != 2 && dim != 3)
            throw UsageError("--dim " + std::to_string(dim) + ": expected 2 or 3");
        if (values.count("mesh") && (method != "hull" || dim != 3))
            throw UsageError("--mesh writes hull surfaces: it needs --method hull and --dim 3");
        atLeast(values, "threads", 0);
        const TreeResolution resolution =
            values.count("leaf")
                ? TreeResolution::leafSize(values["leaf"].as<double>())
                : TreeResolution::depth(checkedTreeDepth(values.count("depth") ? values["depth"].as<int>() : 7, dim));
        // Fail on a bad output name before the work is done.
        StagedOutputs outputs;
        cloudFormatFromPath(values["out"].as<std::string>());
        const std::string outPath = outputs.stage(values, "out");
        const std::string meshPath = outputs.stage(values, "mesh");
        const std::string imagePath = outputs.stage(values, "image", {".png"});

        const PointCloud cloud = readPointCloud(values["in"].as<std::string>());
        const auto start = std::chrono::steady_clock::now();
        const Downsampled result =
            dim == 2 ? run<2>(values, cloud, method, resolution) : run<3>(values, cloud, method, resolution);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        writePointCloud(outPath, result.cloud);
        if (!meshPath.empty())
            writeMesh(meshPath, result.mesh);
        if (!imagePath.empty())
        {
            const Image image = !result.mesh.triangles.empty()
                                    ? renderMeshView(result.mesh)
                                    : renderCloudTopView(result.cloud, WorldView(result.cloud.bounds(), 1600));
            image.writePng(imagePath);
        }
        outputs.commit();

        JsonObject json;
        json.add("method", method)
            .add("in", cloud.size())
            .add("out", result.cloud.size())
            .add("retention", cloud.empty() ? 0.0 : static_cast<double>(result.cloud.size()) / static_cast<double>(cloud.size()))
            .add("time_ms", ms);
        if (method != "random")
            json.add("depth", result.depth).add("leaf_size", result.leafSize);
        if (values.count("mesh"))
            json.add("triangles", result.mesh.triangles.size());
        std::cout << json.str() << "\n";
        return 0;
    }
}  // namespace aoctomap::cli
