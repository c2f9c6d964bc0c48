// aoctomap perlin / shapes: the seeded scenes of the paper's experiments, as clouds and pictures.

#include "cli.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/render/image.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <iostream>

namespace aoctomap::cli
{
    namespace
    {
        constexpr int pictureSide = 1600;

        /// Obstacle area in light grey, the sample points dark on top, start green, goal red.
        Image drawPerlinMap(const PerlinMap &map, const PointCloud &cloud)
        {
            const WorldView view(map.bounds(), pictureSide);
            Image image(view.width(), view.height());
            const Box3 b = map.bounds();
            for (int py = 0; py < image.height(); ++py)
                for (int px = 0; px < image.width(); ++px)
                {
                    const double wx = view.worldX(px + 0.5), wy = view.worldY(py + 0.5);
                    if (wx < b.min.x() || wy < b.min.y() || wx > b.max.x() || wy > b.max.y())
                        image.set(px, py, {250, 250, 250});
                    else if (map.isObstacle(wx, wy))
                        image.set(px, py, {214, 218, 224});
                }
            for (const Point3 &p : cloud.points)
                image.blend(static_cast<int>(view.px(p.x())), static_cast<int>(view.py(p.y())), {40, 48, 60}, 0.35);
            const Point3 start = map.start(), goal = map.goal();
            image.fillCircle(view.px(start.x()), view.py(start.y()), 7, {30, 160, 60});
            image.fillCircle(view.px(goal.x()), view.py(goal.y()), 7, {210, 40, 40});
            return image;
        }
    }  // namespace

    int commandPerlin(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("seed", po::value<std::uint64_t>()->required(), "map seed")(
            "width", po::value<double>()->default_value(200), "map width in metres")(
            "height", po::value<double>()->default_value(150), "map height in metres")(
            "points", po::value<std::size_t>(), "number of obstacle points (default 1.2 million; --small: 35 thousand)")(
            "small", "the paper's 35-thousand-point variant")(
            "out", po::value<std::string>()->required(), "output cloud (.xyz .ply .pcd)")(
            "image", po::value<std::string>(), "write a PNG picture of the map");
        po::variables_map values;
        if (!parseOptions("perlin", "--seed S [--width W --height H] [--points N | --small] --out FILE [--image PNG]",
                          args, options, values))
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

        const PerlinMap map(mapOptions);
        const PointCloud cloud = map.samplePoints();
        writePointCloud(out, cloud);
        if (values.count("image"))
            drawPerlinMap(map, cloud).writePng(values["image"].as<std::string>());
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
        options.add_options()("seed", po::value<std::uint64_t>()->required(), "scene seed")(
            "out", po::value<std::string>()->required(), "output cloud (.xyz .ply .pcd)")(
            "image", po::value<std::string>(), "write a PNG top view coloured by height");
        po::variables_map values;
        if (!parseOptions("shapes", "--seed S --out FILE [--image PNG]", args, options, values))
            return 0;
        ShapesSceneOptions sceneOptions;
        sceneOptions.seed = values["seed"].as<std::uint64_t>();
        const std::string out = values["out"].as<std::string>();
        cloudFormatFromPath(out);  // a bad extension fails before the work, not after
        const PointCloud cloud = generateShapesScene(sceneOptions);
        writePointCloud(out, cloud);
        if (values.count("image"))
            renderCloudTopView(cloud, WorldView(cloud.bounds(), pictureSide)).writePng(values["image"].as<std::string>());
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
