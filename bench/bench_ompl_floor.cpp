// The floor of OMPL's Benchmark timing: what ompl::tools::Benchmark reports as "time REAL" for a
// planner whose solve() takes a known time and then adds an exact solution. OMPL 1.5 times
// `planner->solve(ptc, 0.1)`, which starts a thread to evaluate the termination condition; that
// thread sleeps in 1 ms steps and is joined when solve() returns, so a solve that ends while it
// sleeps is reported when the sleep ends. Any planner's first solution time in
// ompl_benchmark_perlin sits on this floor unless it is faster than the thread's start.
// Usage: bench_ompl_floor [--runs R] [--csv OUT]   (R runs per solve time, default 40)

#include "bench_common.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace aoctomap;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace po = boost::program_options;

namespace
{
    /// Spins for a fixed time, then reports the straight line from start to goal as its solution.
    class FixedTimePlanner : public ob::Planner
    {
    public:
        FixedTimePlanner(const ob::SpaceInformationPtr &si, double solveMs)
          : ob::Planner(si, "solve_" + std::to_string(solveMs).substr(0, 4) + "ms")
          , solveMs_(solveMs)
        {
        }

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
        {
            const auto start = std::chrono::steady_clock::now();
            while (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() < solveMs_)
            {
            }
            const ob::State *goal = pdef_->getGoal()->as<ob::GoalState>()->getState();
            pdef_->addSolutionPath(std::make_shared<og::PathGeometric>(si_, pdef_->getStartState(0), goal));
            return ob::PlannerStatus::EXACT_SOLUTION;
        }

    private:
        double solveMs_;
    };

    int runBench(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("runs", po::value<int>()->default_value(40), "runs per solve time, 1 to 100000")(
            "csv", po::value<std::string>(), "write solve_ms,runs,reported_median_ms,reported_p10_ms,reported_p90_ms");
        po::variables_map values;
        if (!cli::parseOptions("bench_ompl_floor", "[--runs R] [--csv OUT]", args, options, values))
            return 0;
        const int runs = values["runs"].as<int>();
        if (runs < 1 || runs > 100000)
            throw cli::UsageError("--runs " + std::to_string(runs) + ": expected 1 to 100000");
        const std::string csvPath = values.count("csv") ? values["csv"].as<std::string>() : "";
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0, 10);
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker([](const ob::State *) { return true; });
        ob::ScopedState<> start(space), goal(space);
        start[0] = start[1] = 1;
        goal[0] = goal[1] = 9;
        ss.setStartAndGoalStates(start, goal);

        const std::vector<double> solveMs{0, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.5, 2.0};
        ompl::tools::Benchmark benchmark(ss, "harness_floor");
        for (const double ms : solveMs)
            benchmark.addPlanner(std::make_shared<FixedTimePlanner>(ss.getSpaceInformation(), ms));
        // The same request as ompl_benchmark_perlin's (1 s limit, no progress sampling).
        benchmark.benchmark(ompl::tools::Benchmark::Request(1.0, 4096.0, static_cast<unsigned>(runs), 70.0, false, false, false));

        std::ofstream csv;
        if (!csvPath.empty())
        {
            csv.open(csvPath);
            csv << "solve_ms,runs,reported_median_ms,reported_p10_ms,reported_p90_ms\n";
        }
        std::printf("| solve() takes (ms) | reported median (ms) | p10 | p90 |\n|---|---|---|---|\n");
        const auto &planners = benchmark.getRecordedExperimentData().planners;
        for (std::size_t i = 0; i < planners.size(); ++i)
        {
            std::vector<double> times;
            for (const auto &run : planners[i].runs)
                times.push_back(1000 * std::stod(run.at("time REAL")));
            // Nearest-rank median: the runs fall in two modes (escaped or on the floor), and the mean of
            // the middle two would be a time no run took.
            const double median = bench::percentile(times, 0.5), p10 = bench::percentile(times, 0.1),
                         p90 = bench::percentile(times, 0.9);
            std::printf("| %.1f | %.3f | %.3f | %.3f |\n", solveMs[i], median, p10, p90);
            if (csv.is_open())
                csv << solveMs[i] << "," << times.size() << "," << median << "," << p10 << "," << p90 << "\n";
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("bench_ompl_floor", argc, argv, runBench);
}
