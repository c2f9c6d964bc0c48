// GridPlanner end to end: every path it reports passes the brute-force check, the outcomes for bad
// queries, and the paper's claim that adaptive + dynamic partition never fails where the fixed
// grid of the same cell size succeeds.

#include "planning_support.h"

#include "aoctomap/error.h"
#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/scenes/perlin_map.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

using namespace aoctomap;

namespace
{
    template <int D>
    using Vector = Eigen::Matrix<double, D, 1>;

    /// A random free point (more than r from every point) in the box, by rejection.
    template <int D>
    Vector<D> freePoint(const AdaptiveTree<D> &tree, std::mt19937_64 &rng, double extent, double r,
                        const Vector<D> &offset = Vector<D>::Zero())
    {
        std::uniform_real_distribution<double> u(0.5, extent - 0.5);  // inside the region
        while (true)
        {
            Vector<D> p;
            for (int a = 0; a < D; ++a)
                p[a] = offset[a] + u(rng);
            if (!tree.anyPointNear(p, r))
                return p;
        }
    }

    /// Random boxes of points in [0, 24]^D (test::obstacleCloud), the region and a tree of 0.25 m leaves.
    template <int D>
    struct ObstacleScene
    {
        static constexpr double kExtent = 24;
        PointCloud cloud;
        Eigen::AlignedBox<double, D> region;
        AdaptiveTree<D> tree;

        ObstacleScene(unsigned seed, int boxes)
          : cloud(test::obstacleCloud<D>(seed, kExtent, boxes, D == 2 ? 0.15 : 0.3))
          , region(Vector<D>::Zero(), Vector<D>::Constant(kExtent))
          , tree(cloud, TreeResolution::leafSize(0.25), region)
        {
        }
    };

    template <int D>
    void reportedPathsPassBruteForce(GridMapping mapping, int refine, double r, double inflation)
    {
        std::size_t found = 0, queries = 0;
        for (unsigned seed = 0; seed < (D == 2 ? 12u : 5u); ++seed)
        {
            const ObstacleScene<D> scene(seed, D == 2 ? 14 : 10);
            const double extent = scene.kExtent;
            const PointCloud &cloud = scene.cloud;
            const auto &region = scene.region;
            const AdaptiveTree<D> &tree = scene.tree;
            GridPlannerOptions options;
            options.grid.mapping = mapping;
            options.grid.depth = tree.depth() - 3;
            options.maxRefinements = refine;
            options.radius = r;
            options.grid.inflation = inflation;
            GridPlanner<D> planner(tree, region, options);
            std::mt19937_64 rng(seed);
            for (int q = 0; q < 6; ++q)
            {
                const Vector<D> start = freePoint<D>(tree, rng, extent, r), goal = freePoint<D>(tree, rng, extent, r);
                const PlanResult<D> result = planner.plan(start, goal);
                ++queries;
                if (!result.found())
                {
                    EXPECT_EQ(result.status, PlanStatus::NoPath) << result.message;
                    EXPECT_FALSE(result.message.empty());
                    EXPECT_TRUE(result.path.empty());
                    continue;
                }
                ++found;
                ASSERT_GE(result.path.size(), 2u);
                EXPECT_EQ(result.path.front(), start);
                EXPECT_EQ(result.path.back(), goal);
                EXPECT_EQ(test::brutePathProblem<D>(cloud, result.path, r, region), "") << "seed " << seed << " query " << q;
                EXPECT_NEAR(result.length, pathLength(result.path), 1e-9);
                EXPECT_LE(result.length, result.gridLength + 1e-9);
                EXPECT_GE(result.length, (goal - start).norm() - 1e-9);
            }
        }
        EXPECT_GT(found, queries / 3) << "the scenes are meant to be mostly solvable";
    }

    /// defaultInflation on base cells of r / 2 and r: with the fixed rule every free cell's centre
    /// lies more than r from every point (brute force over the points), and the full radius would
    /// have closed some of those cells, so the smaller inflation opens space.
    template <int D>
    void defaultInflationKeepsFreeCentresClear()
    {
        const double r = 0.2;
        for (unsigned seed = 0; seed < 4; ++seed)
        {
            const double extent = D == 2 ? 12 : 4;
            const PointCloud cloud = test::obstacleCloud<D>(seed, extent, 5, 0.13);
            const Eigen::AlignedBox<double, D> region(Vector<D>::Zero(), Vector<D>::Constant(extent));
            const AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(r / 2), region);
            for (const int depth : {tree.depth(), tree.depth() - 1})
            {
                const double s = tree.cellSize(depth), inflation = defaultInflation(r, s);
                ASSERT_NEAR(inflation, r - s / 2, 1e-12);
                const PartitionedGrid<D> grid(tree, region, {GridMapping::Fixed, depth, 0.5, inflation});
                const PartitionedGrid<D> full(tree, region, {GridMapping::Fixed, depth, 0.5, r});
                std::size_t tooClose = 0, opened = 0;
                for (std::size_t i = 0; i < grid.grid().cellCount(); ++i)
                {
                    const auto cell = grid.grid().cellAt(i);
                    if (grid.grid().occupied(cell))
                        continue;
                    const Vector<D> centre = grid.grid().cellCentre(cell);
                    double nearest = std::numeric_limits<double>::infinity();
                    for (const Point3 &p : cloud.points)
                        nearest = std::min(nearest, (Vector<D>(p.head<D>()) - centre).norm());
                    tooClose += nearest <= r ? 1 : 0;
                    opened += full.grid().occupied(cell) ? 1 : 0;
                }
                EXPECT_EQ(tooClose, 0u) << "seed " << seed << ", cells of " << s << " m: free centres within r of a point";
                EXPECT_GT(opened, 0u) << "seed " << seed << ", cells of " << s << " m";
            }
        }
        EXPECT_DOUBLE_EQ(defaultInflation(0.2, 1.0), 0.0) << "cells wider than 2 r get no inflation";
        EXPECT_DOUBLE_EQ(defaultInflation(0.0, 0.1), 0.0);
    }
}  // namespace

TEST(GridPlanner, DefaultInflationKeepsFreeCentresClear2d)
{
    defaultInflationKeepsFreeCentresClear<2>();
}
TEST(GridPlanner, DefaultInflationKeepsFreeCentresClear3d)
{
    defaultInflationKeepsFreeCentresClear<3>();
}

TEST(GridPlanner, FixedPathsPassBruteForce2d)
{
    reportedPathsPassBruteForce<2>(GridMapping::Fixed, 0, 0.1, 0.1);
}
TEST(GridPlanner, AdaptivePathsPassBruteForce2d)
{
    reportedPathsPassBruteForce<2>(GridMapping::Adaptive, 0, 0.1, 0.0);
}
TEST(GridPlanner, PartitionPathsPassBruteForce2d)
{
    reportedPathsPassBruteForce<2>(GridMapping::Adaptive, 3, 0.3, 0.0);
}
TEST(GridPlanner, PartitionPathsPassBruteForceInflated2d)
{
    reportedPathsPassBruteForce<2>(GridMapping::Adaptive, 3, 0.3, 0.3);
}
TEST(GridPlanner, PartitionPathsPassBruteForce3d)
{
    reportedPathsPassBruteForce<3>(GridMapping::Adaptive, 2, 0.2, 0.0);
}
TEST(GridPlanner, FixedPathsPassBruteForce3d)
{
    reportedPathsPassBruteForce<3>(GridMapping::Fixed, 1, 0.2, 0.2);
}

namespace
{
    /// Polishing keeps the route's validity and never lengthens it: the same queries with and
    /// without the corridor, and with the any-angle route too, all brute-force checked; some
    /// polished paths must come out shorter.
    template <int D>
    void polishNeverLengthens()
    {
        std::size_t shorter = 0, wholeShorter = 0, both = 0;
        for (unsigned seed = 0; seed < (D == 2 ? 8u : 4u); ++seed)
        {
            const double extent = 24;
            const double r = 0.2;
            const PointCloud cloud = test::obstacleCloud<D>(seed, extent, D == 2 ? 14 : 10, D == 2 ? 0.15 : 0.3);
            const Eigen::AlignedBox<double, D> region(Vector<D>::Zero(), Vector<D>::Constant(extent));
            const AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(0.25), region);
            GridPlannerOptions options;
            options.grid.depth = tree.depth() - 3;
            options.radius = r;
            options.grid.inflation = 0.0;
            options.corridorCells = 0;
            GridPlanner<D> plain(tree, region, options);
            options.corridorCells = 2;
            GridPlanner<D> polished(tree, region, options);
            options.anyAngleRoute = true;
            GridPlanner<D> anyAngle(tree, region, options);
            options.anyAngleRoute = false;
            options.corridorCells = std::numeric_limits<double>::infinity();
            GridPlanner<D> whole(tree, region, options);
            std::mt19937_64 rng(seed + 100);
            for (int q = 0; q < 6; ++q)
            {
                const Vector<D> start = freePoint<D>(tree, rng, extent, r), goal = freePoint<D>(tree, rng, extent, r);
                const PlanResult<D> a = plain.plan(start, goal), b = polished.plan(start, goal);
                ASSERT_EQ(a.found(), b.found()) << "polishing only runs after a path is found";
                if (!a.found())
                    continue;
                ++both;
                EXPECT_FALSE(a.polished);
                EXPECT_LE(b.length, a.length + 1e-9) << "seed " << seed << " query " << q;
                EXPECT_EQ(test::brutePathProblem<D>(cloud, b.path, r, region), "") << "seed " << seed << " query " << q;
                shorter += b.polished && b.length < a.length - 1e-6 ? 1 : 0;
                const PlanResult<D> c = anyAngle.plan(start, goal);
                ASSERT_TRUE(c.found());
                EXPECT_LE(c.length, b.length + 1e-9) << "seed " << seed << " query " << q;
                EXPECT_EQ(c.anyAngleRoute, c.length < b.length - 1e-9) << "seed " << seed << " query " << q;
                EXPECT_EQ(test::brutePathProblem<D>(cloud, c.path, r, region), "") << "seed " << seed << " query " << q;
                EXPECT_FALSE(b.anyAngleRoute);
                const PlanResult<D> w = whole.plan(start, goal);
                ASSERT_TRUE(w.found());
                EXPECT_LE(w.length, a.length + 1e-9) << "seed " << seed << " query " << q;
                EXPECT_EQ(test::brutePathProblem<D>(cloud, w.path, r, region), "") << "seed " << seed << " query " << q;
                wholeShorter += w.polished && w.length < a.length - 1e-6 ? 1 : 0;
            }
        }
        EXPECT_GT(both, 10u);
        EXPECT_GT(shorter, 0u) << "the corridor search should shorten some coarse paths";
        EXPECT_GT(wholeShorter, 0u) << "so should the search of the whole fine grid";
    }
}  // namespace

TEST(GridPlanner, PolishNeverLengthensAndStaysValid2d)
{
    polishNeverLengthens<2>();
}
TEST(GridPlanner, PolishNeverLengthensAndStaysValid3d)
{
    polishNeverLengthens<3>();
}

TEST(GridPlanner, BadQueriesGetTheirOwnStatus)
{
    const PointCloud cloud = test::obstacleCloud<2>(2, 24, 10, 0.15);
    const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(24));
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.5), region);
    GridPlannerOptions options;
    options.radius = 0.2;
    GridPlanner<2> planner(tree, region, options);
    const Eigen::Vector2d onPoint = cloud.points[10].head<2>();
    std::mt19937_64 rng(1);
    const Eigen::Vector2d free = freePoint<2>(tree, rng, 24, 0.2), other = freePoint<2>(tree, rng, 24, 0.2);
    EXPECT_EQ(planner.plan(onPoint, free).status, PlanStatus::InvalidStart);
    EXPECT_EQ(planner.plan(free, onPoint).status, PlanStatus::InvalidGoal);
    EXPECT_EQ(planner.plan(free, Eigen::Vector2d(30, 5)).status, PlanStatus::InvalidGoal);
    EXPECT_EQ(planner.plan(Eigen::Vector2d(std::nan(""), 1), free).status, PlanStatus::InvalidStart);
    const auto stopped = planner.plan(free, other, [] { return true; });
    EXPECT_EQ(stopped.status, PlanStatus::Timeout);
    EXPECT_TRUE(stopped.path.empty());

    GridPlannerOptions bad = options;
    bad.radius = -1;
    EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument);
    bad = options;
    bad.maxRefinements = -2;
    EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument);
    bad = options;
    bad.grid.inflation = -0.5;
    EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument);
    bad = options;
    bad.timeLimit = 0;
    EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument);
    bad = options;
    bad.corridorCells = -1;
    EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument);
    bad.corridorCells = std::nan("");
    EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument);
    for (const double tolerance : {-0.01, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        bad = options;
        bad.detourTolerance = tolerance;
        EXPECT_THROW(GridPlanner<2>(tree, region, bad), InvalidArgument) << tolerance;
    }
}

TEST(GridPlanner, WholeGridPolishTakesANeckTheCorridorMisses)
{
    // Perlin map 19 with the OMPL benchmark's setup (1.5 m cells, partition and polish at 3/16 m):
    // the shortest route passes a neck the coarse grid closes, away from both the coarse route and
    // the straight line, so the corridor polish cannot reach it (213.7 m) and the whole fine grid
    // can (206.4 m; RRT* and BIT* after 1 s: 205.6-206.3 m).
    PerlinMapOptions mapOptions;
    mapOptions.seed = 19;
    const PerlinMap map(mapOptions);
    const PointCloud cloud = map.samplePoints();
    const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 150));
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.375), region);
    GridPlannerOptions options;
    options.radius = 0.2;
    options.grid.inflation = 0.0;
    options.grid.depth = tree.depth() - 2;
    const Eigen::Vector2d start = map.start().head<2>(), goal = map.goal().head<2>();
    const PlanResult<2> corridor = GridPlanner<2>(tree, region, options).plan(start, goal);
    options.corridorCells = std::numeric_limits<double>::infinity();
    const PlanResult<2> whole = GridPlanner<2>(tree, region, options).plan(start, goal);
    ASSERT_TRUE(corridor.found());
    ASSERT_TRUE(whole.found());
    EXPECT_LT(whole.length, 0.98 * corridor.length);
    EXPECT_GT(whole.length, (goal - start).norm());
    EXPECT_EQ(test::brutePathProblem<2>(cloud, whole.path, options.radius, region), "");
}

TEST(GridPlanner, EnclosedGoalIsNoPathAtTheResolutionLimit)
{
    // A closed ring of points around the goal: no refinement opens it.
    PointCloud cloud;
    for (int i = 0; i < 2000; ++i)
    {
        const double a = 2 * M_PI * i / 2000;
        cloud.points.emplace_back(12 + 3 * std::cos(a), 12 + 3 * std::sin(a), 0);
    }
    cloud.points.emplace_back(0, 0, 0);
    cloud.points.emplace_back(24, 24, 0);
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.25));
    GridPlannerOptions options;
    options.grid.depth = tree.depth() - 3;
    options.radius = 0.1;
    GridPlanner<2> planner(tree, tree.domain(), options);
    const PlanResult<2> result = planner.plan(Eigen::Vector2d(2, 2), Eigen::Vector2d(12, 12));
    EXPECT_EQ(result.status, PlanStatus::NoPath);
    EXPECT_NE(result.message.find("resolution limit"), std::string::npos) << result.message;
    EXPECT_GT(result.refinements, 0u);
    EXPECT_DOUBLE_EQ(result.cellSize, tree.leafSize());
}

TEST(GridPlanner, PartitionNeverFailsWhereTheFixedGridSucceeds)
{
    // The paper's claim, over 200 of the 35k-point Perlin maps (samples 0.62 m apart, so the
    // robot radius is 0.7 m to keep the obstacles solid; the maps' start and goal keep 1 m). Both
    // grids are inflated by the radius.
    std::size_t fixedSolved = 0, partitionSolved = 0;
    for (std::uint64_t seed = 0; seed < 200; ++seed)
    {
        const PerlinMap map(PerlinMap::small(seed));
        const PointCloud cloud = map.samplePoints();
        const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(3.0 / 8));
        const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d(200, 150));
        const Eigen::Vector2d start = map.start().head<2>(), goal = map.goal().head<2>();
        GridPlannerOptions options;
        options.radius = 0.7;
        options.grid.depth = tree.depth() - 3;
        options.grid.mapping = GridMapping::Fixed;
        options.maxRefinements = 0;
        const PlanResult<2> fixedResult = GridPlanner<2>(tree, region, options).plan(start, goal);
        options.grid.mapping = GridMapping::Adaptive;
        options.maxRefinements = 3;
        const PlanResult<2> partition = GridPlanner<2>(tree, region, options).plan(start, goal);
        fixedSolved += fixedResult.found() ? 1 : 0;
        partitionSolved += partition.found() ? 1 : 0;
        if (fixedResult.found())
        {
            EXPECT_TRUE(partition.found()) << "seed " << seed << ": " << partition.message;
        }
        if (partition.found())
        {
            EXPECT_EQ(test::brutePathProblem<2>(cloud, partition.path, 0.7, region), "") << "seed " << seed;
        }
    }
    EXPECT_GT(fixedSolved, 20u);
    EXPECT_GT(partitionSolved, fixedSolved);
}

TEST(GridPlanner, AlignedCellsAreTheLastResortOfTheAdaptivePartition)
{
    // Perlin map 428 at a 3 m base cell: a neck that the fixed grid at s/8 passes and the
    // staggered adaptive marks at s/8 close. The fixed rule at the finest level opens it.
    PerlinMapOptions mapOptions;
    mapOptions.seed = 428;
    const PerlinMap map(mapOptions);
    const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d(200, 150));
    const AdaptiveTree<2> tree(map.samplePoints(), TreeResolution::leafSize(3.0 / 8), region);
    GridPlannerOptions options;
    options.grid.depth = tree.depth() - 3;
    options.radius = 0.2;
    options.grid.inflation = 0.0;
    GridPlanner<2> planner(tree, region, options);
    const PlanResult<2> result = planner.plan(map.start().head<2>(), map.goal().head<2>());
    ASSERT_TRUE(result.found()) << result.message;
    EXPECT_EQ(result.cellSize, 3.0 / 8);
    EXPECT_EQ(test::brutePathProblem<2>(map.samplePoints(), result.path, 0.2, region), "");
    // Without partition levels there is no finest level to fall back to: adaptive at 3 m fails.
    options.maxRefinements = 0;
    GridPlanner<2> coarse(tree, region, options);
    EXPECT_FALSE(coarse.plan(map.start().head<2>(), map.goal().head<2>()).found());
}

TEST(GridPlanner, FarFromTheOriginAndOnAPlane)
{
    // The same obstacles 10^6 m from the origin: paths still pass the brute-force check. And a 3D
    // cloud that is one flat wall: the plan goes around its edge.
    const double extent = 24, r = 0.2;
    PointCloud cloud = test::obstacleCloud<2>(2, extent, 14, 0.15);
    for (Point3 &p : cloud.points)
        p += Point3(1e6, -1e6, 0);
    const Eigen::AlignedBox2d region(Eigen::Vector2d(1e6, -1e6), Eigen::Vector2d(1e6 + extent, -1e6 + extent));
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.25), region);
    GridPlannerOptions options;
    options.grid.depth = tree.depth() - 3;
    options.radius = r;
    options.grid.inflation = 0.0;
    GridPlanner<2> planner(tree, region, options);
    std::mt19937_64 rng(5);
    int found = 0;
    for (int q = 0; q < 8; ++q)
    {
        const Eigen::Vector2d start = freePoint<2>(tree, rng, extent, r, Eigen::Vector2d(1e6, -1e6));
        const Eigen::Vector2d goal = freePoint<2>(tree, rng, extent, r, Eigen::Vector2d(1e6, -1e6));
        const PlanResult<2> result = planner.plan(start, goal);
        if (!result.found())
            continue;
        ++found;
        EXPECT_EQ(test::brutePathProblem<2>(cloud, result.path, r, region), "") << "query " << q;
    }
    EXPECT_GT(found, 3);

    PointCloud wall;
    for (double y = 0; y <= 8; y += 0.1)
        for (double z = 0; z <= 10; z += 0.1)
            wall.points.emplace_back(5, y, z);
    const Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 10, 10));
    const AdaptiveTree<3> tree3(wall, TreeResolution::leafSize(0.25), box);
    GridPlannerOptions options3;
    options3.grid.depth = tree3.depth() - 1;
    options3.radius = r;
    GridPlanner<3> planner3(tree3, box, options3);
    const PlanResult<3> around = planner3.plan(Eigen::Vector3d(2, 2, 5), Eigen::Vector3d(8, 2, 5));
    ASSERT_TRUE(around.found()) << around.message;
    EXPECT_EQ(test::brutePathProblem<3>(wall, around.path, r, box), "");
    EXPECT_GT(around.length, 6.0 + 1.0) << "the wall forces a detour past y = 8";
}

TEST(GridPlanner, DefaultDepthsFollowTheRadiusAndTheBudget)
{
    const PointCloud cloud = test::obstacleCloud<3>(2, 24, 6, 0.3);
    const AdaptiveTree<3> tree(cloud, TreeResolution::leafSize(0.1));
    // A region whose grid of leaves fits the budget (the whole domain's does not).
    const Eigen::AlignedBox3d region(tree.domain().min(), tree.domain().min() + Eigen::Vector3d::Constant(12));
    for (const double r : {0.05, 0.2, 0.5, 3.0})
    {
        const GridDepths depths = defaultGridDepths<3>(tree, region, GridMapping::Adaptive, r, std::size_t{1} << 24);
        const double base = tree.cellSize(depths.base), finest = tree.cellSize(depths.base + depths.refinements);
        if (depths.base < tree.depth())
        {
            EXPECT_LE(base, r / 2) << "r " << r;
            EXPECT_GT(tree.cellSize(depths.base - 1), r / 2) << "r " << r << ": the coarsest such cells";
        }
        else
            EXPECT_GT(base, r / 2 - tree.leafSize()) << "the leaves, where r / 2 is finer";
        EXPECT_GE(depths.refinements, 1);
        EXPECT_TRUE(finest >= r / 4 - 1e-12 || depths.refinements == 1) << "r " << r << ": cells of r / 4, or one level";
        EXPECT_TRUE(depths.refinements == 3 || tree.cellSize(depths.base + depths.refinements + 1) < r / 4)
            << "r " << r << ": the finest such cells, at most 3 levels";
    }
    // A budget the base grid would exceed: coarser base cells, still a grid within it.
    const GridDepths tight = defaultGridDepths<3>(tree, region, GridMapping::Adaptive, 0.2, 5000);
    EXPECT_LE(PartitionedGrid<3>::cellsOver(tree, region, GridMapping::Adaptive, tight.base), 5000);
    EXPECT_NO_THROW(PartitionedGrid<3>(tree, region, {GridMapping::Adaptive, tight.base, 0.5, 0.2, 5000}));
    EXPECT_LT(tight.base, defaultGridDepths<3>(tree, region, GridMapping::Adaptive, 0.2, std::size_t{1} << 24).base);
    EXPECT_EQ(defaultGridDepths<3>(tree, region, GridMapping::Adaptive, 0, std::size_t{1} << 24).base, tree.depth())
        << "r = 0: the leaves";
    // A given base is kept; 3 m cells and r = 0.2 m: 3 levels (r / 4 would take 5).
    const GridDepths given = defaultGridDepths<3>(tree, region, GridMapping::Adaptive, 0.2, std::size_t{1} << 24, 3);
    EXPECT_EQ(given.base, 3);
    EXPECT_EQ(given.refinements, 3);
}

TEST(GridPlanner, APointRobotGoesAroundAPointOnItsStraightLine)
{
    // r = 0, three equal points on the diagonal from start to goal, and a few elsewhere: the
    // straight line touches them, so the path must bend (found by fuzzing).
    PointCloud cloud;
    for (const auto &[x, y] : std::vector<std::pair<double, double>>{{0, 0.15234375},
                                                                     {9.03515625, 9.03515625},
                                                                     {9.03515625, 9.03515625},
                                                                     {9.03515625, 9.03515625},
                                                                     {9.03515625, 0.03515625},
                                                                     {-69.2734375, -69.2734375},
                                                                     {19.7265625, 112.0625},
                                                                     {10.25, 111.3984375}})
        cloud.points.emplace_back(x, y, 0.0);
    const AdaptiveTree<2> tree(cloud, TreeResolution::depth(13));
    GridPlannerOptions options;
    options.grid.depth = 6;
    options.radius = 0;
    options.maxRefinements = 2;
    GridPlanner<2> planner(tree, tree.domain(), options);
    const Eigen::Vector2d lo = tree.domain().min(), hi = tree.domain().max();
    const Eigen::Vector2d start = lo + 0.01 * (hi - lo), goal = lo + 0.99 * (hi - lo);
    ASSERT_EQ(test::bruteSegmentDistance(Eigen::Vector2d(9.03515625, 9.03515625), start, goal), 0.0);
    const PlanResult<2> result = planner.plan(start, goal);
    ASSERT_TRUE(result.found()) << result.message;
    EXPECT_GT(result.path.size(), 2u);
    EXPECT_EQ(test::brutePathProblem<2>(cloud, result.path, 0, tree.domain()), "");
}

namespace
{
    /// Every blocked query planned twice, with the one-waypoint detour and without: a detour is a
    /// clear path through one waypoint within the tolerance of the straight line (so of the
    /// searched path too), checked here by brute force; where none is taken, the answer is the
    /// search's, unchanged; a path the search finds is never lost.
    template <int D>
    void detoursStayWithinTheirTolerance()
    {
        const double r = 0.3, tolerance = 0.05;
        std::size_t blocked = 0, detours = 0;
        for (unsigned seed = 0; seed < (D == 2 ? 16u : 6u); ++seed)
        {
            const ObstacleScene<D> scene(seed, D == 2 ? 10 : 8);
            GridPlannerOptions options;
            options.grid.depth = scene.tree.depth() - 2;
            options.radius = r;
            GridPlanner<D> searching(scene.tree, scene.region, options);
            options.detourTolerance = tolerance;
            GridPlanner<D> detouring(scene.tree, scene.region, options);
            std::mt19937_64 rng(seed);
            for (int q = 0; q < 12; ++q)
            {
                const Vector<D> start = freePoint<D>(scene.tree, rng, scene.kExtent, r),
                                goal = freePoint<D>(scene.tree, rng, scene.kExtent, r);
                if (!scene.tree.anyPointNearSegment(start, goal, r))
                    continue;
                ++blocked;
                const PlanResult<D> searched = searching.plan(start, goal), result = detouring.plan(start, goal);
                EXPECT_FALSE(searched.detour);
                if (!result.detour)
                {
                    EXPECT_EQ(result.status, searched.status) << "seed " << seed << " query " << q;
                    EXPECT_EQ(result.path, searched.path) << "seed " << seed << " query " << q;
                    continue;
                }
                ++detours;
                ASSERT_TRUE(result.found());
                ASSERT_EQ(result.path.size(), 3u);
                EXPECT_EQ(result.path.front(), start);
                EXPECT_EQ(result.path.back(), goal);
                EXPECT_EQ(test::brutePathProblem<D>(scene.cloud, result.path, r, scene.region), "")
                    << "seed " << seed << " query " << q;
                EXPECT_NEAR(result.length, pathLength(result.path), 1e-9);
                EXPECT_LE(result.length, (1 + tolerance) * (goal - start).norm() + 1e-9);
                EXPECT_EQ(result.expanded, 0u) << "no search ran";
                if (searched.found())
                {
                    EXPECT_LE(result.length, (1 + tolerance) * searched.length + 1e-9);
                }
            }
        }
        EXPECT_GT(detours, 0u) << "the scenes are meant to offer short detours";
        EXPECT_LT(detours, blocked) << "and queries that need the search";
    }
}  // namespace

TEST(GridPlanner, DetoursStayWithinTheirTolerance2D)
{
    detoursStayWithinTheirTolerance<2>();
}
TEST(GridPlanner, DetoursStayWithinTheirTolerance3D)
{
    detoursStayWithinTheirTolerance<3>();
}

TEST(GridPlanner, ADetourPassesABlobButNotAWall)
{
    // A blob of 0.4 m on the line from (1, 5) to (19, 5): a waypoint 0.8 m off the line passes it
    // for 1.8% of length. A wall across the map from y = 0 to 10 leaves no detour: the search
    // answers, through the gap at its top.
    const double r = 0.2;
    PointCloud blob, wall;
    for (double x = 9.8; x <= 10.2; x += 0.05)
        for (double y = 4.8; y <= 5.2; y += 0.05)
            blob.points.emplace_back(x, y, 0.0);
    for (double y = 0; y <= 9; y += 0.05)
        wall.points.emplace_back(10, y, 0.0);
    const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 10));
    const Eigen::Vector2d start(1, 5), goal(19, 5);
    GridPlannerOptions options;
    options.radius = r;
    options.detourTolerance = kDefaultDetourTolerance;
    const AdaptiveTree<2> blobTree(blob, TreeResolution::leafSize(0.1), region);
    const PlanResult<2> around = GridPlanner<2>(blobTree, region, options).plan(start, goal);
    ASSERT_TRUE(around.found()) << around.message;
    EXPECT_TRUE(around.detour);
    EXPECT_EQ(test::brutePathProblem<2>(blob, around.path, r, region), "");
    EXPECT_LE(around.length, (1 + kDefaultDetourTolerance) * 18 + 1e-9);
    const AdaptiveTree<2> wallTree(wall, TreeResolution::leafSize(0.1), region);
    const PlanResult<2> over = GridPlanner<2>(wallTree, region, options).plan(start, goal);
    ASSERT_TRUE(over.found()) << over.message;
    EXPECT_FALSE(over.detour);
    EXPECT_GT(over.expanded, 0u);
    EXPECT_EQ(test::brutePathProblem<2>(wall, over.path, r, region), "");
}
