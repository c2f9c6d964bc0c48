// aoctomap movingai --map FILE --scen FILE [--planner jps|jps+|astar] [--csv OUT] [--first N] [--every K]:
// runs a Moving AI scenario file (2D .map/.map.scen or 3D .3dmap/.3dmap.3dscen, by file name)
// and compares each cost with the published optimal length. The last stdout line is a JSON
// summary: problems, solved, matches, median and p95 query time, and for jps+ (JPS with
// precomputed jumps, 2D only) the time to build its tables, which the query times leave out.

#include "cli.h"

#include "aoctomap/search/astar.h"
#include "aoctomap/search/jps.h"
#include "aoctomap/search/movingai_grid.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

namespace aoctomap::cli
{
    namespace
    {
        struct Problem
        {
            std::size_t index;
            std::vector<int> start;
            std::vector<int> goal;
            double optimal;
            double tolerance;
        };

        struct Outcome
        {
            double length;
            std::size_t expanded;
            double timeUs;
        };

        template <int D>
        std::array<int, D> toCell(const std::vector<int> &values)
        {
            std::array<int, D> cell;
            std::copy_n(values.begin(), D, cell.begin());
            return cell;
        }

        template <int D>
        std::vector<Outcome> runAll(const OccupancyGrid<D> &grid, const std::vector<Problem> &problems,
                                    const std::string &planner, double &prepMs)
        {
            const bool useJps = planner != "astar";
            JumpPointSearch<D> jps;
            AStar<D> astar;
            if (planner == "jps+")
            {
                jps.setOptions({true, JumpScan::Tables});
                const auto begin = std::chrono::steady_clock::now();
                jps.prepare(grid);
                prepMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
            }
            std::vector<Outcome> outcomes;
            outcomes.reserve(problems.size());
            for (const Problem &problem : problems)
            {
                const auto start = toCell<D>(problem.start);
                const auto goal = toCell<D>(problem.goal);
                const auto begin = std::chrono::steady_clock::now();
                const SearchResult<D> result = useJps ? jps.search(grid, start, goal) : astar.search(grid, start, goal);
                const auto end = std::chrono::steady_clock::now();
                outcomes.push_back({result.found() ? result.cost : -1.0, result.expanded,
                                    std::chrono::duration<double, std::micro>(end - begin).count()});
            }
            return outcomes;
        }

        /// Numbers the problems by their place in the file, then applies --first and --every.
        std::vector<Problem> select(std::vector<Problem> all, const po::variables_map &values)
        {
            const std::size_t every = values["every"].as<std::size_t>();
            if (every == 0)
                throw UsageError("--every must be at least 1");
            std::size_t count = all.size();
            if (values.count("first"))
                count = std::min(count, values["first"].as<std::size_t>());
            std::vector<Problem> chosen;
            for (std::size_t i = 0; i < count; i += every)
            {
                chosen.push_back(all[i]);
                chosen.back().index = i;
            }
            return chosen;
        }
    }  // namespace

    int commandMovingAi(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("map", po::value<std::string>()->required(), "Moving AI map (.map or .3dmap)")(
            "scen", po::value<std::string>()->required(), "scenario file (.map.scen or .3dmap.3dscen)")(
            "planner", po::value<std::string>()->default_value("jps"), "jps, jps+ (2D: precomputed jumps) or astar")(
            "csv", po::value<std::string>(),
            "write index,length,expanded,time_us per scenario")("first", po::value<std::size_t>(), "only the first N scenarios")(
            "every", po::value<std::size_t>()->default_value(1), "only every K-th scenario (indices stay those of the file)");
        po::variables_map values;
        if (!parseOptions("movingai", "--map FILE --scen FILE [--planner jps|jps+|astar] [--csv OUT] [--first N] [--every K]",
                          args, options, values))
            return 0;
        const std::string mapPath = values["map"].as<std::string>();
        const std::string scenPath = values["scen"].as<std::string>();
        const std::string planner = values["planner"].as<std::string>();
        if (planner != "jps" && planner != "jps+" && planner != "astar")
            throw UsageError("--planner must be jps, jps+ or astar, not '" + planner + "'");
        const bool is3d = endsWith(mapPath, ".3dmap");
        if (is3d && planner == "jps+")
            throw UsageError("--planner jps+ is 2D only (precomputed jumps would take 52 bytes a cell in 3D): " + mapPath);
        if (!is3d && !endsWith(mapPath, ".map"))
            throw UsageError("--map must name a .map or .3dmap file: " + mapPath);
        if (is3d != endsWith(scenPath, ".3dscen"))
            throw UsageError("--scen " + scenPath + " does not go with --map " + mapPath + " (expected a ." +
                             (is3d ? "3dmap.3dscen" : "map.scen") + " file)");
        std::optional<std::ofstream> csv;
        if (values.count("csv"))
        {
            csv.emplace(values["csv"].as<std::string>());
            if (!*csv)
                throw std::runtime_error("cannot write " + values["csv"].as<std::string>());
        }

        std::vector<Problem> problems;
        std::vector<Outcome> outcomes;
        double prepMs = 0;
        if (is3d)
        {
            const OccupancyGrid<3> grid = toOccupancyGrid(readMovingAi3dMap(mapPath));
            for (const Scenario3D &s : readMovingAi3dScenarios(scenPath))
                problems.push_back(
                    {0, {s.startX, s.startY, s.startZ}, {s.goalX, s.goalY, s.goalZ}, s.optimalLength, s.tolerance});
            problems = select(std::move(problems), values);
            outcomes = runAll<3>(grid, problems, planner, prepMs);
        }
        else
        {
            const OccupancyGrid<2> grid = toOccupancyGrid(readMovingAiMap(mapPath));
            for (const Scenario2D &s : readMovingAiScenarios(scenPath))
                problems.push_back({0, {s.startX, s.startY}, {s.goalX, s.goalY}, s.optimalLength, s.tolerance});
            problems = select(std::move(problems), values);
            outcomes = runAll<2>(grid, problems, planner, prepMs);
        }

        std::size_t solved = 0;
        std::size_t matches = 0;
        std::vector<double> times;
        if (csv)
            *csv << "index,length,expanded,time_us\n";
        for (std::size_t i = 0; i < outcomes.size(); ++i)
        {
            const Outcome &outcome = outcomes[i];
            times.push_back(outcome.timeUs);
            if (outcome.length >= 0)
            {
                ++solved;
                if (std::abs(outcome.length - problems[i].optimal) <= problems[i].tolerance)
                    ++matches;
                else
                    std::cerr << "scenario " << problems[i].index << ": length " << shortestNumber(outcome.length) << ", optimal "
                              << shortestNumber(problems[i].optimal) << "\n";
            }
            else
                std::cerr << "scenario " << problems[i].index << ": no path, optimal " << shortestNumber(problems[i].optimal)
                          << "\n";
            if (csv)
                *csv << problems[i].index << "," << (outcome.length >= 0 ? shortestNumber(outcome.length) : "-1") << ","
                     << outcome.expanded << "," << shortestNumber(std::round(outcome.timeUs * 1000) / 1000) << "\n";
        }
        if (csv && !*csv)
            throw std::runtime_error("failed writing " + values["csv"].as<std::string>());

        JsonObject json;
        json.add("map", mapPath)
            .add("planner", planner)
            .add("problems", problems.size())
            .add("solved", solved)
            .add("matches", matches)
            .add("median_us", median(times))
            .add("p95_us", percentile(times, 0.95));
        if (planner == "jps+")
            json.add("prep_ms", prepMs);
        std::cout << json.str() << "\n";
        return 0;
    }
}  // namespace aoctomap::cli
