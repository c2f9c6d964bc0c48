// What may be shared between threads (docs/thread_safety.md): const queries on one tree, one
// validity checker, and several planners (each its own) on one tree. Every thread's answers must
// equal the single-threaded ones; built with -DAOCTOMAP_TSAN=ON this also runs under
// ThreadSanitizer, which reports any data race.

#include "ompl/ompl_seed.h"

#include "aoctomap/ompl/jps_planner.h"
#include "aoctomap/ompl/tree_checkers.h"
#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/tree/adaptive_tree.h"

#include "planning/planning_support.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

using namespace aoctomap;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr int kThreads = 4;
    constexpr double kExtent = 24, kRadius = 0.2;

    /// Runs work(t) on kThreads threads at once and waits for all.
    template <typename Work>
    void onThreads(const Work &work)
    {
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&work, t] { work(t); });
        for (std::thread &thread : threads)
            thread.join();
    }

    /// A tree built on one thread (the build's own thread pool is not what this test is about).
    std::shared_ptr<const AdaptiveTree<2>> sharedTree(const PointCloud &cloud)
    {
        const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kExtent));
        return std::make_shared<const AdaptiveTree<2>>(cloud, TreeResolution::leafSize(0.25), region, 1);
    }

    std::vector<Eigen::Vector2d> randomPoints(std::size_t n, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.5, kExtent - 0.5);
        std::vector<Eigen::Vector2d> points(n);
        for (auto &p : points)
            p = {u(rng), u(rng)};
        return points;
    }
}  // namespace

TEST(ThreadSafety, ConstTreeQueriesFromSeveralThreads)
{
    const PointCloud cloud = test::obstacleCloud<2>(3, kExtent, 14, 0.15);
    const auto tree = sharedTree(cloud);
    const std::vector<Eigen::Vector2d> queries = randomPoints(400, 1);
    struct Answers
    {
        std::vector<AdaptiveTree<2>::NodeIndex> leaf;
        std::vector<double> nearest;
        std::vector<bool> blocked;
        std::vector<std::size_t> near, inBox;
    };
    const auto answer = [&](Answers &a) {
        for (std::size_t i = 0; i + 1 < queries.size(); ++i)
        {
            const Eigen::Vector2d &p = queries[i], &q = queries[i + 1];
            a.leaf.push_back(tree->leafAt(p));
            a.nearest.push_back(tree->nearest(p).distance);
            a.blocked.push_back(tree->anyPointNearSegment(p, q, kRadius));
            a.near.push_back(tree->pointsNearSegment(p, q, kRadius).size());
            a.inBox.push_back(tree->leavesInBox(Eigen::AlignedBox2d(p.cwiseMin(q), p.cwiseMax(q))).size());
        }
    };
    Answers reference;
    answer(reference);
    std::vector<Answers> answers(kThreads);
    onThreads([&](int t) { answer(answers[static_cast<std::size_t>(t)]); });
    for (const Answers &a : answers)
    {
        EXPECT_EQ(a.leaf, reference.leaf);
        EXPECT_EQ(a.nearest, reference.nearest);
        EXPECT_EQ(a.blocked, reference.blocked);
        EXPECT_EQ(a.near, reference.near);
        EXPECT_EQ(a.inBox, reference.inBox);
    }
}

TEST(ThreadSafety, SeveralGridPlannersShareOneTree)
{
    const PointCloud cloud = test::obstacleCloud<2>(4, kExtent, 14, 0.15);
    const auto tree = sharedTree(cloud);
    const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kExtent));
    GridPlannerOptions options;
    options.grid.depth = tree->depth() - 3;
    options.radius = kRadius;
    options.grid.inflation = 0.0;
    const std::vector<Eigen::Vector2d> ends = randomPoints(24, 2);
    const auto plans = [&] {
        GridPlanner<2> planner(*tree, region, options);  // one planner per thread: it has a workspace
        std::vector<std::vector<Eigen::Vector2d>> paths;
        for (std::size_t i = 0; i + 1 < ends.size(); i += 2)
            paths.push_back(planner.plan(ends[i], ends[i + 1]).path);
        return paths;
    };
    const auto reference = plans();
    EXPECT_GT(std::count_if(reference.begin(), reference.end(), [](const auto &p) { return !p.empty(); }), 3);
    std::vector<std::vector<std::vector<Eigen::Vector2d>>> results(kThreads);
    onThreads([&](int t) { results[static_cast<std::size_t>(t)] = plans(); });
    for (const auto &r : results)
        EXPECT_EQ(r, reference);
}

TEST(ThreadSafety, JpsPlannersShareATreeAndAValidityChecker)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const PointCloud cloud = test::obstacleCloud<2>(5, kExtent, 14, 0.15);
    const auto tree = sharedTree(cloud);
    const auto makeSpace = [] {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0, kExtent);
        return space;
    };
    // One validity checker for all threads (its queries are const). The state space, the motion
    // validator and the SimpleSetup are per thread: OMPL writes into a space's parameters when a
    // SpaceInformation is made from it, and counts motions in plain counters.
    auto sharedSi = std::make_shared<ob::SpaceInformation>(makeSpace());
    const auto checker = std::make_shared<ompl_bridge::TreeValidityChecker<2>>(sharedSi, tree, kRadius);
    const std::vector<Eigen::Vector2d> ends = randomPoints(16, 3);
    const auto solveAll = [&] {
        const auto space = makeSpace();
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker(checker);
        ss.getSpaceInformation()->setMotionValidator(
            std::make_shared<ompl_bridge::TreeMotionValidator<2>>(ss.getSpaceInformation(), tree, kRadius));
        auto planner = std::make_shared<ompl_bridge::JpsPlanner<2>>(ss.getSpaceInformation(), tree);
        planner->setBaseDepth(tree->depth() - 3);
        ss.setPlanner(planner);
        std::vector<double> lengths;
        for (std::size_t i = 0; i + 1 < ends.size(); i += 2)
        {
            ob::ScopedState<> start(space), goal(space);
            start[0] = ends[i].x(), start[1] = ends[i].y();
            goal[0] = ends[i + 1].x(), goal[1] = ends[i + 1].y();
            ss.clear();
            ss.setStartAndGoalStates(start, goal);
            const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(10.0));
            lengths.push_back(status == ob::PlannerStatus::EXACT_SOLUTION ? ss.getSolutionPath().length() : -1.0);
        }
        return lengths;
    };
    const std::vector<double> reference = solveAll();
    EXPECT_GT(std::count_if(reference.begin(), reference.end(), [](double l) { return l > 0; }), 2);
    std::vector<std::vector<double>> results(kThreads);
    onThreads([&](int t) { results[static_cast<std::size_t>(t)] = solveAll(); });
    for (const auto &r : results)
        EXPECT_EQ(r, reference);
}
