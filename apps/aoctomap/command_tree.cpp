// aoctomap tree: build the adaptive tree of a cloud, report its shape, export it as .bt or a picture.

#include "cli.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/render/image.h"
#include "aoctomap/tree/adaptive_tree.h"
#include "aoctomap/tree/tree_octomap.h"

#include <chrono>
#include <iostream>

namespace aoctomap::cli
{
    namespace
    {
        /// Top view: the points, and the outline of every leaf cell (for 3D, their x-y squares).
        template <int D>
        Image drawTree(const AdaptiveTree<D> &tree, const PointCloud &cloud)
        {
            const Box3 box = cloud.bounds();
            const WorldView view(box, 1600);
            Image image = renderCloudTopView(cloud, view);
            tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
                const auto cell = tree.splitBoundary(leaf);
                image.strokeRect(static_cast<int>(view.px(cell.min()[0])), static_cast<int>(view.py(cell.min()[1])),
                                 static_cast<int>(view.px(cell.max()[0])), static_cast<int>(view.py(cell.max()[1])),
                                 {200, 60, 60});
            });
            return image;
        }

        template <int D>
        int buildTree(const po::variables_map &values, const PointCloud &cloud, const TreeResolution &resolution,
                      StagedOutputs &outputs, const std::string &btPath, const std::string &imagePath)
        {
            const auto start = std::chrono::steady_clock::now();
            const AdaptiveTree<D> tree(cloud, resolution, std::nullopt, values["threads"].as<int>());
            const double buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            if constexpr (D == 3)
                if (!btPath.empty())
                    writeOctomapBt(tree, btPath);
            if (!imagePath.empty())
                drawTree(tree, cloud).writePng(imagePath);
            outputs.commit();
            std::vector<double> origin(tree.origin().data(), tree.origin().data() + D);
            std::cout << JsonObject()
                             .add("points", tree.pointCount())
                             .add("dim", D)
                             .add("depth", tree.depth())
                             .add("leaf_size", tree.leafSize())
                             .add("domain_size", tree.domainSize())
                             .add("origin", origin)
                             .add("leaves", tree.leafCount())
                             .add("nodes", tree.nodes().size())
                             .add("build_ms", buildMs)
                             .add("threads", values["threads"].as<int>())
                             .add("bytes", tree.memoryBytes())
                             .str()
                      << "\n";
            return 0;
        }
    }  // namespace

    int commandTree(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("in", po::value<std::string>()->required(), "input cloud (.xyz .ply .pcd .bt ...)")(
            "depth", po::value<int>(), "tree depth")("mcr", po::value<double>(), "MCR edge p: depth = ceil(log2(L / (k p)))")(
            "k", po::value<double>()->default_value(2.0), "MCR factor k > 1")("leaf", po::value<double>(), "leaf edge in metres")(
            "dim", po::value<int>()->default_value(3), "2 (quadtree, z ignored) or 3 (octree)")(
            "threads", po::value<int>()->default_value(0), "build threads, 0 for every core (the tree is the same)")(
            "out", po::value<std::string>(), "write the tree as an OctoMap .bt (3D)")(
            "image", po::value<std::string>(), "write a PNG top view of the points and leaf cells");
        po::variables_map values;
        if (!parseOptions(
                "tree",
                "--in FILE (--depth D | --mcr P [--k K] | --leaf S) [--dim 2|3] [--threads T] [--out FILE.bt] [--image PNG]",
                args, options, values))
            return 0;
        requireOneOf(values, {"depth", "mcr", "leaf"});
        const int dim = values["dim"].as<int>();
        if (dim != 2 && dim != 3)
            throw UsageError("--dim " + std::to_string(dim) + ": expected 2 or 3");
        atLeast(values, "threads", 0);
        if (values.count("depth"))
            checkedTreeDepth(values["depth"].as<int>(), dim);
        if (values.count("out") && dim != 3)
            throw UsageError("--out writes an OctoMap .bt, which needs --dim 3");
        // Output names are checked, and staged, before the work.
        StagedOutputs outputs;
        const std::string btPath = outputs.stage(values, "out", {".bt"});
        const std::string imagePath = outputs.stage(values, "image", {".png"});
        const TreeResolution resolution = values.count("depth") ? TreeResolution::depth(values["depth"].as<int>())
                                          : values.count("mcr")
                                              ? TreeResolution::mcr(values["mcr"].as<double>(), values["k"].as<double>())
                                              : TreeResolution::leafSize(values["leaf"].as<double>());
        const PointCloud cloud = readPointCloud(values["in"].as<std::string>());
        return dim == 2 ? buildTree<2>(values, cloud, resolution, outputs, btPath, imagePath)
                        : buildTree<3>(values, cloud, resolution, outputs, btPath, imagePath);
    }
}  // namespace aoctomap::cli
