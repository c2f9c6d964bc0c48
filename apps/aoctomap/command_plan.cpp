// aoctomap plan: one query of the planning pipeline (tree -> grid -> JPS -> dynamic partition ->
// shortcut -> check against the points) on a cloud or a built-in scene.

#include "cli.h"
#include "pictures.h"
#include "plan_scene.h"

#include <chrono>
#include <fstream>
#include <iostream>

namespace aoctomap::cli
{
    namespace
    {
        void writePathCsv(const std::string &path, const std::vector<std::vector<double>> &vertices, int dim)
        {
            std::ofstream out(path);
            if (!out)
                throw std::runtime_error("cannot write " + path);
            out << (dim == 3 ? "x,y,z\n" : "x,y\n");
            for (const auto &v : vertices)
            {
                for (int axis = 0; axis < dim; ++axis)
                    out << (axis ? "," : "") << shortestNumber(v[static_cast<std::size_t>(axis)]);
                out << "\n";
            }
            if (!out.flush())
                throw std::runtime_error("cannot write " + path);
        }

        template <int D>
        int planOn(const PlanScene &scene, const po::variables_map &values)
        {
            // The flags were checked before the scene was loaded (checkPlanFlags).
            const int levels = values["refine"].as<int>();
            if (!scene.start || !scene.goal)
                throw UsageError("this scene has no default start and goal: give --start and --goal");

            GridPlannerOptions options;
            options.grid.mapping = values["mapping"].as<std::string>() == "fixed" ? GridMapping::Fixed : GridMapping::Adaptive;
            // On the Perlin maps the obstacles are samples about 0.1 m apart: a radius of 0.2 m makes
            // them solid, and the paper maps the grid from the points alone.
            options.radius = values.count("radius") ? values["radius"].as<double>() : scene.perlin ? 0.2 : 0.0;
            if (values.count("inflation"))
                options.grid.inflation = values["inflation"].as<double>();
            else if (scene.perlin)
                options.grid.inflation = 0.0;
            options.maxRefinements = levels;
            options.shortcut = !values.count("no-shortcut");
            options.corridorCells = values["corridor"].as<double>();
            options.anyAngleRoute = values.count("any-angle") > 0;
            options.heuristicWeight = values["heuristic-weight"].as<double>();
            options.detourTolerance = values["detour-tolerance"].as<double>();
            options.timeLimit = values["time-limit"].as<double>();
            options.grid.maxCells = static_cast<std::size_t>(values["max-cells"].as<double>());
            if (!values.count("radius") && !scene.perlin)
                std::cerr << "aoctomap plan: warning: no --radius given; paths may pass arbitrarily close to the points "
                             "(radius 0)\n";
            const auto buildStart = std::chrono::steady_clock::now();
            std::optional<AdaptiveTree<D>> tree;
            if (values.count("cell"))
            {
                CellSetup<D> setup = treeForCell<D>(scene.cloud, scene.region, values["cell"].as<double>(), levels);
                tree.emplace(std::move(setup.tree));
                options.grid.depth = setup.baseDepth;
            }
            else
            {
                // The MCR rule fixes the tree's leaves (<= k p); refinement may cut them virtually
                // down to cells of p.
                const double p = values["mcr"].as<double>();
                tree.emplace(scene.cloud, TreeResolution::mcr(p, values["k"].as<double>()));
                options.minCellSize = p;
            }
            const double buildMs =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - buildStart).count();
            // A start or goal that cannot be is answered from the tree, before any grid is built.
            std::optional<GridPlanner<D>> planner;
            PlanResult<D> result;
            const Eigen::AlignedBox<double, D> region = toBox<D>(scene.region);
            if (std::string problem = endpointProblem<D>(*tree, region, toVector<D>(*scene.start), options.radius);
                !problem.empty())
                result.status = PlanStatus::InvalidStart, result.message = "the start " + problem;
            else if (problem = endpointProblem<D>(*tree, region, toVector<D>(*scene.goal), options.radius); !problem.empty())
                result.status = PlanStatus::InvalidGoal, result.message = "the goal " + problem;
            else
            {
                planner.emplace(*tree, toBox<D>(scene.region), options);
                // The time limit counts from the tree's build: the query gets what the tree and
                // the grids left of it.
                const auto deadline = buildStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(options.timeLimit));
                result = planner->plan(toVector<D>(*scene.start), toVector<D>(*scene.goal),
                                       [&] { return std::chrono::steady_clock::now() > deadline; });
            }

            StagedOutputs outputs;
            if (values.count("path"))
            {
                std::vector<std::vector<double>> vertices;
                for (const auto &v : result.path)
                    vertices.emplace_back(v.data(), v.data() + D);
                writePathCsv(outputs.stage(values, "path"), vertices, D);
            }
            if (values.count("image"))
            {
                if constexpr (D == 3)
                    planPicture3d(scene.cloud, scene.region, result.gridPath, result.path, *scene.start, *scene.goal)
                        .writePng(outputs.stage(values, "image", {".png"}));
                else
                {
                    const WorldView view(scene.region, kPictureSide);
                    Image image =
                        scene.perlin ? drawPerlinMap(*scene.perlin, scene.cloud, view) : renderCloudTopView(scene.cloud, view);
                    if (planner)
                        shadeGrid(image, view, planner->lastGrid().grid(), {230, 120, 60}, 0.25);
                    drawPath<D>(image, view, result.gridPath, {240, 150, 30}, 2.0);
                    drawPath<D>(image, view, result.path, {30, 90, 220}, 3.0);
                    drawEndpoints(image, view, scene.start->x(), scene.start->y(), scene.goal->x(), scene.goal->y());
                    image.writePng(outputs.stage(values, "image", {".png"}));
                }
            }
            outputs.commit();
            JsonObject json;
            json.add("status", planStatusName(result.status));
            if (result.found())
                json.add("length", result.length).add("grid_length", result.gridLength);
            else
                json.addNull("length").addNull("grid_length");
            json.add("time_ms", result.timeMs)
                .add("refinements", result.refinements)
                .add("polished", result.polished)
                .add("detour", result.detour)
                .add("any_angle_route", result.anyAngleRoute)
                .add("cells", result.cells)
                .add("cell_size", result.cellSize)
                .add("refined_units", result.refinedUnits)
                .add("expanded", result.expanded)
                .add("waypoints", result.path.size())
                .add("points", scene.cloud.size())
                .add("dim", D)
                .add("tree_ms", buildMs)
                .add("grid_ms", planner ? planner->baseGridMs() : 0.0)
                .add("message", result.message);
            std::cout << json.str() << "\n";
            return 0;
        }
        /// The flags that do not depend on the scene, checked before it is loaded (a Perlin map
        /// takes a while to generate).
        void checkPlanFlags(const po::variables_map &values)
        {
            const int levels = values["refine"].as<int>();
            if (levels < 0 || levels > 12)
                throw UsageError("--refine must lie in 0..12, not " + std::to_string(levels));
            const std::string mapping = values["mapping"].as<std::string>();
            if (mapping != "fixed" && mapping != "adaptive")
                throw UsageError("--mapping must be fixed or adaptive, not '" + mapping + "'");
            const auto requireNonNegative = [&](const char *flag) {
                if (values.count(flag) && (!(values[flag].as<double>() >= 0) || !std::isfinite(values[flag].as<double>())))
                    throw UsageError(std::string("--") + flag + " must be finite and >= 0");
            };
            requireNonNegative("radius");
            requireNonNegative("inflation");
            if (values.count("cell") && (!(values["cell"].as<double>() > 0) || !std::isfinite(values["cell"].as<double>())))
                throw UsageError("--cell must be finite and > 0");
            if (!(values["max-cells"].as<double>() >= 1 && values["max-cells"].as<double>() <= 1e12))
                throw UsageError("--max-cells must lie in 1 .. 1e12");
            if (const double w = values["heuristic-weight"].as<double>(); !(w >= 1) || !std::isfinite(w))
                throw UsageError("--heuristic-weight must be finite and >= 1");
            if (const double t = values["detour-tolerance"].as<double>(); !(t >= 0) || !std::isfinite(t))
                throw UsageError("--detour-tolerance must be finite and >= 0");
            if (!(values["time-limit"].as<double>() > 0))
                throw UsageError("--time-limit must be > 0 seconds");
            if (!(values["corridor"].as<double>() >= 0))
                throw UsageError("--corridor must be >= 0 base cells (0: no polish, inf: the whole fine grid), not " +
                                 std::to_string(values["corridor"].as<double>()));
            if (values.count("start") != values.count("goal"))
                throw UsageError("give both --start and --goal, or neither");
        }
    }  // namespace

    int commandPlan(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("cloud", po::value<std::string>(), "point cloud file (.xyz .ply .pcd .bt)")(
            "scene", po::value<std::string>(), "perlin:SEED (2D, 200 x 150 m) or shapes:SEED (3D)")(
            "dim", po::value<int>(), "2 or 3 (default: 2 for perlin, else 3)")("start", po::value<std::string>(),
                                                                               "x,y[,z] (default on perlin: the map's start)")(
            "goal", po::value<std::string>(), "x,y[,z] (default on perlin: the map's goal)")("cell", po::value<double>(),
                                                                                             "base grid cell edge in metres")(
            "mcr", po::value<double>(), "minimum controllable region p: tree leaves <= k p, cells >= p")(
            "k", po::value<double>()->default_value(2.0),
            "MCR factor k > 1")("mapping", po::value<std::string>()->default_value("adaptive"), "fixed or adaptive")(
            "refine", po::value<int>()->default_value(3), "levels of dynamic partition below the base cell (0: off)")(
            "radius", po::value<double>(),
            "robot radius in metres: paths keep more than this from every point "
            "(default 0.2 on perlin, whose samples lie 0.1 m apart, else 0)")(
            "inflation", po::value<double>(),
            "how far the grid grows obstacles (default: the radius less half a base cell, which keeps every free cell's "
            "centre clear; perlin: 0, the paper's mapping)")(
            "time-limit", po::value<double>()->default_value(10.0),
            "seconds for the tree, the grids and the query (partition and polish included)")(
            "max-cells", po::value<double>()->default_value(16777216.0),
            "cell budget of every grid (the base grid is refused over it; refinement and polish stop at it)")(
            "no-shortcut", "keep the path through the cell centres")(
            "corridor", po::value<double>()->default_value(2.0),
            "polish: JPS again on the finest level within this many base cells of the path (0: off, inf: the whole grid)")(
            "any-angle", "polish also along the route of an any-angle search (Lazy Theta*) on the grid")(
            "heuristic-weight", po::value<double>()->default_value(1.0),
            "order the searches by g + w h: 1 is optimal, w > 1 finds a grid path within w of it, sooner")(
            "detour-tolerance", po::value<double>()->default_value(0.0),
            "before the search, take a path through one waypoint at most this fraction longer than the straight line "
            "(so than any path); 0: off")("path", po::value<std::string>(), "write the path as CSV (x,y[,z] per waypoint)")(
            "image", po::value<std::string>(),
            "write a PNG with the paths: a top view (2D: with the grid), in 3D over a side view");
        po::variables_map values;
        if (!parseOptions(
                "plan",
                "(--cloud FILE | --scene perlin:SEED | --scene shapes:SEED) [--start x,y[,z] --goal x,y[,z]] "
                "(--cell S | --mcr P [--k K]) [--mapping fixed|adaptive] [--refine N] [--radius R] [--inflation I] "
                "[--time-limit SEC] [--max-cells N] [--no-shortcut] [--corridor C] [--any-angle] [--heuristic-weight W] "
                "[--detour-tolerance T] [--path OUT.csv] [--image OUT.png]",
                args, options, values))
            return 0;
        requireOneOf(values, {"cloud", "scene"});
        requireOneOf(values, {"cell", "mcr"});
        checkPlanFlags(values);
        const auto optional = [&](const char *name) {
            return values.count(name) ? std::optional<std::string>(values[name].as<std::string>()) : std::nullopt;
        };
        PlanScene scene = loadPlanScene(optional("cloud"), optional("scene"),
                                        values.count("dim") ? std::optional<int>(values["dim"].as<int>()) : std::nullopt);
        if (values.count("start"))
        {
            scene.start = parsePoint("start", values["start"].as<std::string>(), scene.dim);
            scene.goal = parsePoint("goal", values["goal"].as<std::string>(), scene.dim);
        }
        return scene.dim == 2 ? planOn<2>(scene, values) : planOn<3>(scene, values);
    }
}  // namespace aoctomap::cli
