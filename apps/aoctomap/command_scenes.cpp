// aoctomap perlin / shapes: the seeded scenes of the paper's experiments, as clouds and pictures.

#include "cli.h"
#include "pictures.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/render/image.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <iostream>

namespace aoctomap::cli
{
    int commandPerlin(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("seed", po::value<std::uint64_t>()->required(),
                              "map seed")("width", po::value<double>()->default_value(200), "map width in metres")(
            "height", po::value<double>()->default_value(150), "map height in metres")(
            "points", po::value<std::size_t>(), "number of obstacle points (default 1.2 million; --small: 35 thousand)")(
            "small", "the paper's 35-thousand-point variant")("out", po::value<std::string>()->required(),
                                                              "output cloud (.xyz .ply .pcd)")("image", po::value<std::string>(),
                                                                                               "write a PNG picture of the map");
        po::variables_map values;
        if (!parseOptions("perlin", "--seed S [--width W --height H] [--points N | --small] --out FILE [--image PNG]", args,
                          options, values))
            return 0;
        const std::uint64_t seed = values["seed"].as<std::uint64_t>();
        PerlinMapOptions mapOptions = values.count("small") ? PerlinMap::small(seed) : PerlinMapOptions{};
        mapOptions.seed = seed;
        mapOptions.width = values["width"].as<double>();
        mapOptions.height = values["height"].as<double>();
        if (values.count("points"))
            mapOptions.points = values["points"].as<std::size_t>();
        const std::string out = values["out"].as<std::string>();
        cloudFormatFromPath(out);  // a bad extension fails before the work, not after
        StagedOutputs outputs;
        const std::string outPath = outputs.stage(values, "out");
        const std::string imagePath = outputs.stage(values, "image", {".png"});

        const PerlinMap map(mapOptions);
        const PointCloud cloud = map.samplePoints();
        writePointCloud(outPath, cloud);
        if (!imagePath.empty())
            drawPerlinMap(map, cloud, WorldView(map.bounds(), kPictureSide)).writePng(imagePath);
        outputs.commit();
        const Point3 start = map.start(), goal = map.goal();
        std::cout << JsonObject()
                         .add("seed", static_cast<long long>(seed))
                         .add("width", mapOptions.width)
                         .add("height", mapOptions.height)
                         .add("points", cloud.size())
                         .add("threshold", map.threshold())
                         .add("start", std::vector<double>{start.x(), start.y()})
                         .add("goal", std::vector<double>{goal.x(), goal.y()})
                         .add("out", out)
                         .str()
                  << "\n";
        return 0;
    }

    int commandShapes(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("seed", po::value<std::uint64_t>()->required(),
                              "scene seed")("out", po::value<std::string>()->required(), "output cloud (.xyz .ply .pcd)")(
            "image", po::value<std::string>(), "write a PNG top view coloured by height");
        po::variables_map values;
        if (!parseOptions("shapes", "--seed S --out FILE [--image PNG]", args, options, values))
            return 0;
        ShapesSceneOptions sceneOptions;
        sceneOptions.seed = values["seed"].as<std::uint64_t>();
        const std::string out = values["out"].as<std::string>();
        cloudFormatFromPath(out);  // a bad extension fails before the work, not after
        StagedOutputs outputs;
        const std::string outPath = outputs.stage(values, "out");
        const std::string imagePath = outputs.stage(values, "image", {".png"});
        const PointCloud cloud = generateShapesScene(sceneOptions);
        writePointCloud(outPath, cloud);
        if (!imagePath.empty())
            renderCloudTopView(cloud, WorldView(cloud.bounds(), kPictureSide)).writePng(imagePath);
        outputs.commit();
        const Box3 box = cloud.bounds();
        std::cout << JsonObject()
                         .add("seed", static_cast<long long>(sceneOptions.seed))
                         .add("points", cloud.size())
                         .add("min", std::vector<double>{box.min.x(), box.min.y(), box.min.z()})
                         .add("max", std::vector<double>{box.max.x(), box.max.y(), box.max.z()})
                         .add("out", out)
                         .str()
                  << "\n";
        return 0;
    }
}  // namespace aoctomap::cli
