// The floor of OMPL's Benchmark timing: what ompl::tools::Benchmark reports as "time REAL" for a
// planner whose solve() takes a known time and then adds an exact solution. OMPL 1.5 times
// `planner->solve(ptc, 0.1)`, which starts a thread to evaluate the termination condition; that
// thread sleeps in 1 ms steps and is joined when solve() returns, so a solve that ends while it
// sleeps is reported when the sleep ends. Any planner's first solution time in
// ompl_benchmark_perlin sits on this floor unless it is faster than the thread's start.
// Usage: bench_ompl_floor [--runs R] [--csv OUT]   (R runs per solve time, default 40)

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /// Spins for a fixed time, then reports the straight line from start to goal as its solution.
    class FixedTimePlanner : public ob::Planner
    {
    public:
        FixedTimePlanner(const ob::SpaceInformationPtr &si, double solveMs)
          : ob::Planner(si, "solve_" + std::to_string(solveMs).substr(0, 4) + "ms"), solveMs_(solveMs)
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

    std::string argument(int argc, char **argv, const std::string &flag, const std::string &fallback)
    {
        for (int i = 1; i + 1 < argc; ++i)
            if (argv[i] == flag)
                return argv[i + 1];
        return fallback;
    }

    double quantile(std::vector<double> v, double q)
    {
        std::sort(v.begin(), v.end());
        return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
    }
}  // namespace

int main(int argc, char **argv)
{
    const int runs = std::stoi(argument(argc, argv, "--runs", "40"));
    const std::string csvPath = argument(argc, argv, "--csv", "");
    if (runs < 1)
    {
        std::cerr << "usage: bench_ompl_floor [--runs R] [--csv OUT]\n";
        return 2;
    }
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
        std::printf("| %.1f | %.3f | %.3f | %.3f |\n", solveMs[i], quantile(times, 0.5), quantile(times, 0.1), quantile(times, 0.9));
        if (csv.is_open())
            csv << solveMs[i] << "," << times.size() << "," << quantile(times, 0.5) << "," << quantile(times, 0.1) << ","
                << quantile(times, 0.9) << "\n";
    }
    return 0;
}
