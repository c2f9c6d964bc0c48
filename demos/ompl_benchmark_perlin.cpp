// ompl::tools::Benchmark on Perlin maps and on the 3D shapes scene: JpsPlanner against RRTConnect,
// RRT*, PRM, BIT* and KPIECE1 under the same validity checker and exact motion validator (a
// disc/sphere robot of radius 0.2 m). Writes one OMPL .log per problem into DIR
// (ompl_benchmark_statistics turns them into a database), prints a summary per scene kind
// (success, median time, median simplified length per planner), writes it as CSV and as PNGs.
// Usage: ompl_benchmark_perlin [--maps N] [--seed0 S] [--shapes K] [--time T] [--runs R]
//        [--corridor C] --out DIR   (K shapes scenes, seeds 1..K; 0 leaves the 3D part out)

#include <aoctomap/detail/statistics.h>
#include <aoctomap/ompl/jps_planner.h>
#include <aoctomap/ompl/tree_checkers.h>
#include <aoctomap/ompl/tree_projection.h>
#include <aoctomap/render/image.h>
#include <aoctomap/render/text.h>
#include <aoctomap/scenes/perlin_map.h>
#include <aoctomap/scenes/shapes_scene.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace po = boost::program_options;
using namespace aoctomap;

namespace
{
    constexpr double kCell = 3.0, kRadius = 0.2;

    struct Tally
    {
        int runs = 0, solved = 0;
        std::vector<double> times, lengths;
    };

    using aoctomap::detail::median;

    /// Benchmark prefixes the planners' names with "geometric_".
    std::string shownName(const std::string &name)
    {
        const auto cut = name.find('_');
        return cut == std::string::npos ? name : name.substr(cut + 1);
    }

    void writeChart(const std::string &path, const std::string &title, const std::vector<std::string> &names,
                    const std::map<std::string, Tally> &tallies)
    {
        const int rowHeight = 44, left = 170, width = 1200;
        Image image(width, 90 + rowHeight * static_cast<int>(names.size()));
        drawText(image, 20, 30, title + ", robot radius 0.2 m (bar: success %; text: median time and length)", 18, {20, 20, 20});
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            const Tally &t = tallies.at(names[i]);
            const int y = 60 + rowHeight * static_cast<int>(i);
            const double rate = t.runs ? static_cast<double>(t.solved) / t.runs : 0;
            const std::string shown = shownName(names[i]);
            drawText(image, left - 10, y + 26, shown, 18, {20, 20, 20}, TextAlign::Right);
            image.fillRect(left, y + 8, left + static_cast<int>(rate * 500), y + rowHeight - 8,
                           shown == "JPS" ? Rgb{30, 90, 220} : Rgb{150, 150, 160});
            char text[160];
            std::snprintf(text, sizeof text, "%d/%d   %.2f ms   %.1f m", t.solved, t.runs, 1000 * median(t.times),
                          median(t.lengths));
            drawText(image, left + 520, y + 26, text, 18, {20, 20, 20});
        }
        image.writePng(path);
    }

    /// One problem for the Benchmark: the tree, the box the states live in, start and goal, and how
    /// coarse JpsPlanner's base cells and KPIECE1's projection cells are (tree depths).
    template <int D>
    struct Problem
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        std::string name;
        std::shared_ptr<const AdaptiveTree<D>> tree;
        Eigen::AlignedBox<double, D> bounds;
        Vector start, goal;
        int jpsBaseDepth = 0, jpsRefinements = 3, projectionDepth = 0;
    };

    /// Runs JpsPlanner, RRTConnect, RRT*, PRM, BIT* and KPIECE1 on `problem` under the same checkers,
    /// writes OUT/NAME.log and returns what Benchmark recorded.
    template <int D>
    ompl::tools::Benchmark::CompleteExperiment benchmarkProblem(const Problem<D> &problem, double corridor, std::size_t rotation,
                                                                const ompl::tools::Benchmark::Request &request,
                                                                const std::string &out)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(D);
        ob::RealVectorBounds bounds(D);
        for (int a = 0; a < D; ++a)
        {
            bounds.setLow(static_cast<unsigned>(a), problem.bounds.min()[a]);
            bounds.setHigh(static_cast<unsigned>(a), problem.bounds.max()[a]);
        }
        space->setBounds(bounds);
        og::SimpleSetup ss(space);
        const auto si = ss.getSpaceInformation();
        ss.setStateValidityChecker(std::make_shared<ompl_bridge::TreeValidityChecker<D>>(si, problem.tree, kRadius));
        si->setMotionValidator(std::make_shared<ompl_bridge::TreeMotionValidator<D>>(si, problem.tree, kRadius));
        ob::ScopedState<> start(space), goal(space);
        for (unsigned a = 0; a < D; ++a)
        {
            start[a] = problem.start[a];
            goal[a] = problem.goal[a];
        }
        ss.setStartAndGoalStates(start, goal);

        ompl::tools::Benchmark benchmark(ss, problem.name);
        auto jps = std::make_shared<ompl_bridge::JpsPlanner<D>>(si, problem.tree);
        jps->setBaseDepth(problem.jpsBaseDepth);
        jps->setMaxRefinements(problem.jpsRefinements);
        jps->setInflation(0);  // the paper's mapping, as in `aoctomap experiment`
        jps->setCorridor(corridor);
        auto kpiece = std::make_shared<og::KPIECE1>(si);
        kpiece->setProjectionEvaluator(
            std::make_shared<ompl_bridge::TreeCellProjection<D>>(space.get(), problem.tree, problem.projectionDepth));
        std::vector<ob::PlannerPtr> planners{jps,
                                             std::make_shared<og::RRTConnect>(si),
                                             std::make_shared<og::RRTstar>(si),
                                             std::make_shared<og::PRM>(si),
                                             std::make_shared<og::BITstar>(si),
                                             kpiece};
        // The order rotates from problem to problem. Whichever planner runs first in a Benchmark
        // pays for it in OMPL 1.5: two identical JpsPlanners, one run each on the 17 solvable
        // Perlin maps of 20, take a median 1.55 ms first and 1.43 ms second (over 5 repeats;
        // 0.05-0.17 ms apart in each), as much as the whole race against RRTConnect.
        std::rotate(planners.begin(), planners.begin() + static_cast<std::ptrdiff_t>(rotation % planners.size()), planners.end());
        for (const ob::PlannerPtr &planner : planners)
            benchmark.addPlanner(planner);
        benchmark.benchmark(request);
        benchmark.saveResultsToFile((std::filesystem::path(out) / (problem.name + ".log")).c_str());
        return benchmark.getRecordedExperimentData();
    }

    /// Adds the runs of `experiment` to the tallies (names in first-seen order) and, per planner,
    /// the length of its first exact solution to `firstLengths`.
    void tally(const ompl::tools::Benchmark::CompleteExperiment &experiment, std::vector<std::string> &names,
               std::map<std::string, Tally> &tallies, std::map<std::string, double> &firstLengths)
    {
        for (const auto &planner : experiment.planners)
        {
            if (std::find(names.begin(), names.end(), planner.name) == names.end())
                names.push_back(planner.name);
            Tally &t = tallies[planner.name];
            for (const auto &run : planner.runs)
            {
                ++t.runs;
                const auto get = [&](const char *key) {
                    const auto it = run.find(key);
                    return it == run.end() ? std::string() : it->second;
                };
                if (get("solved BOOLEAN") != "1" || get("approximate solution BOOLEAN") == "1")
                    continue;
                ++t.solved;
                t.times.push_back(std::stod(get("time REAL")));
                const std::string simplified = get("simplified solution length REAL");
                t.lengths.push_back(std::stod(simplified.empty() ? get("solution length REAL") : simplified));
                firstLengths.emplace(shownName(planner.name), t.lengths.back());
            }
        }
    }

    /// Prints the summary table and appends its rows to the CSV.
    void report(const std::string &scene, const std::vector<std::string> &names, const std::map<std::string, Tally> &tallies,
                std::ofstream &csv)
    {
        std::cout << "| planner | solved | median time (ms) | median length (m) |\n|---|---|---|---|\n";
        for (const std::string &name : names)
        {
            const Tally &t = tallies.at(name);
            std::printf("| %s | %d/%d | %.2f | %.1f |\n", shownName(name).c_str(), t.solved, t.runs, 1000 * median(t.times),
                        median(t.lengths));
            csv << scene << "," << name << "," << t.runs << "," << t.solved << "," << median(t.times) << "," << median(t.lengths)
                << "\n";
        }
        std::fflush(stdout);
    }

    /// The free point nearest to `target` on a lattice of `step` around it: no point of the tree
    /// within the robot radius plus one step, inside `bounds` by as much.
    Eigen::Vector3d freePointNear(const AdaptiveTree<3> &tree, const Eigen::AlignedBox3d &bounds, const Eigen::Vector3d &target,
                                  double step)
    {
        const double keep = kRadius + step;
        for (int ring = 0; ring < 64; ++ring)
        {
            std::optional<Eigen::Vector3d> best;
            for (int i = -ring; i <= ring; ++i)
                for (int j = -ring; j <= ring; ++j)
                    for (int k = -ring; k <= ring; ++k)
                    {
                        if (std::max({std::abs(i), std::abs(j), std::abs(k)}) != ring)
                            continue;
                        const Eigen::Vector3d p = target + step * Eigen::Vector3d(i, j, k);
                        const bool inside =
                            (p.array() - keep >= bounds.min().array()).all() && (p.array() + keep <= bounds.max().array()).all();
                        if (inside && !tree.anyPointNear(p, keep) && (!best || (p - target).norm() < (*best - target).norm()))
                            best = p;
                    }
            if (best)
                return *best;
        }
        throw std::runtime_error("no free point near the requested start or goal");
    }

    const char *const kUsage = "[--maps N] [--seed0 S] [--shapes K] [--time T] [--runs R] [--corridor C] --out DIR";

    struct Settings
    {
        bool help = false;
        int maps = 0, shapes = 0;
        std::uint64_t seed0 = 0;
        unsigned runs = 0;
        double time = 0;
        /// JpsPlanner's polish corridor in base cells: by default the whole fine grid, which reaches
        /// the neck of map 19's shortest route (the library's default corridor of 2 cells leaves
        /// that map 3.9% longer than RRT*); 0: off, OMPL's simplification then does all.
        double corridor = INFINITY;
        std::string out;
    };

    Settings parseSettings(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("maps", po::value<int>()->default_value(10), "Perlin maps, seeds S..S+N-1, 1 or more")(
            "seed0", po::value<int>()->default_value(0), "the first Perlin map's seed S, 0 or more")(
            "shapes", po::value<int>()->default_value(1), "shapes scenes, seeds 1..K; 0 leaves the 3D part out")(
            "time", po::value<double>()->default_value(1.0), "seconds per planner and run, > 0")(
            "runs", po::value<int>()->default_value(1), "runs per planner and problem, 1 or more")(
            "corridor", po::value<double>()->default_value(std::numeric_limits<double>::infinity(), "inf"),
            "JpsPlanner's polish corridor in base cells, >= 0 (inf: the whole fine grid; 0: off)")(
            "out", po::value<std::string>()->required(), "directory for the .log files, summary.csv and the PNGs");
        po::variables_map values;
        Settings settings;
        if (!cli::parseOptions("ompl_benchmark_perlin", kUsage, args, options, values))
        {
            settings.help = true;
            return settings;
        }
        settings.maps = cli::atLeast(values, "maps", 1);
        settings.seed0 = static_cast<std::uint64_t>(cli::atLeast(values, "seed0", 0));
        settings.shapes = cli::atLeast(values, "shapes", 0);
        settings.time = values["time"].as<double>();
        if (!(settings.time > 0) || !std::isfinite(settings.time))
            throw cli::UsageError("--time " + std::to_string(settings.time) + ": expected a number of seconds > 0");
        settings.runs = static_cast<unsigned>(cli::atLeast(values, "runs", 1));
        settings.corridor = values["corridor"].as<double>();
        if (!(settings.corridor >= 0))
            throw cli::UsageError("--corridor " + std::to_string(settings.corridor) + ": expected a number >= 0 or inf");
        settings.out = values["out"].as<std::string>();
        return settings;
    }

    /// The Perlin maps of seeds seed0 .. seed0 + maps - 1: their table, the length race and the
    /// chart. Opens the summary CSV (after the runs) and writes the maps' rows to it.
    void benchmarkPerlinMaps(const Settings &settings, const ompl::tools::Benchmark::Request &request, std::ofstream &csv)
    {
        const int maps = settings.maps;
        const std::uint64_t seed0 = settings.seed0;
        const double corridor = settings.corridor;
        const std::string &out = settings.out;
        std::vector<std::string> names;
        std::map<std::string, Tally> tallies;
        // Per map, the first run's length of each planner that solved it: the length race.
        std::vector<std::map<std::string, double>> mapLengths(static_cast<std::size_t>(maps));
        for (int m = 0; m < maps; ++m)
        {
            PerlinMapOptions options;
            options.seed = seed0 + static_cast<std::uint64_t>(m);
            const PerlinMap map(options);
            Problem<2> problem;
            problem.name = "perlin_" + std::to_string(options.seed);
            problem.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));
            problem.tree =
                std::make_shared<const AdaptiveTree<2>>(map.samplePoints(), TreeResolution::leafSize(kCell / 8), problem.bounds);
            problem.start = map.start().head<2>();
            problem.goal = map.goal().head<2>();
            // 1.5 m cells, partition down to 3/16 m. With the 3 m cells of `aoctomap experiment` the
            // coarse grid closes necks of the shortest route on 5 of these 17 maps, and the path
            // found instead is 5-48% longer; at 1.5 m, 1 map.
            problem.jpsBaseDepth = problem.tree->depth() - 2;
            problem.projectionDepth = problem.tree->depth() - 3;
            tally(benchmarkProblem(problem, corridor, static_cast<std::size_t>(m), request, out), names, tallies,
                  mapLengths[static_cast<std::size_t>(m)]);
            std::cerr << "\rmaps " << m + 1 << "/" << maps << std::flush;
        }
        std::cerr << "\n";
        csv.open(std::filesystem::path(out) / "summary.csv");
        csv << "scene,planner,runs,solved,median_time_s,median_length_m\n";
        report("perlin", names, tallies, csv);
        // JPS against the better of RRT* and BIT* after the full time, map by map.
        std::vector<double> ratios;
        int within = 0, worstMap = -1;
        double worst = 0;
        for (std::size_t m = 0; m < mapLengths.size(); ++m)
        {
            const auto &lengths = mapLengths[m];
            const auto jps = lengths.find("JPS"), rrt = lengths.find("RRTstar"), bit = lengths.find("kBITstar");
            if (jps == lengths.end() || (rrt == lengths.end() && bit == lengths.end()))
                continue;
            const double best =
                std::min(rrt == lengths.end() ? INFINITY : rrt->second, bit == lengths.end() ? INFINITY : bit->second);
            ratios.push_back(jps->second / best);
            within += ratios.back() <= 1.025;
            if (ratios.back() > worst)
            {
                worst = ratios.back();
                worstMap = static_cast<int>(seed0 + m);
            }
        }
        if (!ratios.empty())
            std::printf("JPS length within 2.5%% of the better of RRT* and BIT* on %d of %zu maps; ratio median %.3f, worst %.3f "
                        "(seed %d)\n",
                        within, ratios.size(), median(ratios), worst, worstMap);
        writeChart((std::filesystem::path(out) / "summary.png").string(), "Perlin maps: " + std::to_string(maps), names, tallies);
    }

    /// The shapes scenes of seeds 1..shapes: their table (its rows appended to the CSV) and chart.
    void benchmarkShapesScenes(const Settings &settings, const ompl::tools::Benchmark::Request &request, std::ofstream &csv)
    {
        const int shapes = settings.shapes;
        const double corridor = settings.corridor;
        const std::string &out = settings.out;
        // The 3D part: the shapes scene (arches, helices, cylinders, cuboids over 40 x 40 x 10 m), from
        // near one floor corner to near the opposite one at 1.5 m.
        std::vector<std::string> names3;
        std::map<std::string, Tally> tallies3;
        for (int k = 0; k < shapes; ++k)
        {
            ShapesSceneOptions options;
            options.seed = static_cast<std::uint64_t>(k + 1);
            Problem<3> problem;
            problem.name = "shapes_" + std::to_string(options.seed);
            problem.bounds =
                Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(options.width, options.depth, options.height));
            problem.tree = std::make_shared<const AdaptiveTree<3>>(generateShapesScene(options), TreeResolution::leafSize(0.25),
                                                                   problem.bounds);
            problem.start = freePointNear(*problem.tree, problem.bounds, Eigen::Vector3d(2, 2, 1.5), 0.25);
            problem.goal =
                freePointNear(*problem.tree, problem.bounds, Eigen::Vector3d(options.width - 2, options.depth - 2, 1.5), 0.25);
            // 1 m cells, partition and polish down to the 0.25 m leaves.
            problem.jpsBaseDepth = problem.tree->depth() - 2;
            problem.jpsRefinements = 2;
            problem.projectionDepth = problem.tree->depth() - 2;
            std::map<std::string, double> lengths;
            tally(benchmarkProblem(problem, corridor, static_cast<std::size_t>(k), request, out), names3, tallies3, lengths);
            std::cerr << "\rshapes scenes " << k + 1 << "/" << shapes << std::flush;
        }
        if (shapes > 0)
        {
            std::cerr << "\n";
            std::cout << "\nshapes scene (3D), " << shapes << " scene(s):\n";
            report("shapes", names3, tallies3, csv);
            writeChart((std::filesystem::path(out) / "summary_shapes.png").string(),
                       "Shapes scenes (3D): " + std::to_string(shapes), names3, tallies3);
        }
    }

    int runDemo(const std::vector<std::string> &args)
    {
        ompl::RNG::setSeed(1);  // first OMPL call: reproducible sampling planners
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const Settings settings = parseSettings(args);
        if (settings.help)
            return 0;
        std::filesystem::create_directories(settings.out);
        // No progress sampling (an update period longer than the run): OMPL 1.5 samples BIT*'s vertex
        // count from another thread without a lock, which crashes now and then in its
        // nearest-neighbour structure. Final results are unaffected.
        const ompl::tools::Benchmark::Request request(settings.time, 4096.0, settings.runs, 10.0 * settings.time + 60.0, false,
                                                      false, true);
        std::ofstream csv;
        benchmarkPerlinMaps(settings, request, csv);
        benchmarkShapesScenes(settings, request, csv);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("ompl_benchmark_perlin", argc, argv, runDemo);
}
