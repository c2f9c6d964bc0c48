// ompl::tools::Benchmark on Perlin maps: JpsPlanner against RRTConnect, RRT*, PRM, BIT* and KPIECE1
// under the same validity checker and exact motion validator (a disc robot of radius 0.2 m).
// Writes one OMPL .log per map into DIR (ompl_benchmark_statistics turns them into a database),
// prints a summary (success, median time, median simplified length per planner), writes it as CSV
// and as a PNG.
// Usage: ompl_benchmark_perlin [--maps N] [--seed0 S] [--time T] [--runs R] --out DIR

#include <aoctomap/ompl/jps_planner.h>
#include <aoctomap/ompl/tree_checkers.h>
#include <aoctomap/ompl/tree_projection.h>
#include <aoctomap/render/image.h>
#include <aoctomap/render/text.h>
#include <aoctomap/scenes/perlin_map.h>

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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace aoctomap;

namespace
{
    constexpr double kCell = 3.0, kRadius = 0.2;

    struct Tally
    {
        int runs = 0, solved = 0;
        std::vector<double> times, lengths;
    };

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    }

    std::string argument(int argc, char **argv, const std::string &flag, const std::string &fallback)
    {
        for (int i = 1; i + 1 < argc; ++i)
            if (argv[i] == flag)
                return argv[i + 1];
        return fallback;
    }

    /// Benchmark prefixes the planners' names with "geometric_".
    std::string shownName(const std::string &name)
    {
        const auto cut = name.find('_');
        return cut == std::string::npos ? name : name.substr(cut + 1);
    }

    void writeChart(const std::string &path, const std::vector<std::string> &names, const std::map<std::string, Tally> &tallies,
                    int maps)
    {
        const int rowHeight = 44, left = 170, width = 1200;
        Image image(width, 90 + rowHeight * static_cast<int>(names.size()));
        drawText(image, 20, 30, "Perlin maps: " + std::to_string(maps) + ", robot radius 0.2 m (bar: success %; text: median time and length)",
                 18, {20, 20, 20});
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
            std::snprintf(text, sizeof text, "%d/%d   %.2f ms   %.1f m", t.solved, t.runs, 1000 * median(t.times), median(t.lengths));
            drawText(image, left + 520, y + 26, text, 18, {20, 20, 20});
        }
        image.writePng(path);
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::RNG::setSeed(1);  // first OMPL call: reproducible sampling planners
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const int maps = std::stoi(argument(argc, argv, "--maps", "10"));
    const std::uint64_t seed0 = std::stoull(argument(argc, argv, "--seed0", "0"));
    const double time = std::stod(argument(argc, argv, "--time", "1.0"));
    const unsigned runs = static_cast<unsigned>(std::stoi(argument(argc, argv, "--runs", "1")));
    const std::string out = argument(argc, argv, "--out", "");
    // JpsPlanner's polish corridor in base cells (0: off, OMPL's simplification then does all).
    const double corridor = std::stod(argument(argc, argv, "--corridor", "2"));
    if (out.empty() || maps < 1 || !(time > 0) || runs < 1)
    {
        std::cerr << "usage: ompl_benchmark_perlin [--maps N] [--seed0 S] [--time T] [--runs R] [--corridor C] --out DIR\n";
        return 2;
    }
    std::filesystem::create_directories(out);
    std::vector<std::string> names;
    std::map<std::string, Tally> tallies;
    // Per map, the first run's length of each planner that solved it: the length race.
    std::vector<std::map<std::string, double>> mapLengths;
    for (int m = 0; m < maps; ++m)
    {
        PerlinMapOptions options;
        options.seed = seed0 + static_cast<std::uint64_t>(m);
        const PerlinMap map(options);
        const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));
        auto tree = std::make_shared<const AdaptiveTree<2>>(map.samplePoints(), TreeResolution::leafSize(kCell / 8), region);

        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0);
        bounds.setHigh(0, 200);
        bounds.setHigh(1, 150);
        space->setBounds(bounds);
        og::SimpleSetup ss(space);
        const auto si = ss.getSpaceInformation();
        ss.setStateValidityChecker(std::make_shared<ompl_bridge::TreeValidityChecker<2>>(si, tree, kRadius));
        si->setMotionValidator(std::make_shared<ompl_bridge::TreeMotionValidator<2>>(si, tree, kRadius));
        ob::ScopedState<> start(space), goal(space);
        start[0] = map.start().x();
        start[1] = map.start().y();
        goal[0] = map.goal().x();
        goal[1] = map.goal().y();
        ss.setStartAndGoalStates(start, goal);

        ompl::tools::Benchmark benchmark(ss, "perlin_" + std::to_string(options.seed));
        auto jps = std::make_shared<ompl_bridge::JpsPlanner<2>>(si, tree);
        // 1.5 m cells, partition down to 3/16 m. With the 3 m cells of `aoctomap experiment` the
        // coarse grid closes necks of the shortest route on 5 of these 17 maps, and the path
        // found instead is 5-48% longer; at 1.5 m, 1 map.
        jps->setBaseDepth(tree->depth() - 2);
        jps->setInflation(0);
        jps->setCorridor(corridor);                  // the paper's mapping, as in `aoctomap experiment`
        auto kpiece = std::make_shared<og::KPIECE1>(si);
        kpiece->setProjectionEvaluator(std::make_shared<ompl_bridge::TreeCellProjection<2>>(space.get(), tree, tree->depth() - 3));
        std::vector<ob::PlannerPtr> planners{jps,
                                             std::make_shared<og::RRTConnect>(si),
                                             std::make_shared<og::RRTstar>(si),
                                             std::make_shared<og::PRM>(si),
                                             std::make_shared<og::BITstar>(si),
                                             kpiece};
        // The order rotates from map to map. Whichever planner runs first in a Benchmark pays for
        // it in OMPL 1.5: two identical JpsPlanners, one run each on the 17 solvable maps of 20,
        // take a median 1.55 ms first and 1.43 ms second (over 5 repeats; 0.05-0.17 ms apart in
        // each), as much as the whole race against RRTConnect.
        std::rotate(planners.begin(), planners.begin() + m % static_cast<int>(planners.size()), planners.end());
        for (const ob::PlannerPtr &planner : planners)
            benchmark.addPlanner(planner);
        // No progress sampling (an update period longer than the run): OMPL 1.5 samples BIT*'s
        // vertex count from another thread without a lock, which crashes now and then in its
        // nearest-neighbour structure. Final results are unaffected.
        ompl::tools::Benchmark::Request request(time, 4096.0, runs, 10.0 * time + 60.0, false, false, true);
        benchmark.benchmark(request);
        benchmark.saveResultsToFile((std::filesystem::path(out) / ("perlin_" + std::to_string(options.seed) + ".log")).c_str());

        for (const auto &planner : benchmark.getRecordedExperimentData().planners)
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
                if (mapLengths.size() <= static_cast<std::size_t>(m))
                    mapLengths.resize(static_cast<std::size_t>(m) + 1);
                mapLengths[static_cast<std::size_t>(m)].emplace(shownName(planner.name), t.lengths.back());
            }
        }
        std::cerr << "\rmaps " << m + 1 << "/" << maps << std::flush;
    }
    std::cerr << "\n";
    std::ofstream csv(std::filesystem::path(out) / "summary.csv");
    csv << "planner,runs,solved,median_time_s,median_length_m\n";
    std::cout << "| planner | solved | median time (ms) | median length (m) |\n|---|---|---|---|\n";
    for (const std::string &name : names)
    {
        const Tally &t = tallies[name];
        std::printf("| %s | %d/%d | %.2f | %.1f |\n", shownName(name).c_str(), t.solved, t.runs, 1000 * median(t.times),
                    median(t.lengths));
        csv << name << "," << t.runs << "," << t.solved << "," << median(t.times) << "," << median(t.lengths) << "\n";
    }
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
        const double best = std::min(rrt == lengths.end() ? INFINITY : rrt->second, bit == lengths.end() ? INFINITY : bit->second);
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
    writeChart((std::filesystem::path(out) / "summary.png").string(), names, tallies, maps);
    return 0;
}
