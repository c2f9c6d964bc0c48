// aoctomap online: the closed loop of online_loop.h, with its outputs: a per-frame CSV, the
// recorded sequence, a strip of frame pictures and an animation, and a JSON summary on stdout.

#include "cli.h"
#include "online_loop.h"

#include "aoctomap/render/image.h"

#include "aoctomap/detail/statistics.h"
#include "aoctomap/error.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace aoctomap::cli
{
    namespace
    {
        /// "perlin:7" or "shapes:3" into the config.
        void parseScene(const std::string &text, OnlineConfig &config)
        {
            const auto colon = text.find(':');
            const std::string kind = text.substr(0, colon);
            std::int64_t seed = -1;
            if (colon != std::string::npos)
            {
                try
                {
                    std::size_t used = 0;
                    seed = std::stoll(text.substr(colon + 1), &used);
                    if (used != text.size() - colon - 1)
                        seed = -1;
                }
                catch (const std::exception &)
                {
                    seed = -1;
                }
            }
            if ((kind != "perlin" && kind != "shapes") || seed < 0)
                throw UsageError("--scene " + text + ": expected perlin:SEED or shapes:SEED (SEED a whole number >= 0)");
            config.scene = kind;
            config.seed = static_cast<std::uint64_t>(seed);
        }

        void writeFramesCsv(const std::string &path, const OnlineRun &run)
        {
            std::ofstream csv(path);
            csv << "frame,t,scan_points,update_ms,replan_ms,grid_ms,status,path_length,clearance,world_clearance,obstacle_clearance,moved,"
                   "map_points,map_bytes\n";
            for (const OnlineFrame &f : run.frames)
            {
                csv << f.frame << ',' << f.t << ',' << f.scanPoints << ',' << f.updateMs << ',';
                if (f.replanMs >= 0)
                    csv << f.replanMs;
                csv << ',' << f.gridMs << ',' << f.status << ',' << f.pathLength << ',' << f.clearance << ',' << f.worldClearance
                    << ',' << f.obstacleClearance << ',' << (f.moved ? 1 : 0) << ',' << f.mapPoints << ',' << f.mapBytes << '\n';
            }
            if (!csv)
                throw Error("cannot write " + path);
        }

        /// Six of the kept panels, evenly over the run, side by side.
        void writeStrip(const std::string &path, const std::vector<Image> &kept)
        {
            if (kept.empty())
                return;
            const std::size_t count = std::min<std::size_t>(6, kept.size());
            const int gap = 6, w = kept[0].width(), h = kept[0].height();
            Image strip(static_cast<int>(count) * (w + gap) - gap, h, Rgb{200, 200, 200});
            for (std::size_t k = 0; k < count; ++k)
            {
                const Image &panel = kept[count == 1 ? 0 : k * (kept.size() - 1) / (count - 1)];
                strip.paste(panel, static_cast<int>(k) * (w + gap), 0);
            }
            strip.writePng(path);
        }

        void writeAnimation(const std::string &dir)
        {
            const std::string command = "ffmpeg -y -loglevel error -framerate 10 -i '" + dir + "/panels/%06d.png' -vf " +
                                        "'split[a][b];[a]palettegen[p];[b][p]paletteuse' '" + dir + "/animation.gif'";
            if (std::system(command.c_str()) != 0)
                std::cerr << "aoctomap online: no animation.gif (ffmpeg is missing or failed); the panels are in " << dir
                          << "/panels\n";
        }

        /// A run's median update and grid times, and median time and count of its replans (0
        /// without any).
        struct FrameTimes
        {
            double updateMedian, gridMedian, replanMedian;
            std::size_t replans;
        };

        FrameTimes frameTimes(const OnlineRun &run)
        {
            std::vector<double> update, grid, replan;
            for (const OnlineFrame &f : run.frames)
            {
                update.push_back(f.updateMs);
                grid.push_back(f.gridMs);
                if (f.replanMs >= 0)
                    replan.push_back(f.replanMs);
            }
            return {detail::median(update), detail::median(grid), replan.empty() ? 0.0 : detail::median(replan), replan.size()};
        }

        /// The JSON summary of one run.
        JsonObject summary(const OnlineConfig &config, const OnlineRun &run)
        {
            const FrameTimes times = frameTimes(run);
            JsonObject json;
            json.add("scene", config.scene + ":" + std::to_string(config.seed))
                .add("frames", run.frames.size())
                .add("static_path", run.staticPath)
                .add("reached_goal", run.reachedGoal)
                .add("collisions", run.collisions)
                .add("obstacle_hits", run.obstacleHits)
                .add("update_ms_median", times.updateMedian)
                .add("grid_ms_median", times.gridMedian)
                .add("replan_ms_median", times.replanMedian)
                .add("replans", times.replans)
                .add("leaf_size", run.leafSize)
                .add("tree_bytes_first", run.frames.front().mapBytes)
                .add("tree_bytes_last", run.frames.back().mapBytes);
            return json;
        }

        /// --runs N: seeds SEED .. SEED + N - 1, a JSON line each, then the totals.
        int runBatch(OnlineConfig config, int runs, const std::string &csvPath)
        {
            const std::uint64_t first = config.seed;
            int withPath = 0, reached = 0, collisions = 0, collided = 0, obstacleHits = 0;
            std::vector<double> update, grid, replan;
            std::ofstream csv;
            if (!csvPath.empty())
            {
                csv.open(csvPath);
                csv << "seed,frames,static_path,reached_goal,collisions,obstacle_hits,update_ms_median,grid_ms_median,replan_ms_median\n";
            }
            for (int k = 0; k < runs; ++k)
            {
                config.seed = first + static_cast<std::uint64_t>(k);
                std::cerr << "\ronline: run " << k + 1 << "/" << runs << "   " << std::flush;
                const OnlineRun run = runOnline(config, [](int, const Image *) {});
                std::cout << summary(config, run).str() << "\n";
                withPath += run.staticPath ? 1 : 0;
                reached += run.staticPath && run.reachedGoal ? 1 : 0;
                collisions += run.collisions;
                collided += run.collisions > 0 ? 1 : 0;
                obstacleHits += run.obstacleHits;
                const FrameTimes times = frameTimes(run);
                update.push_back(times.updateMedian);
                grid.push_back(times.gridMedian);
                replan.push_back(times.replanMedian);
                if (csv.is_open())
                    csv << config.seed << ',' << run.frames.size() << ',' << run.staticPath << ',' << run.reachedGoal << ','
                        << run.collisions << ',' << run.obstacleHits << ',' << update.back() << ',' << grid.back() << ','
                        << replan.back() << '\n';
            }
            std::cerr << "\n";
            std::cout << JsonObject()
                             .add("scene", config.scene)
                             .add("runs", runs)
                             .add("with_static_path", withPath)
                             .add("reached_goal", reached)
                             .add("runs_with_collisions", collided)
                             .add("collisions", collisions)
                             .add("obstacle_hits", obstacleHits)
                             .add("update_ms_median", detail::median(update))
                             .add("grid_ms_median", detail::median(grid))
                             .add("replan_ms_median", detail::median(replan))
                             .str()
                      << "\n";
            return 0;
        }
    }  // namespace

    int commandOnline(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("scene", po::value<std::string>()->required(), "perlin:SEED (2D) or shapes:SEED (3D)")(
            "frames", po::value<int>()->default_value(600),
            "frames at most (a scan every 0.1 s)")("speed", po::value<double>()->default_value(1.0), "robot speed, m/s")(
            "obstacles", po::value<int>()->default_value(5),
            "moving obstacles")("noise", po::value<double>()->default_value(0.01),
                                "range noise sigma, m")("out", po::value<std::string>(), "write the run into this new folder")(
            "sequence", po::value<std::string>(), "replay a recorded folder instead of the simulator")(
            "misses", po::value<std::string>(), "on|off: clear along beams without a return (default: on in 2D, off in 3D)")(
            "runs", po::value<int>()->default_value(1), "seeds SEED .. SEED + N - 1, a JSON line each and the totals")(
            "csv", po::value<std::string>(), "with --runs: one row per run");
        po::variables_map values;
        if (!parseOptions("online",
                          "--scene perlin:SEED|shapes:SEED [--frames N] [--speed V] [--obstacles K] [--noise SIGMA] "
                          "[--misses on|off] [--out DIR] [--sequence DIR] [--runs N [--csv FILE]]",
                          args, options, values))
            return 0;
        OnlineConfig config;
        parseScene(values["scene"].as<std::string>(), config);
        config.frames = atLeast(values, "frames", 1);
        config.speed = values["speed"].as<double>();
        if (!(config.speed > 0 && config.speed <= 10))
            throw UsageError("--speed " + std::to_string(config.speed) + ": expected (0, 10] m/s");
        config.obstacles = atLeast(values, "obstacles", 0);
        config.noise = values["noise"].as<double>();
        if (!(config.noise >= 0 && config.noise <= 1))
            throw UsageError("--noise " + std::to_string(config.noise) + ": expected [0, 1] m");
        if (values.count("misses"))
        {
            const std::string misses = values["misses"].as<std::string>();
            if (misses != "on" && misses != "off")
                throw UsageError("--misses " + misses + ": expected on or off");
            config.clearWithMisses = misses == "on";
        }
        if (values.count("sequence"))
            config.sequence = values["sequence"].as<std::string>();
        const int runs = atLeast(values, "runs", 1);
        if (runs > 1 && (values.count("out") || values.count("sequence")))
            throw UsageError("--runs " + std::to_string(runs) + ": runs many seeds, without --out or --sequence");
        std::string dir;
        if (values.count("out"))
        {
            dir = values["out"].as<std::string>();
            if (std::filesystem::exists(dir) && !std::filesystem::is_empty(dir))
                throw UsageError("--out " + dir + ": the folder exists and is not empty");
            std::filesystem::create_directories(dir + "/panels");
            config.record = dir + "/sequence";
            config.panelEvery = 1;
        }
        if (runs > 1)
            return runBatch(config, runs, values.count("csv") ? values["csv"].as<std::string>() : "");
        std::vector<Image> kept;  // every 10th panel, for the strip
        const OnlineRun run = runOnline(config, [&](int frame, const Image *panel) {
            std::cerr << "\ronline: frame " << frame + 1 << "/" << config.frames << std::flush;
            if (!panel)
                return;
            char name[32];
            std::snprintf(name, sizeof name, "/panels/%06d.png", frame);
            panel->writePng(dir + name);
            if (frame % 10 == 0)
                kept.push_back(*panel);
        });
        std::cerr << "\n";
        if (!dir.empty())
        {
            writeFramesCsv(dir + "/frames.csv", run);
            writeStrip(dir + "/strip.png", kept);
            writeAnimation(dir);
        }
        std::cout << summary(config, run).str() << "\n";
        return 0;
    }
}  // namespace aoctomap::cli
