// aoctomap experiment perlin: the paper's table "JPS feasible solution discovery in 1000 trials",
// over maps run in parallel by runPerlinMap (apps/experiment/perlin_experiment.h, which lists the
// methods), with its CSV, plot and figure.

#include "cli.h"
#include "perlin_experiment.h"
#include "pictures.h"
#include "plan_scene.h"

#include "aoctomap/render/line_plot.h"
#include "aoctomap/render/text.h"

#include <atomic>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

namespace aoctomap::cli
{
    namespace
    {
        using namespace experiment;

        void writeCsv(const std::string &path, const std::vector<MapResult> &maps, const std::vector<double> &cells)
        {
            std::ofstream out(path);
            if (!out)
                throw std::runtime_error("cannot write " + path);
            out << kCsvHeader << "\n";
            for (const MapResult &map : maps)
                out << perlinCsvRows(map, cells);
            if (!out.flush())
                throw std::runtime_error("cannot write " + path);
        }

        struct CellSummary
        {
            double cell = 0;
            std::size_t solvable = 0;
            std::array<std::size_t, kMethodCount> successes{};
            std::array<double, kMethodCount> medianMs{};
            /// adaptive + partition against the fixed grid at s, on maps both solve.
            std::size_t bothSolve = 0;
            double gridLengthRatio = 0, lengthRatio = 0;
            /// Maps the fixed grid at s solves and adaptive + partition does not.
            std::size_t partitionMisses = 0;
            /// adaptive + partition, without and with polishing, against the 0.25 m reference
            /// (final lengths), median and max.
            double referenceRatioMedian = 0, referenceRatioMax = 0, polishedRatioMedian = 0, polishedRatioMax = 0;
        };

        CellSummary summarise(const std::vector<MapResult> &maps, std::size_t c, double cell)
        {
            CellSummary summary;
            summary.cell = cell;
            std::array<std::vector<double>, kMethodCount> times;
            std::vector<double> gridRatios, ratios, referenceRatios, polishedRatios;
            constexpr std::size_t partition = kPartition, polished = kPolished;
            for (const MapResult &map : maps)
            {
                const auto &row = map.byCell[c];
                if (!row[kReference].found)
                    continue;
                ++summary.solvable;
                for (std::size_t m = 0; m < kMethodCount; ++m)
                {
                    summary.successes[m] += row[m].found ? 1 : 0;
                    times[m].push_back(row[m].timeMs);
                }
                if (row[0].found && row[partition].found)
                {
                    gridRatios.push_back(row[partition].gridLength / row[0].gridLength);
                    ratios.push_back(row[partition].length / row[0].length);
                }
                if (row[0].found && !row[partition].found)
                    ++summary.partitionMisses;
                if (row[partition].found && map.reference.found)
                    referenceRatios.push_back(row[partition].length / map.reference.length);
                if (row[polished].found && map.reference.found)
                    polishedRatios.push_back(row[polished].length / map.reference.length);
            }
            for (std::size_t m = 0; m < kMethodCount; ++m)
                summary.medianMs[m] = median(times[m]);
            const auto mean = [](const std::vector<double> &v) {
                double sum = 0;
                for (const double x : v)
                    sum += x;
                return v.empty() ? std::nan("") : sum / static_cast<double>(v.size());
            };
            summary.bothSolve = ratios.size();
            summary.gridLengthRatio = mean(gridRatios);
            summary.lengthRatio = mean(ratios);
            summary.referenceRatioMedian = median(referenceRatios);
            summary.referenceRatioMax = percentile(referenceRatios, 1.0);
            summary.polishedRatioMedian = median(polishedRatios);
            summary.polishedRatioMax = percentile(polishedRatios, 1.0);
            return summary;
        }

        std::string fixed(double value, int digits)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(digits) << value;
            return out.str();
        }

        void printTable(std::ostream &out, const std::vector<CellSummary> &rows, std::size_t maps, std::size_t unsolvable)
        {
            out << "Perlin maps: " << maps << " (" << unsolvable << " without a path at s/8 for the first s; each row leaves out "
                << "the maps without a path at its own s/8)\n\n";
            out << "| cell s (m) | solvable | fixed | adaptive | adaptive+partition | +polish | fixed s/2 | fixed s/4 | partition misses "
                   "| grid length vs fixed | length vs fixed | length vs 0.25 m (median / max) | +polish vs 0.25 m | median ms fixed | "
                   "median ms adaptive+partition | median ms +polish |\n";
            out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
            for (const CellSummary &r : rows)
            {
                out << "| " << shortestNumber(r.cell) << " | " << r.solvable;
                for (std::size_t m = 0; m < kReference; ++m)
                    out << " | " << r.successes[m];
                out << " | " << r.partitionMisses << " | " << fixed(100 * (r.gridLengthRatio - 1), 1) << "% | "
                    << fixed(100 * (r.lengthRatio - 1), 1) << "% | " << fixed(100 * (r.referenceRatioMedian - 1), 1) << "% / "
                    << fixed(100 * (r.referenceRatioMax - 1), 1) << "% | " << fixed(100 * (r.polishedRatioMedian - 1), 1)
                    << "% / " << fixed(100 * (r.polishedRatioMax - 1), 1) << "% | " << fixed(r.medianMs[0], 3) << " | "
                    << fixed(r.medianMs[2], 3) << " | " << fixed(r.medianMs[3], 3) << " |\n";
            }
        }

        const Rgb kMethodColours[] = {{200, 60, 50},  {240, 150, 30}, {30, 90, 220},
                                      {20, 170, 200}, {120, 170, 90}, {150, 110, 190}};

        /// Success rate (of the solvable maps) and length change against the fixed grid, against s.
        void writePlot(const std::string &path, const std::vector<CellSummary> &rows, std::size_t maps)
        {
            std::vector<PlotSeries> success, length;
            // adaptive + partition last, so it is drawn on top where it meets fixed s/4 at 100%.
            for (const std::size_t m : {0, 1, 4, 5, 2})
            {
                PlotSeries series{kMethods[m].name, kMethodColours[m], {}, {}};
                for (const CellSummary &r : rows)
                {
                    series.x.push_back(r.cell);
                    series.y.push_back(r.solvable ? 100.0 * static_cast<double>(r.successes[m]) / static_cast<double>(r.solvable)
                                                  : std::nan(""));
                }
                success.push_back(series);
            }
            PlotSeries grid{"grid path", kMethodColours[2], {}, {}}, final{"after shortcutting", {30, 30, 30}, {}, {}};
            for (const CellSummary &r : rows)
            {
                grid.x.push_back(r.cell);
                grid.y.push_back(100 * (r.gridLengthRatio - 1));
                final.x.push_back(r.cell);
                final.y.push_back(100 * (r.lengthRatio - 1));
            }
            length = {grid, final};
            Image image(1400, 560);
            drawLinePlot(image, 0, 0, 800, 560,
                         {"JPS success on " + std::to_string(maps) + " Perlin maps (of those solvable at s/8)", "base cell s (m)",
                          "success %", 0.0, 102.0},
                         success);
            drawLinePlot(
                image, 800, 0, 600, 560,
                {"adaptive + partition: length vs fixed grid", "base cell s (m)", "length change % (maps both solve)", {}, {}},
                length);
            image.writePng(path);
        }

        /// One map with the fixed-grid and the adaptive + partition paths (the paper's JPS figure).
        void writeFigure(const std::string &path, std::uint64_t seed, double s, double radius)
        {
            PerlinMapOptions options;
            options.seed = seed;
            const PerlinMap map(options);
            const PointCloud cloud = map.samplePoints();
            const Query query{toBox<2>(map.bounds()), toVector<2>(map.start()), toVector<2>(map.goal()), radius};
            const CellSetup<2> setup = treeForCell<2>(cloud, map.bounds(), s, kPartitionLevels);
            PlanResult<2> fixedResult, partition;
            runMethod(setup, kMethods[0], query, &fixedResult);
            runMethod(setup, kMethods[2], query, &partition);
            const WorldView view(map.bounds(), kPictureSide);
            Image image = drawPerlinMap(map, cloud, view);
            drawPath<2>(image, view, fixedResult.gridPath, kMethodColours[0], 2.0);
            drawPath<2>(image, view, partition.gridPath, kMethodColours[1], 2.0);
            drawPath<2>(image, view, partition.path, kMethodColours[2], 3.0);
            drawEndpoints(image, view, map.start().x(), map.start().y(), map.goal().x(), map.goal().y());
            const auto label = [](const char *name, const PlanResult<2> &r, double length) {
                return std::string(name) + (r.found() ? ": " + fixed(length, 1) + " m" : ": no path");
            };
            const double font = 22;
            for (int y = 8; y < 136; ++y)
                for (int x = 8; x < 470; ++x)
                    image.blend(x, y, {255, 255, 255}, 0.8);
            drawText(image, 20, 34, "Perlin map " + std::to_string(seed) + ", base cell " + shortestNumber(s) + " m", font,
                     {20, 20, 20});
            drawText(image, 20, 64, label("fixed grid", fixedResult, fixedResult.gridLength), font, kMethodColours[0]);
            drawText(image, 20, 94, label("adaptive + partition grid path", partition, partition.gridLength), font,
                     kMethodColours[1]);
            drawText(image, 20, 124, label("after shortcutting", partition, partition.length), font, kMethodColours[2]);
            image.writePng(path);
        }
    }  // namespace

    int commandExperiment(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("scene", po::value<std::string>()->required(), "perlin (the only experiment so far)")(
            "maps", po::value<std::size_t>()->default_value(1000),
            "number of maps")("seed0", po::value<std::uint64_t>()->default_value(0), "seed of the first map")(
            "cells", po::value<std::string>()->default_value("2.6,2.8,3.0,3.2,3.4"), "base cell sizes in metres")(
            "radius", po::value<double>()->default_value(0.2), "robot radius the paths are checked with (m)")(
            "threads", po::value<unsigned>()->default_value(std::max(1u, std::thread::hardware_concurrency())),
            "worker threads")("csv", po::value<std::string>(), "write one row per map, cell size and method")(
            "plot", po::value<std::string>(), "write a PNG plot of success and length against the cell size")(
            "figure", po::value<std::string>(), "write a PNG of one map with the fixed and adaptive paths");
        po::variables_map values;
        if (!parseOptions("experiment",
                          "perlin --maps N [--seed0 S] [--cells 2.6,2.8,...] [--threads T] [--csv OUT] "
                          "[--plot PNG] [--figure PNG]",
                          args, options, values, {"scene"}))
            return 0;
        if (values["scene"].as<std::string>() != "perlin")
            throw UsageError("the experiment runs on perlin maps, not '" + values["scene"].as<std::string>() + "'");
        const std::size_t mapCount = values["maps"].as<std::size_t>();
        const std::uint64_t seed0 = values["seed0"].as<std::uint64_t>();
        const std::vector<double> cells = parseNumberList("cells", values["cells"].as<std::string>());
        for (const double s : cells)
            if (!(s > 0))
                throw UsageError("--cells must be positive, got " + shortestNumber(s));
        const unsigned threads = values["threads"].as<unsigned>();
        const double radius = values["radius"].as<double>();
        if (!(radius >= 0) || !std::isfinite(radius))
            throw UsageError("--radius must be finite and >= 0");
        if (mapCount == 0 || threads == 0)
            throw UsageError("--maps and --threads must be at least 1");

        std::vector<MapResult> maps(mapCount);
        std::atomic<std::size_t> next{0}, done{0};
        std::mutex progress;
        std::exception_ptr failure;
        const auto work = [&] {
            try
            {
                for (std::size_t i; (i = next++) < mapCount;)
                {
                    maps[i] = runPerlinMap(seed0 + i, cells, radius);
                    const std::lock_guard lock(progress);
                    std::cerr << "\rmaps " << ++done << "/" << mapCount << std::flush;
                }
            }
            catch (...)
            {
                const std::lock_guard lock(progress);
                failure = std::current_exception();
                next = mapCount;
            }
        };
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < std::min<std::size_t>(threads, mapCount); ++t)
            pool.emplace_back(work);
        for (std::thread &thread : pool)
            thread.join();
        std::cerr << "\n";
        if (failure)
            std::rethrow_exception(failure);

        std::vector<CellSummary> rows;
        for (std::size_t c = 0; c < cells.size(); ++c)
            rows.push_back(summarise(maps, c, cells[c]));
        std::size_t unsolvable = 0;
        for (const MapResult &map : maps)
            unsolvable += map.byCell.empty() || !map.byCell[0][kReference].found ? 1 : 0;
        printTable(std::cout, rows, mapCount, unsolvable);
        if (values.count("csv"))
            writeCsv(values["csv"].as<std::string>(), maps, cells);
        if (values.count("plot"))
            writePlot(values["plot"].as<std::string>(), rows, mapCount);
        if (values.count("figure"))
        {
            // The first map both the fixed grid and adaptive + partition solve at the middle cell.
            const std::size_t middle = cells.size() / 2;
            std::uint64_t seed = seed0;
            for (const MapResult &map : maps)
                if (map.byCell[middle][0].found && map.byCell[middle][2].found)
                {
                    seed = map.seed;
                    break;
                }
            writeFigure(values["figure"].as<std::string>(), seed, cells[middle], radius);
        }
        std::size_t misses = 0, solvable = 0;
        for (const CellSummary &r : rows)
            misses += r.partitionMisses, solvable += r.solvable;
        JsonObject json;
        json.add("maps", mapCount).add("cells", cells).add("solvable_rows", solvable).add("partition_misses", misses);
        std::cout << json.str() << "\n";
        return 0;
    }
}  // namespace aoctomap::cli
