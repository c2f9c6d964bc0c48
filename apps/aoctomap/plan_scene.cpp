#include "plan_scene.h"

#include "cli.h"

#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <charconv>

namespace aoctomap::cli
{
    namespace
    {
        std::uint64_t parseSeed(const std::string &scene, const std::string &text)
        {
            std::uint64_t seed = 0;
            const auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
            if (text.empty() || error != std::errc() || ptr != text.data() + text.size())
                throw UsageError("--scene " + scene + ": the seed must be a non-negative integer, got '" + text + "'");
            return seed;
        }
    }  // namespace

    PlanScene loadPlanScene(const std::optional<std::string> &cloudPath, const std::optional<std::string> &scene,
                            std::optional<int> dim)
    {
        if (dim && *dim != 2 && *dim != 3)
            throw UsageError("--dim must be 2 or 3, not " + std::to_string(*dim));
        PlanScene plan;
        if (cloudPath)
        {
            plan.cloud = readPointCloud(*cloudPath);
            if (plan.cloud.empty())
                throw UsageError("--cloud " + *cloudPath + " holds no points");
            plan.region = plan.cloud.bounds();
            plan.dim = dim.value_or(3);
            return plan;
        }
        const std::size_t colon = scene->find(':');
        const std::string kind = scene->substr(0, colon);
        if (colon == std::string::npos || (kind != "perlin" && kind != "shapes"))
            throw UsageError("--scene must be perlin:SEED or shapes:SEED, not '" + *scene + "'");
        const std::uint64_t seed = parseSeed(*scene, scene->substr(colon + 1));
        if (kind == "perlin")
        {
            if (dim && *dim != 2)
                throw UsageError("--scene perlin is a 2D map: --dim must be 2");
            PerlinMapOptions options;
            options.seed = seed;
            plan.perlin.emplace(options);
            plan.cloud = plan.perlin->samplePoints();
            plan.region = plan.perlin->bounds();
            plan.start = plan.perlin->start();
            plan.goal = plan.perlin->goal();
            plan.dim = 2;
            return plan;
        }
        ShapesSceneOptions options;
        options.seed = seed;
        plan.cloud = generateShapesScene(options);
        plan.region.extend(Point3::Zero());
        plan.region.extend(Point3(options.width, options.depth, options.height));
        plan.dim = dim.value_or(3);
        return plan;
    }

    Point3 parsePoint(const std::string &flag, const std::string &text, int dim)
    {
        const std::vector<double> values = parseNumberList(flag, text);
        if (static_cast<int>(values.size()) != dim)
            throw UsageError("--" + flag + " needs " + std::to_string(dim) + " comma-separated coordinates for a " +
                             std::to_string(dim) + "D plan, got '" + text + "'");
        return Point3(values[0], values[1], dim == 3 ? values[2] : 0.0);
    }
}  // namespace aoctomap::cli
