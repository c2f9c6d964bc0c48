// bench_grid_search [--data DIR] [--csv PATH] [--queries-csv PATH] [--png PATH] [--every2d K]
//                   [--every3d K] [--repeats R] [--families F,F,...]
//
// JPS against the project's own A* on the Moving AI maps (docs/design.md section 7): per family
// (dao, bg512, room, maze, random, street, warframe 3D, and the small "Simple" 3D map) the number of queries, median and p95 time of both planners, median expanded
// nodes, the speedup of the medians and how many JPS costs match the published optimal lengths.
// In 2D it also times JPS with precomputed jumps (JPS+): its median, its speedup over A*, and
// the median per map of the time to build the tables, which the query times leave out.
// Each planner runs all of a map's queries in one pass (so none runs in the cache state another
// left) and reuses its workspace across them; one untimed query first pays for allocating it.
// With --repeats R each planner makes R passes and each query keeps its fastest time.
// The table goes to stdout, progress to stderr; --png draws each family's median speedup against
// the problem's size (A*'s expansions).

#include "aoctomap/render/line_plot.h"
#include "aoctomap/search/astar.h"
#include "aoctomap/search/jps.h"
#include "aoctomap/search/movingai_grid.h"

#include "bench_common.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace aoctomap;
namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace
{
    struct Query
    {
        std::string family;
        std::string map;
        std::size_t index;
        double optimal;
        double tolerance;
        double jpsLength, astarLength, plusLength;
        double jpsUs, astarUs, plusUs;
        /// Time to build the JPS+ tables of this query's map (the same for all its queries).
        double plusPrepMs;
        std::size_t jpsExpanded, astarExpanded;
        /// Whether the map is 512 x 512 (those are pooled in a row of their own).
        bool square512;
    };

    template <int D, typename Scenario, typename ToCells>
    void runMap(const OccupancyGrid<D> &grid, const std::vector<Scenario> &scenarios, std::size_t every, std::size_t repeats,
                const std::string &family, const std::string &name, ToCells toCells, std::vector<Query> &out)
    {
        JumpPointSearch<D> jps;
        AStar<D> astar;
        JumpPointSearch<D> plus;
        double prepMs = -1;
        if constexpr (D == 2)
        {
            plus.setOptions({true, JumpScan::Tables});
            const auto t0 = std::chrono::steady_clock::now();
            plus.prepare(grid);
            prepMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        }
        const std::size_t first = out.size();
        for (std::size_t i = 0; i < scenarios.size(); i += every)
            out.push_back(Query{family, name, i, scenarios[i].optimalLength, scenarios[i].tolerance, -1, -1, -1, 0, 0, 0, prepMs,
                                0, 0, D == 2 && grid.dims()[0] == 512 && grid.dims()[1] == 512});
        // One pass over the map's queries per planner, so that each runs in the cache state its
        // own last query left: interleaved, a JPS query (a few MB touched) ran after an A* query
        // had swept its records (1.4 GB on a Warframe map) through the caches, and read 2-3x
        // slower than in a pass of its own, while A* read the same either way.
        const auto pass = [&](auto &planner, auto record) {
            if (scenarios.empty())
                return;
            const auto [start, goal] = toCells(scenarios.front());
            planner.search(grid, start, goal);  // sizes the workspace, untimed
            // Each query's fastest of `repeats` passes: on a noisy machine the minimum is the
            // reading least disturbed by other work (the same binary read up to 2x apart
            // between single passes).
            std::vector<double> fastest(out.size() - first, std::numeric_limits<double>::infinity());
            std::vector<SearchResult<D>> results(out.size() - first);
            for (std::size_t round = 0; round < repeats; ++round)
                for (std::size_t k = first; k < out.size(); ++k)
                {
                    const auto [s, g] = toCells(scenarios[out[k].index]);
                    const auto t0 = std::chrono::steady_clock::now();
                    results[k - first] = planner.search(grid, s, g);
                    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
                    fastest[k - first] = std::min(fastest[k - first], us);
                }
            for (std::size_t k = first; k < out.size(); ++k)
                record(out[k], results[k - first], fastest[k - first]);
        };
        pass(jps, [](Query &q, const SearchResult<D> &r, double us) {
            q.jpsUs = us;
            q.jpsLength = r.found() ? r.cost : -1;
            q.jpsExpanded = r.expanded;
        });
        pass(astar, [](Query &q, const SearchResult<D> &r, double us) {
            q.astarUs = us;
            q.astarLength = r.found() ? r.cost : -1;
            q.astarExpanded = r.expanded;
        });
        if constexpr (D == 2)
            pass(plus, [](Query &q, const SearchResult<D> &r, double us) {
                q.plusUs = us;
                q.plusLength = r.found() ? r.cost : -1;
            });
    }

    /// Per family, the median of A* time / JPS time over the queries of each half decade of A*
    /// expansions (buckets of fewer than 5 queries left out), both axes in log10.
    void drawSpeedups(const std::vector<Query> &queries, const std::vector<std::string> &families, const std::string &path)
    {
        const Rgb colours[] = {{30, 90, 220}, {220, 90, 30}, {40, 160, 60},   {170, 50, 170},
                               {200, 40, 40}, {0, 150, 160}, {120, 120, 120}, {0, 0, 0}};
        std::vector<PlotSeries> series;
        for (std::size_t f = 0; f < families.size(); ++f)
        {
            std::map<int, std::vector<double>> buckets;
            for (const Query &q : queries)
                if (q.family == families[f] && q.astarExpanded > 0 && q.jpsUs > 0)
                    buckets[static_cast<int>(std::floor(2 * std::log10(static_cast<double>(q.astarExpanded))))].push_back(
                        q.astarUs / q.jpsUs);
            PlotSeries s{families[f], colours[f % 8], {}, {}};
            for (const auto &[bucket, ratios] : buckets)
                if (ratios.size() >= 5)
                {
                    s.x.push_back(0.5 * bucket + 0.25);
                    s.y.push_back(std::log10(bench::median(ratios)));
                }
            if (!s.x.empty())
                series.push_back(s);
        }
        Image image(900, 560);
        LinePlotOptions options;
        options.title = "JPS speedup over A* by problem size (median per half decade; 1 = 10x)";
        options.xLabel = "log10(A* expanded nodes)";
        options.yLabel = "log10(A* time / JPS time)";
        drawLinePlot(image, 0, 0, 900, 560, options, series);
        image.writePng(path);
    }

    /// The 2D families (directories under movingai2d), then the two 3D ones as --families names them.
    const std::array<std::string, 8> kFamilyNames{"dao", "bg512", "room", "maze", "random", "street", "warframe3d", "simple3d"};

    /// The flags; with `help` set, --help was printed and nothing is to run.
    struct Settings
    {
        bool help = false;
        std::string data, csvPath, queriesCsvPath, pngPath;
        std::size_t every2d = 1, every3d = 200, repeats = 1;
        /// The families to run, all when empty.
        std::vector<std::string> families;
    };

    Settings parseSettings(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("data", po::value<std::string>()->default_value(AOCTOMAP_DATA_DIR),
                              "data directory (DIR/movingai2d/FAMILY/*.map, DIR/movingai3d/*.3dmap)")(
            "csv", po::value<std::string>()->default_value("bench_grid_search.csv"), "write the table as CSV")(
            "queries-csv", po::value<std::string>(), "write every query's lengths, times and expansions as CSV")(
            "png", po::value<std::string>(), "draw each family's median speedup against the problem's size")(
            "every2d", po::value<std::size_t>()->default_value(1), "every K-th scenario of a 2D map, 1 or more")(
            "every3d", po::value<std::size_t>()->default_value(200),
            "every K-th scenario of a Warframe map (of Simple: every K/20-th), 1 or more")(
            "repeats", po::value<std::size_t>()->default_value(1), "passes per planner, each query's fastest kept, 1 or more")(
            "families", po::value<std::vector<std::string>>(),
            "only these families, comma-separated (dao, bg512, room, maze, random, street, warframe3d, simple3d)");
        po::variables_map values;
        Settings settings;
        if (!cli::parseOptions("bench_grid_search",
                               "[--data DIR] [--csv PATH] [--queries-csv PATH] [--png PATH] [--every2d K] [--every3d K] "
                               "[--repeats R] [--families F,F,...]",
                               args, options, values))
        {
            settings.help = true;
            return settings;
        }
        settings.data = values["data"].as<std::string>();
        settings.csvPath = values["csv"].as<std::string>();
        if (values.count("queries-csv"))
            settings.queriesCsvPath = values["queries-csv"].as<std::string>();
        if (values.count("png"))
            settings.pngPath = values["png"].as<std::string>();
        settings.every2d = cli::atLeast<std::size_t>(values, "every2d", 1);
        settings.every3d = cli::atLeast<std::size_t>(values, "every3d", 1);
        settings.repeats = cli::atLeast<std::size_t>(values, "repeats", 1);
        if (values.count("families"))
            for (const std::string &given : values["families"].as<std::vector<std::string>>())
            {
                const std::string list = given + ",";
                for (std::size_t from = 0, comma; (comma = list.find(',', from)) != std::string::npos; from = comma + 1)
                    if (comma > from)
                        settings.families.push_back(list.substr(from, comma - from));
            }
        for (const std::string &family : settings.families)
            if (std::find(kFamilyNames.begin(), kFamilyNames.end(), family) == kFamilyNames.end())
            {
                std::string known;
                for (const std::string &name : kFamilyNames)
                    known += (known.empty() ? "" : ", ") + name;
                throw cli::UsageError("--families: unknown family '" + family + "' (known: " + known + ")");
            }
        return settings;
    }

    const std::vector<std::string> kFamilies2d(kFamilyNames.begin(), kFamilyNames.begin() + 6);

    bool wanted(const Settings &settings, const std::string &family)
    {
        return settings.families.empty() ||
               std::find(settings.families.begin(), settings.families.end(), family) != settings.families.end();
    }

    /// The 2D families' maps in name order, each map's queries in runMap.
    void runMaps2d(const Settings &settings, std::vector<Query> &queries)
    {
        for (const std::string &family : kFamilies2d)
        {
            if (!wanted(settings, family))
                continue;
            const fs::path dir = fs::path(settings.data) / "movingai2d" / family;
            if (!fs::exists(dir))
                continue;
            std::vector<fs::path> maps;
            for (const auto &entry : fs::directory_iterator(dir))
                if (entry.path().extension() == ".map")
                    maps.push_back(entry.path());
            std::sort(maps.begin(), maps.end());
            for (const fs::path &map : maps)
            {
                std::cerr << "2D " << family << " " << map.filename().string() << "\n";
                const OccupancyGrid<2> grid = toOccupancyGrid(readMovingAiMap(map.string()));
                const auto scenarios = readMovingAiScenarios(map.string() + ".scen");
                runMap<2>(
                    grid, scenarios, settings.every2d, settings.repeats, family, map.filename().string(),
                    [](const Scenario2D &s) {
                        return std::pair{std::array<int, 2>{s.startX, s.startY}, std::array<int, 2>{s.goalX, s.goalY}};
                    },
                    queries);
            }
        }
    }

    /// The 3D maps in name order: Simple in its own family, with 20 times as many of its queries.
    void runMaps3d(const Settings &settings, std::vector<Query> &queries)
    {
        const fs::path dir3d = fs::path(settings.data) / "movingai3d";
        if (!fs::exists(dir3d))
            return;
        std::vector<fs::path> maps;
        for (const auto &entry : fs::directory_iterator(dir3d))
            if (entry.path().extension() == ".3dmap")
                maps.push_back(entry.path());
        std::sort(maps.begin(), maps.end());
        for (const fs::path &map : maps)
        {
            const bool simple = map.stem() == "Simple";
            const std::string family = simple ? "simple 3D" : "warframe 3D";
            if (!wanted(settings, simple ? "simple3d" : "warframe3d"))
                continue;
            std::cerr << "3D " << map.filename().string() << "\n";
            const OccupancyGrid<3> grid = toOccupancyGrid(readMovingAi3dMap(map.string()));
            const auto scenarios = readMovingAi3dScenarios(map.string() + ".3dscen");
            runMap<3>(
                grid, scenarios, simple ? std::max<std::size_t>(1, settings.every3d / 20) : settings.every3d, settings.repeats,
                family, map.filename().string(),
                [](const Scenario3D &s) {
                    return std::pair{std::array<int, 3>{s.startX, s.startY, s.startZ},
                                     std::array<int, 3>{s.goalX, s.goalY, s.goalZ}};
                },
                queries);
        }
    }

    /// One row of the table and of the CSV: the queries `inRow` picks (nothing when it picks none).
    void writeRow(const std::string &family, const std::vector<Query> &queries, const std::function<bool(const Query &)> &inRow,
                  std::ofstream &csv)
    {
        std::vector<double> jt, at, je, ae, pt;
        std::map<std::string, double> prep;
        std::size_t jpsMatches = 0, astarMatches = 0, plusMatches = 0;
        const auto matches = [](const Query &q, double length) {
            return length >= 0 && std::abs(length - q.optimal) <= q.tolerance;
        };
        for (const Query &q : queries)
        {
            if (!inRow(q))
                continue;
            prep[q.map] = q.plusPrepMs;
            jt.push_back(q.jpsUs);
            at.push_back(q.astarUs);
            je.push_back(static_cast<double>(q.jpsExpanded));
            ae.push_back(static_cast<double>(q.astarExpanded));
            jpsMatches += matches(q, q.jpsLength);
            astarMatches += matches(q, q.astarLength);
            if (q.plusPrepMs >= 0)
            {
                pt.push_back(q.plusUs);
                plusMatches += matches(q, q.plusLength);
            }
        }
        if (jt.empty())
            return;
        std::vector<double> prepTimes;
        for (const auto &[map, ms] : prep)
            prepTimes.push_back(ms);
        const double jm = bench::median(jt), am = bench::median(at);
        const double pm = pt.empty() ? -1 : bench::median(pt), pp = pt.empty() ? -1 : bench::percentile(pt, 0.95);
        const double prepMs = pt.empty() ? -1 : bench::median(prepTimes);
        std::printf("%-12s %5zu %7zu %10.1f %10.1f %11.1f %11.1f %8.0f %8.0f %7.1fx %4zu/%zu |", family.c_str(), prep.size(),
                    jt.size(), jm, bench::percentile(jt, 0.95), am, bench::percentile(at, 0.95), bench::median(je),
                    bench::median(ae), am / jm, jpsMatches, jt.size());
        if (pt.empty())
            std::printf(" %11s %11s %8s %8s %9s\n", "-", "-", "-", "-", "-");
        else
            std::printf(" %11.1f %11.1f %7.1fx %8.1f %4zu/%zu\n", pm, pp, am / pm, prepMs, plusMatches, pt.size());
        csv << "\"" << family << "\"," << prep.size() << "," << jt.size() << "," << jm << "," << bench::percentile(jt, 0.95)
            << "," << am << "," << bench::percentile(at, 0.95) << "," << bench::median(je) << "," << bench::median(ae) << ","
            << am / jm << "," << jpsMatches << "," << astarMatches << "," << pm << "," << pp << "," << (pt.empty() ? -1 : am / pm)
            << "," << prepMs << "," << (pt.empty() ? -1 : static_cast<double>(plusMatches)) << "\n";
    }

    /// The table on stdout and as CSV: the families in `order`, then two pooled rows: every 2D
    /// query, and every query on a 512 x 512 map (bg512, room, maze, random and one street map).
    void writeTable(const Settings &settings, const std::vector<Query> &queries, const std::vector<std::string> &order)
    {
        std::ofstream csv(settings.csvPath);
        csv << "family,maps,queries,jps_median_us,jps_p95_us,astar_median_us,astar_p95_us,jps_expanded_median,"
               "astar_expanded_median,speedup,jps_matches,astar_matches,jpsplus_median_us,jpsplus_p95_us,jpsplus_speedup,"
               "jpsplus_prep_ms_median,jpsplus_matches\n";
        std::printf("machine: %s\n", bench::machineName().c_str());
        std::printf("%-12s %5s %7s %10s %10s %11s %11s %8s %8s %8s %9s | %11s %11s %8s %8s %9s\n", "family", "maps", "queries",
                    "JPS med us", "JPS p95 us", "A* med us", "A* p95 us", "JPS exp", "A* exp", "speedup", "matches",
                    "JPS+ med us", "JPS+ p95 us", "speedup", "prep ms", "matches");
        for (const std::string &family : order)
            writeRow(
                family, queries, [&family](const Query &q) { return q.family == family; }, csv);
        writeRow(
            "all 2D", queries,
            [](const Query &q) { return std::find(kFamilies2d.begin(), kFamilies2d.end(), q.family) != kFamilies2d.end(); }, csv);
        writeRow(
            "512 x 512", queries, [](const Query &q) { return q.square512; }, csv);
        std::printf("every %zu-th 2D scenario, every %zu-th Warframe scenario, each query's fastest of %zu passes; CSV: %s\n",
                    settings.every2d, settings.every3d, settings.repeats, settings.csvPath.c_str());
    }

    void writeQueriesCsv(const std::string &path, const std::vector<Query> &queries)
    {
        std::ofstream out(path);
        out << "family,map,index,optimal,jps_length,astar_length,jps_us,astar_us,jps_expanded,astar_expanded,"
               "jpsplus_length,jpsplus_us\n";
        for (const Query &q : queries)
            out << "\"" << q.family << "\"," << q.map << "," << q.index << "," << q.optimal << "," << q.jpsLength << ","
                << q.astarLength << "," << q.jpsUs << "," << q.astarUs << "," << q.jpsExpanded << "," << q.astarExpanded << ","
                << q.plusLength << "," << q.plusUs << "\n";
    }

    int runBench(const std::vector<std::string> &args)
    {
        const Settings settings = parseSettings(args);
        if (settings.help)
            return 0;
        std::vector<Query> queries;
        runMaps2d(settings, queries);
        runMaps3d(settings, queries);
        std::vector<std::string> order = kFamilies2d;
        order.push_back("warframe 3D");
        order.push_back("simple 3D");
        writeTable(settings, queries, order);
        if (!settings.queriesCsvPath.empty())
            writeQueriesCsv(settings.queriesCsvPath, queries);
        if (!settings.pngPath.empty())
            drawSpeedups(queries, order, settings.pngPath);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_grid_search", argc, argv, runBench);
}
