// bench_plan_3d: JpsPlanner against OMPL's planners on real 3D scans, the shapes scenes and the 2D
// Perlin maps, in a direct race: each planner's solve() under a plain timed termination condition
// (no checking thread), timed with steady_clock, the planners' order rotated from query to query.
//
// Scans and shapes scenes: 20 seeded start-goal pairs each in free space (clearance > r + 0.05 m,
// inside the scan's box), kept only when a reference connects them: A* on a fixed grid of r/2
// cells blocked within r of a point, its path passing the exact check. The robot radius is 0.2 m,
// and 0.05 m on the scans of a desk or an object (smallest horizontal extent under 5 m); the tree
// has leaves of r/2, and JpsPlanner runs with its defaults.
// Perlin maps (perlinS, 200 x 150 m, r = 0.2 m): the map's own start and goal, kept when the
// reference connects them; JpsPlanner as ompl_benchmark_perlin sets it (loadPerlin).
// Every planner gets the same TreeValidityChecker and TreeMotionValidator with that radius.
//
// JpsPlanner, RRTConnect and KPIECE1 (TreeCellProjection, cells of about 4 r) stop at their first
// exact solution (2 s at most): each query's fastest of 3 passes, and apart its first pass (a
// query asked once, which no cache of an earlier pass helps). RRTConnect's path is also
// simplified (simplifyMax), timed apart. RRT* and BIT* run for 1 s, once. Set-up (tree ->
// everything the planner builds) is timed apart from the queries.
//
// Usage: bench_plan_3d [--scenes a,b,...] [--planners JPS,RRTConnect,...] [--jps PARAM=VALUE]...
//                      [--queries N] [--query K] [--passes N] [--csv OUT.csv] [--png OUT.png]
//                      [--replot IN.csv] [--logs DIR]
// --replot prints the table and draws the picture from a CSV of an earlier run. --logs DIR also runs
// harness (a): every query again in ompl::tools::Benchmark (1 s, one run, simplification on), a
// .log per query for ompl_benchmark_statistics and DIR/harness.csv; its table comes second. Its
// times include the harness's floor (a thread per run; bench_ompl_floor measures it). --query K
// --passes N races only query K of each scene, N passes each: a profile of one query.
// Progress on stderr; a table on stdout.

#include "bench_common.h"

#include "aoctomap/grid/grid_mapping.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/ompl/jps_planner.h"
#include "aoctomap/ompl/tree_checkers.h"
#include "aoctomap/ompl/tree_projection.h"
#include "aoctomap/planning/path_check.h"
#include "aoctomap/render/image.h"
#include "aoctomap/render/text.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"
#include "aoctomap/search/astar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace po = boost::program_options;
using namespace aoctomap;

namespace
{
    template <int D>
    struct Scene
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        std::string name, family;
        PointCloud cloud;
        double radius = 0.2;
        double leafSize = 0.1;
        Eigen::AlignedBox<double, D> bounds;
        /// The one query of a Perlin map (its start and goal); unset: seeded pairs in free space.
        std::optional<std::pair<Vector, Vector>> fixedQuery;
        /// JpsPlanner settings of the scene's kind, before any --jps (unset on the scans: defaults).
        std::function<void(ompl_bridge::JpsPlanner<D> &, const AdaptiveTree<D> &)> configureJps;
    };

    const std::vector<std::string> kScans = {
        "room_scan1.pcd", "office1.pcd",      "capture0001.pcd", "capture0002.pcd", "redwood_livingroom_fragment.pcd",
        "frag_115.ply",   "octomap_scan.dat", "geb079.bt"};

    bool isPerlin(const std::string &name)
    {
        return name.rfind("perlin", 0) == 0;
    }

    Scene<3> loadScene(const std::string &name)
    {
        Scene<3> scene;
        scene.name = name;
        if (name.rfind("shapes", 0) == 0)
        {
            ShapesSceneOptions options;
            options.seed = std::stoull(name.substr(6));
            scene.cloud = generateShapesScene(options);
            scene.family = "shapes";
            scene.bounds =
                Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d(options.width, options.depth, options.height));
            return scene;
        }
        scene.cloud = readPointCloud(std::string(AOCTOMAP_DATA_DIR) + "/pointclouds/" + name);
        const Box3 b = scene.cloud.bounds();
        scene.bounds = Eigen::AlignedBox3d(b.min, b.max);
        const Eigen::Vector3d size = scene.bounds.sizes();
        scene.radius = std::min(size.x(), size.y()) < 5 ? 0.05 : 0.2;
        scene.leafSize = scene.radius / 2;
        scene.family = scene.radius == 0.2 ? "building scans" : "desk and object scans";
        return scene;
    }

    /// A Perlin map (200 x 150 m, 0.2 m robot) with its own start and goal, and JpsPlanner set as
    /// ompl_benchmark_perlin sets it (the lengths of docs/benchmarks.md): leaves of 3/8 m, base
    /// cells of 1.5 m partitioned down to 3/16 m, the paper's mapping (inflation 0), polish on the
    /// whole fine grid.
    Scene<2> loadPerlin(const std::string &name)
    {
        PerlinMapOptions options;
        options.seed = std::stoull(name.substr(6));
        const PerlinMap map(options);
        Scene<2> scene;
        scene.name = name;
        scene.family = "perlin 2D";
        scene.cloud = map.samplePoints();
        scene.leafSize = 3.0 / 8;
        scene.bounds = Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));
        scene.fixedQuery.emplace(map.start().head<2>(), map.goal().head<2>());
        scene.configureJps = [](ompl_bridge::JpsPlanner<2> &jps, const AdaptiveTree<2> &tree) {
            jps.setBaseDepth(tree.depth() - 2);
            jps.setMaxRefinements(3);
            jps.setInflation(0);
            jps.setCorridor(std::numeric_limits<double>::infinity());
        };
        return scene;
    }

    /// The reference: a fixed grid of r/2 cells blocked within r of a point, A* between free cells
    /// that start and goal see, and the exact check of the result.
    template <int D>
    class Reference
    {
    public:
        using Vector = Eigen::Matrix<double, D, 1>;
        using Cell = typename OccupancyGrid<D>::Cell;

        Reference(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &bounds, double r)
          : tree_(tree)
          , bounds_(bounds)
          , r_(r)
        {
            grid_ = emptyGridOver<D>(bounds, r / 2);
            mapFixed(tree, r, grid_);
        }

        bool connects(const Vector &start, const Vector &goal)
        {
            const auto a = join(start), b = join(goal);
            if (!a || !b)
                return false;
            SearchOptions options;
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            options.stop = [&] {
                return std::chrono::steady_clock::now() > deadline;
            };
            const SearchResult<D> result = astar_.search(grid_, *a, *b, options);
            if (!result.found())
                return false;
            WorldPath<D> path{start};
            for (const auto &cell : result.path)
                path.push_back(grid_.cellCentre(cell));
            path.push_back(goal);
            return checkPath(tree_, path, r_, bounds_).valid;
        }

    private:
        std::optional<Cell> join(const Vector &p) const
        {
            Cell lo = grid_.cellOf(p), hi = lo;
            for (int axis = 0; axis < D; ++axis)
                --lo[axis], ++hi[axis];
            std::optional<Cell> joined;
            OccupancyGrid<D>::forEachCellIn(lo, hi, [&](const Cell &c) {
                if (!joined && grid_.free(c) && !tree_.anyPointNearSegment(p, grid_.cellCentre(c), r_))
                    joined = c;
            });
            return joined;
        }

        const AdaptiveTree<D> &tree_;
        Eigen::AlignedBox<double, D> bounds_;
        double r_;
        OccupancyGrid<D> grid_;
        AStar<D> astar_;
    };

    struct Run
    {
        std::string scene, family, planner;
        int query = 0;
        bool solved = false;
        double setupMs = 0, timeMs = 0, length = 0, simplifyMs = 0, simplifiedLength = 0;
        /// JpsPlanner's own counts (its Benchmark columns) for the fastest pass.
        std::string expanded, refinements, cells;
        /// The first pass alone (a query asked once): no cache of an earlier pass helps it.
        double firstMs = 0;
    };

    std::vector<std::string> kPlanners = {"JPS", "RRTConnect", "KPIECE1", "RRT*", "BIT*"};
    /// JpsPlanner parameters set with --jps NAME=VALUE (none by default: its defaults are raced).
    std::vector<std::pair<std::string, std::string>> jpsParams;
    /// Passes per query of the planners that stop at their first solution (--passes), and the one
    /// query per scene to race (--query; -1: all). With many passes of one query, a profiler sees
    /// that query alone.
    int kPasses = 3;
    int onlyQuery = -1;
    /// Whether --query leaves this query in the race.
    bool raced(std::size_t query)
    {
        return onlyQuery < 0 || query == static_cast<std::size_t>(onlyQuery);
    }

    template <int D>
    ob::PlannerPtr makePlanner(const std::string &name, const ob::SpaceInformationPtr &si, const ob::StateSpace *space,
                               const Scene<D> &scene, const std::shared_ptr<const AdaptiveTree<D>> &tree)
    {
        if (name == "JPS")
        {
            auto jps = std::make_shared<ompl_bridge::JpsPlanner<D>>(si, tree);  // the radius is the checker's
            if (scene.configureJps)
                scene.configureJps(*jps, *tree);
            for (const auto &[param, value] : jpsParams)
                if (!jps->params().setParam(param, value))
                    throw std::runtime_error("--jps " + param + "=" + value + ": refused");
            return jps;
        }
        if (name == "RRTConnect")
            return std::make_shared<og::RRTConnect>(si);
        if (name == "RRT*")
            return std::make_shared<og::RRTstar>(si);
        if (name == "BIT*")
            return std::make_shared<og::BITstar>(si);
        auto kpiece = std::make_shared<og::KPIECE1>(si);
        int depth = tree->depth();
        while (depth > 0 && tree->cellSize(depth) < 4 * scene.radius)
            --depth;
        kpiece->setProjectionEvaluator(std::make_shared<ompl_bridge::TreeCellProjection<D>>(space, tree, depth));
        return kpiece;
    }

    /// A planner of the race with its own problem definition, set up once per scene.
    struct Entrant
    {
        std::string name;
        ob::PlannerPtr planner;
        ob::ProblemDefinitionPtr pdef;
        double setupMs = 0;
    };

    /// One query for one planner: kPasses passes for those that stop at their first solution (the
    /// fastest kept), one of 1 s for RRT* and BIT*.
    template <int D>
    Run raceQuery(const Scene<D> &scene, Entrant &entrant, const ob::SpaceInformationPtr &si, const ob::ScopedState<> &start,
                  const ob::ScopedState<> &goal, int query)
    {
        const std::string &name = entrant.name;
        Run run;
        run.scene = scene.name;
        run.family = scene.family;
        run.planner = name;
        run.query = query;
        run.setupMs = entrant.setupMs;
        run.timeMs = std::numeric_limits<double>::infinity();
        const bool optimizing = name == "RRT*" || name == "BIT*";
        for (int pass = 0; pass < (optimizing ? 1 : kPasses); ++pass)
        {
            entrant.planner->clear();
            entrant.pdef->clearSolutionPaths();
            entrant.pdef->setStartAndGoalStates(start, goal);
            const auto ptc = ob::timedPlannerTerminationCondition(optimizing ? 1.0 : 2.0);
            const auto began = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = entrant.planner->solve(ptc);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
            if (pass == 0)
                run.firstMs = ms;  // solved or not: what a query asked once costs
            if (status != ob::PlannerStatus::EXACT_SOLUTION || !entrant.pdef->hasExactSolution())
                continue;
            auto path = std::static_pointer_cast<og::PathGeometric>(entrant.pdef->getSolutionPath());
            if (!path->check())
                throw std::runtime_error(scene.name + ": " + name + " returned a path that fails check()");
            run.solved = true;
            if (ms >= run.timeMs)
                continue;
            run.timeMs = ms;
            run.length = path->length();
            if (name == "JPS")
            {
                ob::PlannerData data(si);
                entrant.planner->getPlannerData(data);
                run.expanded = data.properties["expanded INTEGER"];
                run.refinements = data.properties["refinements INTEGER"];
                run.cells = data.properties["cells INTEGER"];
            }
            if (name == "RRTConnect")
            {
                og::PathGeometric simplified(*path);
                og::PathSimplifier simplifier(si);
                run.simplifyMs = bench::timeMs([&] { simplifier.simplifyMax(simplified); });
                run.simplifiedLength = simplified.length();
            }
        }
        return run;
    }

    /// A query's start and goal as states of the race's space.
    template <int D>
    std::pair<ob::ScopedState<>, ob::ScopedState<>>
    scopedQuery(const ob::StateSpacePtr &space, const std::pair<Eigen::Matrix<double, D, 1>, Eigen::Matrix<double, D, 1>> &query)
    {
        ob::ScopedState<> start(space), goal(space);
        for (unsigned a = 0; a < D; ++a)
        {
            start[a] = query.first[a];
            goal[a] = query.second[a];
        }
        return {start, goal};
    }

    /// Harness (a): per query, an ompl::tools::Benchmark of the same planners (order rotated) under
    /// the same checkers, 1 s, one run, OMPL's simplification on; its log goes to logsDir for
    /// ompl_benchmark_statistics, and its runs (time and simplified length as Benchmark recorded
    /// them) to `out`.
    template <int D>
    void benchmarkHarness(const Scene<D> &scene, const ob::SpaceInformationPtr &si, const ob::StateSpace *space,
                          const std::shared_ptr<const AdaptiveTree<D>> &tree,
                          const std::vector<std::pair<Eigen::Matrix<double, D, 1>, Eigen::Matrix<double, D, 1>>> &pairs,
                          const std::string &logsDir, std::vector<Run> &out)
    {
        // No progress sampling (an update period longer than the run), as in ompl_benchmark_perlin.
        const ompl::tools::Benchmark::Request request(1.0, 4096.0, 1, 70.0, false, false, true);
        for (std::size_t q = 0; q < pairs.size(); ++q)
        {
            if (!raced(q))
                continue;
            std::cerr << "\r" << scene.name << ": Benchmark, query " << q + 1 << "/" << pairs.size() << "        " << std::flush;
            og::SimpleSetup ss(si);
            const auto [start, goal] = scopedQuery<D>(si->getStateSpace(), pairs[q]);
            ss.setStartAndGoalStates(start, goal);
            ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
            const std::string name = scene.name + "_q" + std::to_string(q);
            ompl::tools::Benchmark benchmark(ss, name);
            std::vector<std::string> order = kPlanners;
            std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(q % order.size()), order.end());
            for (const std::string &planner : order)
                benchmark.addPlanner(makePlanner<D>(planner, si, space, scene, tree));
            benchmark.benchmark(request);
            benchmark.saveResultsToFile((std::filesystem::path(logsDir) / (name + ".log")).c_str());
            const auto &experiment = benchmark.getRecordedExperimentData();
            for (std::size_t k = 0; k < order.size() && k < experiment.planners.size(); ++k)
                for (const auto &recorded : experiment.planners[k].runs)
                {
                    const auto get = [&](const char *key) {
                        const auto it = recorded.find(key);
                        return it == recorded.end() ? std::string() : it->second;
                    };
                    Run run;
                    run.scene = scene.name;
                    run.family = scene.family;
                    run.planner = order[k];
                    run.query = static_cast<int>(q);
                    run.solved = get("solved BOOLEAN") == "1" && get("approximate solution BOOLEAN") != "1";
                    if (run.solved)
                    {
                        run.timeMs = 1000 * std::stod(get("time REAL"));
                        const std::string simplified = get("simplified solution length REAL");
                        run.length = run.simplifiedLength =
                            std::stod(simplified.empty() ? get("solution length REAL") : simplified);
                    }
                    out.push_back(run);
                }
        }
    }

    template <int D>
    std::vector<Run> raceScene(const Scene<D> &scene, int queries, std::uint64_t seed, const std::string &logsDir,
                               std::vector<Run> &harnessRuns)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        const double r = scene.radius;
        const auto tree =
            std::make_shared<const AdaptiveTree<D>>(scene.cloud, TreeResolution::leafSize(scene.leafSize), scene.bounds);
        auto space = std::make_shared<ob::RealVectorStateSpace>(D);
        ob::RealVectorBounds bounds(D);
        for (unsigned a = 0; a < D; ++a)
        {
            bounds.setLow(a, scene.bounds.min()[a]);
            bounds.setHigh(a, scene.bounds.max()[a]);
        }
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<ompl_bridge::TreeValidityChecker<D>>(si, tree, r));
        si->setMotionValidator(std::make_shared<ompl_bridge::TreeMotionValidator<D>>(si, tree, r));
        si->setup();

        // Queries: free pairs the reference connects.
        Reference<D> reference(*tree, scene.bounds, r);
        std::vector<std::pair<Vector, Vector>> pairs;
        if (scene.fixedQuery)
        {
            if (reference.connects(scene.fixedQuery->first, scene.fixedQuery->second))
                pairs.push_back(*scene.fixedQuery);
        }
        else
        {
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> u(0, 1);
            const auto sample = [&] {
                for (int tries = 0; tries < 100000; ++tries)
                {
                    Vector p;
                    for (int a = 0; a < D; ++a)
                        p[a] = scene.bounds.min()[a] + u(rng) * scene.bounds.sizes()[a];
                    if (!tree->anyPointNear(p, r + 0.05))
                        return p;
                }
                throw std::runtime_error(scene.name + ": no free point found");
            };
            for (int tries = 0; static_cast<int>(pairs.size()) < queries && tries < 20 * queries; ++tries)
            {
                const Vector a = sample(), b = sample();
                if ((a - b).norm() > 0.25 * scene.bounds.sizes().template head<2>().norm() && reference.connects(a, b))
                    pairs.emplace_back(a, b);
            }
        }

        std::vector<Entrant> entrants;
        for (const std::string &name : kPlanners)
        {
            Entrant entrant{name, makePlanner<D>(name, si, space.get(), scene, tree),
                            std::make_shared<ob::ProblemDefinition>(si)};
            entrant.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
            entrant.planner->setProblemDefinition(entrant.pdef);
            entrant.setupMs = bench::timeMs([&] { entrant.planner->setup(); });
            entrants.push_back(std::move(entrant));
        }
        // Query by query, the planners' order rotated from one query to the next; the rows are
        // kept planner by planner.
        std::vector<Run> runs(entrants.size() * pairs.size());
        for (std::size_t q = 0; q < pairs.size(); ++q)
        {
            if (!raced(q))
                continue;
            const auto [start, goal] = scopedQuery<D>(space, pairs[q]);
            for (std::size_t i = 0; i < entrants.size(); ++i)
            {
                const std::size_t k = (q + i) % entrants.size();
                std::cerr << "\r" << scene.name << ": query " << q + 1 << "/" << pairs.size() << ", " << entrants[k].name
                          << "        " << std::flush;
                runs[k * pairs.size() + q] = raceQuery<D>(scene, entrants[k], si, start, goal, static_cast<int>(q));
            }
        }
        std::erase_if(runs, [](const Run &run) { return run.planner.empty(); });  // queries --query skipped
        if (!logsDir.empty())
            benchmarkHarness<D>(scene, si, space.get(), tree, pairs, logsDir, harnessRuns);
        std::cerr << "\r" << scene.name << ": " << pairs.size() << " queries, " << scene.cloud.size() << " points, r = " << r
                  << "                    \n";
        return runs;
    }

    /// Length over the best any planner found for the same query (RRTConnect's simplified path
    /// counted); NaN when unsolved.
    std::map<std::pair<std::string, int>, double> bestLengths(const std::vector<Run> &runs)
    {
        std::map<std::pair<std::string, int>, double> best;
        for (const Run &run : runs)
            if (run.solved)
            {
                const double length = run.planner == "RRTConnect" ? run.simplifiedLength : run.length;
                auto [it, inserted] = best.emplace(std::make_pair(run.scene, run.query), length);
                if (!inserted)
                    it->second = std::min(it->second, length);
            }
        return best;
    }

    struct Box5
    {
        double lo, q1, median, q3, hi;
    };

    Box5 box5(std::vector<double> values)
    {
        return {bench::percentile(values, 0), bench::percentile(values, 0.25), bench::median(values),
                bench::percentile(values, 0.75), bench::percentile(values, 1)};
    }

    /// Per family: time on a log axis and length over the best, a box per planner.
    void writePng(const std::string &path, const std::vector<Run> &runs, const std::vector<std::string> &families)
    {
        const auto best = bestLengths(runs);
        const int panelW = 560, panelH = 300, margin = 60;
        Image image(2 * panelW + 3 * margin, static_cast<int>(families.size()) * (panelH + margin) + margin);
        const std::vector<Rgb> colours{{220, 90, 40}, {40, 110, 200}, {60, 160, 80}, {150, 80, 170}, {120, 120, 120}};
        for (std::size_t f = 0; f < families.size(); ++f)
        {
            const int top = margin + static_cast<int>(f) * (panelH + margin);
            for (int panel = 0; panel < 2; ++panel)
            {
                const int left = margin + panel * (panelW + margin);
                image.strokeRect(left, top, left + panelW, top + panelH, {80, 80, 80});
                const double lo = panel == 0 ? -3 : 1.0, hi = panel == 0 ? 4 : 1.6;  // log10 ms (1 us .. 10 s); length ratio
                const auto y = [&](double v) {
                    return top + panelH - (std::clamp(v, lo, hi) - lo) / (hi - lo) * panelH;
                };
                for (double tick = lo; tick <= hi + 1e-9; tick += panel == 0 ? 1.0 : 0.1)
                {
                    image.drawLine(left, y(tick), left + panelW, y(tick), {225, 225, 225});
                    char label[32];
                    std::snprintf(label, sizeof label, panel == 0 ? "%g ms" : "%.1f", panel == 0 ? std::pow(10.0, tick) : tick);
                    drawText(image, left - 55, y(tick) + 5, label, 12, {60, 60, 60});
                }
                drawText(image, left + 5, top - 10,
                         families[f] + (panel == 0 ? ": query time (first exact solution; RRT*, BIT*: 1 s)"
                                                   : ": length / best (RRTConnect: simplified)"),
                         15, {20, 20, 20});
                for (std::size_t k = 0; k < kPlanners.size(); ++k)
                {
                    std::vector<double> values;
                    for (const Run &run : runs)
                        if (run.family == families[f] && run.planner == kPlanners[k] && run.solved)
                        {
                            const auto it = best.find({run.scene, run.query});
                            const double length = run.planner == "RRTConnect" ? run.simplifiedLength : run.length;
                            values.push_back(panel == 0 ? std::log10(run.timeMs) : length / it->second);
                        }
                    const double x = left + (k + 0.5) * panelW / kPlanners.size();
                    drawText(image, x - 30, top + panelH + 18, kPlanners[k], 13, {20, 20, 20});
                    if (values.empty())
                        continue;
                    const Box5 b = box5(values);
                    image.drawLine(x, y(b.lo), x, y(b.hi), colours[k], 1.5);
                    image.fillRect(static_cast<int>(x - 18), static_cast<int>(y(b.q3)), static_cast<int>(x + 18),
                                   static_cast<int>(y(b.q1)), colours[k]);
                    image.drawLine(x - 18, y(b.median), x + 18, y(b.median), {0, 0, 0}, 2.0);
                }
            }
        }
        image.writePng(path);
    }

    /// The medians per family and planner of `runs`, as a markdown table on stdout.
    void printTable(const std::string &title, const std::vector<Run> &runs, const std::vector<std::string> &families)
    {
        const auto best = bestLengths(runs);
        std::printf("bench_plan_3d on %s: %s, medians per family\n\n", bench::machineName().c_str(), title.c_str());
        std::printf("| family | planner | solved | set-up ms | query ms | first pass ms | + simplify ms | length / best | worst "
                    "|\n");
        std::printf("|---|---|---|---|---|---|---|---|---|\n");
        for (const std::string &family : families)
            for (const std::string &planner : kPlanners)
            {
                std::vector<double> times, firsts, ratios, setups, simplify;
                std::size_t solved = 0, total = 0;
                std::map<std::string, double> setupPerScene;
                for (const Run &run : runs)
                {
                    if (run.family != family || run.planner != planner)
                        continue;
                    ++total;
                    setupPerScene[run.scene] = run.setupMs;
                    if (!run.solved)
                        continue;
                    ++solved;
                    times.push_back(run.timeMs);
                    firsts.push_back(run.firstMs);
                    const double length = planner == "RRTConnect" ? run.simplifiedLength : run.length;
                    ratios.push_back(length / best.at({run.scene, run.query}));
                    simplify.push_back(run.simplifyMs);
                }
                for (const auto &[name, ms] : setupPerScene)
                    setups.push_back(ms);
                std::printf("| %s | %s | %zu/%zu | %.2f | %.3f | %.3f | %s | %.4f | %.4f |\n", family.c_str(), planner.c_str(),
                            solved, total, bench::median(setups), bench::median(times), bench::median(firsts),
                            planner == "RRTConnect" ? std::to_string(bench::median(simplify)).c_str() : "-",
                            bench::median(ratios), ratios.empty() ? 0.0 : *std::max_element(ratios.begin(), ratios.end()));
            }
    }

    void writeCsv(const std::string &path, const std::vector<Run> &runs)
    {
        std::ofstream csv(path);
        csv.precision(12);
        csv << "scene,family,query,planner,solved,setup_ms,time_ms,length,simplify_ms,simplified_length,expanded,refinements,cells,first_ms\n";
        for (const Run &run : runs)
            csv << run.scene << "," << run.family << "," << run.query << "," << run.planner << "," << run.solved << ","
                << run.setupMs << "," << (run.solved ? run.timeMs : 0.0) << "," << run.length << "," << run.simplifyMs << ","
                << run.simplifiedLength << "," << run.expanded << "," << run.refinements << "," << run.cells << ","
                << (run.solved ? run.firstMs : 0.0) << "\n";
    }

    /// The flags (--planners and --jps set kPlanners and jpsParams); with `help` set, --help was
    /// printed and nothing is to run.
    struct Settings
    {
        bool help = false;
        std::vector<std::string> scenes;
        int queries = 20;
        std::string csvPath, pngPath, replotPath, logsDir;
    };

    std::vector<std::string> commaList(const std::string &text)
    {
        std::vector<std::string> names;
        std::stringstream list(text);
        for (std::string name; std::getline(list, name, ',');)
            names.push_back(name);
        return names;
    }

    /// The scenes raced when --scenes is not given, in order.
    std::vector<std::string> defaultScenes()
    {
        std::vector<std::string> scenes = kScans;
        for (int s = 1; s <= 5; ++s)
            scenes.push_back("shapes" + std::to_string(s));
        for (int s = 0; s < 20; ++s)
            scenes.push_back("perlin" + std::to_string(s));
        return scenes;
    }

    /// The seed of a scene's queries: from its place in the default list, so a run of a few
    /// scenes races the queries the full run races (1000 + place, or + 100 + s off that list).
    std::uint64_t querySeed(const std::string &name, std::size_t s)
    {
        const std::vector<std::string> all = defaultScenes();
        const auto place = std::find(all.begin(), all.end(), name);
        return 1000 + (place != all.end() ? static_cast<std::uint64_t>(place - all.begin()) : 100 + s);
    }

    Settings parseSettings(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("scenes", po::value<std::string>(),
                              "comma-separated: files in DATA/pointclouds, shapesS for the shapes scene of seed S, "
                              "perlinS for the Perlin map of seed S (default: the 8 scans, shapes1..shapes5 and "
                              "perlin0..perlin19)")("planners", po::value<std::string>(),
                                                    "comma-separated, of JPS, RRTConnect, KPIECE1, RRT*, BIT* (default: all)")(
            "jps", po::value<std::vector<std::string>>(), "set a JpsPlanner parameter, NAME=VALUE (repeatable)")(
            "queries", po::value<int>()->default_value(20), "start-goal pairs per scene, 1 or more")(
            "query", po::value<int>(), "race only the query of this index (0-based) in each scene")(
            "passes", po::value<int>()->default_value(3), "passes per query of JPS, RRTConnect and KPIECE1 (the fastest kept)")(
            "csv", po::value<std::string>(), "write every run as CSV")(
            "png", po::value<std::string>(), "draw time and length per planner, a panel pair per family")(
            "replot", po::value<std::string>(), "no race: the table and picture from the CSV of an earlier run")(
            "logs", po::value<std::string>(),
            "also race every query in ompl::tools::Benchmark: a .log per query (for ompl_benchmark_statistics) and "
            "harness.csv into this folder, and a second table");
        po::variables_map values;
        Settings settings;
        if (!cli::parseOptions("bench_plan_3d",
                               "[--scenes a,b,...] [--planners JPS,RRTConnect,...] [--jps PARAM=VALUE]... [--queries N] "
                               "[--query K] [--passes N] [--csv OUT.csv] [--png OUT.png] [--replot IN.csv] [--logs DIR]",
                               args, options, values))
        {
            settings.help = true;
            return settings;
        }
        if (values.count("scenes"))
            settings.scenes = commaList(values["scenes"].as<std::string>());
        else
            settings.scenes = defaultScenes();
        for (const std::string &name : settings.scenes)
            for (const std::string kind : {"shapes", "perlin"})
                if (name.rfind(kind, 0) == 0 &&
                    (name.size() == 6 ||
                     !std::all_of(name.begin() + 6, name.end(), [](unsigned char c) { return std::isdigit(c); })))
                    throw cli::UsageError("--scenes " + name + ": expected " + kind + " followed by a seed, such as " + kind +
                                          "1");
        if (values.count("planners"))
        {
            const std::vector<std::string> known = kPlanners;
            kPlanners = commaList(values["planners"].as<std::string>());
            for (const std::string &name : kPlanners)
                if (std::find(known.begin(), known.end(), name) == known.end())
                    throw cli::UsageError("--planners " + name + ": expected JPS, RRTConnect, KPIECE1, RRT* or BIT*");
        }
        if (values.count("jps"))
            for (const std::string &param : values["jps"].as<std::vector<std::string>>())
            {
                const std::size_t equals = param.find('=');
                if (equals == std::string::npos)
                    throw cli::UsageError("--jps " + param + ": expected PARAM=VALUE");
                jpsParams.emplace_back(param.substr(0, equals), param.substr(equals + 1));
            }
        settings.queries = cli::atLeast(values, "queries", 1);
        kPasses = cli::atLeast(values, "passes", 1);
        if (values.count("query"))
        {
            onlyQuery = values["query"].as<int>();
            if (onlyQuery < 0 || onlyQuery >= settings.queries)
                throw cli::UsageError("--query " + std::to_string(onlyQuery) + ": expected 0 to --queries - 1 (" +
                                      std::to_string(settings.queries - 1) + ")");
        }
        if (values.count("csv"))
            settings.csvPath = values["csv"].as<std::string>();
        if (values.count("png"))
            settings.pngPath = values["png"].as<std::string>();
        if (values.count("replot"))
            settings.replotPath = values["replot"].as<std::string>();
        if (values.count("logs"))
        {
            settings.logsDir = values["logs"].as<std::string>();
            std::filesystem::create_directories(settings.logsDir);
        }
        return settings;
    }

    int runBench(const std::vector<std::string> &args)
    {
        ompl::RNG::setSeed(1);  // first OMPL call: runs are reproducible
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        Settings settings = parseSettings(args);
        if (settings.help)
            return 0;
        std::vector<std::string> &scenes = settings.scenes;
        const int queries = settings.queries;
        const std::string &csvPath = settings.csvPath, &pngPath = settings.pngPath, &replotPath = settings.replotPath;

        std::vector<Run> runs, harnessRuns;
        std::vector<std::string> families;
        if (!replotPath.empty())
        {
            // The table and picture again from a CSV this program wrote, without racing.
            std::ifstream in(replotPath);
            std::string line;
            std::getline(in, line);
            while (std::getline(in, line))
            {
                std::vector<std::string> f;
                std::stringstream fields(line);
                for (std::string field; std::getline(fields, field, ',');)
                    f.push_back(field);
                f.resize(14);
                Run run{f[0],
                        f[1],
                        f[3],
                        std::stoi(f[2]),
                        f[4] == "1",
                        std::stod(f[5]),
                        std::stod(f[6]),
                        std::stod(f[7]),
                        std::stod(f[8]),
                        std::stod(f[9]),
                        f[10],
                        f[11],
                        f[12]};
                run.firstMs = f[13].empty() ? run.timeMs : std::stod(f[13]);  // CSVs before the column: the fastest pass
                if (std::find(families.begin(), families.end(), run.family) == families.end())
                    families.push_back(run.family);
                runs.push_back(run);
            }
            scenes.clear();
        }
        for (std::size_t s = 0; s < scenes.size(); ++s)
        {
            const auto race = [&](const auto &scene) {
                if (std::find(families.begin(), families.end(), scene.family) == families.end())
                    families.push_back(scene.family);
                const std::vector<Run> sceneRuns =
                    raceScene(scene, queries, querySeed(scenes[s], s), settings.logsDir, harnessRuns);
                runs.insert(runs.end(), sceneRuns.begin(), sceneRuns.end());
            };
            if (isPerlin(scenes[s]))
                race(loadPerlin(scenes[s]));
            else
                race(loadScene(scenes[s]));
        }

        printTable("direct race", runs, families);
        if (!csvPath.empty())
            writeCsv(csvPath, runs);
        if (!settings.logsDir.empty())
        {
            std::printf("\n");
            printTable("ompl::tools::Benchmark (harness floor included; lengths simplified)", harnessRuns, families);
            writeCsv((std::filesystem::path(settings.logsDir) / "harness.csv").string(), harnessRuns);
        }
        if (!pngPath.empty())
            writePng(pngPath, runs, families);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_plan_3d", argc, argv, runBench);
}
