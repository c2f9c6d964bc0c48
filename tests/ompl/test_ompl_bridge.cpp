// The OMPL bridge: the checkers against brute force, the exact motion check against OMPL's
// discrete one on a thin wall, and JpsPlanner through SimpleSetup (2D, 3D, SE2) with
// PathGeometric::check() and an independent clearance check, and the statuses of bad problems.

#include "../planning/planning_support.h"
#include "ompl/ompl_seed.h"

#include "aoctomap/ompl/jps_planner.h"
#include "aoctomap/ompl/tree_checkers.h"
#include "aoctomap/ompl/tree_projection.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace aoctomap;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_bridge::JpsPlanner;
using ompl_bridge::TreeMotionValidator;
using ompl_bridge::TreeValidityChecker;

namespace
{
    constexpr double kExtent = 24;

    template <int D>
    std::shared_ptr<ob::RealVectorStateSpace> boxSpace()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(D);
        space->setBounds(0, kExtent);
        return space;
    }

    template <int D>
    struct Scene
    {
        PointCloud cloud;
        std::shared_ptr<const AdaptiveTree<D>> tree;
    };

    template <int D>
    Scene<D> scene(unsigned seed)
    {
        Scene<D> s;
        s.cloud = test::obstacleCloud<D>(seed, kExtent, D == 2 ? 14 : 10, D == 2 ? 0.15 : 0.3);
        const Eigen::AlignedBox<double, D> box(Eigen::Matrix<double, D, 1>::Zero(),
                                               Eigen::Matrix<double, D, 1>::Constant(kExtent));
        s.tree = std::make_shared<const AdaptiveTree<D>>(s.cloud, TreeResolution::leafSize(0.25), box);
        return s;
    }

    /// SimpleSetup with the tree's checkers and JpsPlanner (partition down to a quarter metre).
    template <int D>
    og::SimpleSetup setup(const Scene<D> &s, const ob::StateSpacePtr &space, double r)
    {
        og::SimpleSetup ss(space);
        const auto si = ss.getSpaceInformation();
        ss.setStateValidityChecker(std::make_shared<TreeValidityChecker<D>>(si, s.tree, r));
        si->setMotionValidator(std::make_shared<TreeMotionValidator<D>>(si, s.tree, r));
        auto planner = std::make_shared<JpsPlanner<D>>(si, s.tree);
        planner->setBaseDepth(s.tree->depth() - 3);
        ss.setPlanner(planner);
        return ss;
    }

    template <int D>
    Eigen::Matrix<double, D, 1> positionOf(const ob::State *state)
    {
        Eigen::Matrix<double, D, 1> p;
        for (int a = 0; a < D; ++a)
            p[a] = state->as<ob::RealVectorStateSpace::StateType>()->values[a];
        return p;
    }

    /// A random valid state of the setup, by rejection.
    void randomValid(og::SimpleSetup &ss, ob::ScopedState<> &state, std::mt19937_64 &rng, unsigned dim)
    {
        std::uniform_real_distribution<double> u(0.5, kExtent - 0.5);
        do
            for (unsigned a = 0; a < dim; ++a)
                state[a] = u(rng);
        while (!ss.getStateValidityChecker()->isValid(state.get()));
    }

    /// A seeded random valid start and goal, set on the setup; returned for the tests that use
    /// them again.
    std::pair<ob::ScopedState<>, ob::ScopedState<>> setRandomProblem(og::SimpleSetup &ss, std::uint64_t seed, unsigned dim)
    {
        std::mt19937_64 rng(seed);
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        randomValid(ss, start, rng, dim);
        randomValid(ss, goal, rng, dim);
        ss.setStartAndGoalStates(start, goal);
        return {start, goal};
    }

    template <int D>
    void solvesAndChecks(bool anyAngle = false)
    {
        std::size_t solved = 0;
        for (unsigned seed = 0; seed < 6; ++seed)
        {
            const Scene<D> s = scene<D>(seed);
            const double r = 0.2;
            og::SimpleSetup ss = setup<D>(s, boxSpace<D>(), r);
            ASSERT_TRUE(ss.getPlanner()->params().setParam("any_angle", anyAngle ? "1" : "0"));
            const auto [start, goal] = setRandomProblem(ss, seed, D);
            const ob::PlannerStatus status = ss.solve(5.0);
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
            {
                EXPECT_EQ(status, ob::PlannerStatus::ABORT) << "seed " << seed;
                continue;
            }
            ++solved;
            og::PathGeometric &path = ss.getSolutionPath();
            EXPECT_TRUE(path.check()) << "seed " << seed;
            std::vector<Eigen::Matrix<double, D, 1>> vertices;
            for (const ob::State *state : path.getStates())
                vertices.push_back(positionOf<D>(state));
            EXPECT_EQ(vertices.front(), positionOf<D>(start.get()));
            EXPECT_EQ(vertices.back(), positionOf<D>(goal.get()));
            const Eigen::AlignedBox<double, D> box(Eigen::Matrix<double, D, 1>::Zero(),
                                                   Eigen::Matrix<double, D, 1>::Constant(kExtent));
            EXPECT_EQ(test::brutePathProblem<D>(s.cloud, vertices, r, box), "") << "seed " << seed;
            ob::PlannerData data(ss.getSpaceInformation());
            ss.getPlannerData(data);
            EXPECT_EQ(data.properties.count("expanded INTEGER"), 1u);
            EXPECT_EQ(data.numVertices(), path.getStateCount());
        }
        EXPECT_GE(solved, 3u);
    }
}  // namespace

TEST(OmplBridge, ValidityAndClearanceMatchBruteForce)
{
    const Scene<2> s = scene<2>(4);
    const double r = 0.3;
    auto si = std::make_shared<ob::SpaceInformation>(boxSpace<2>());
    const TreeValidityChecker<2> checker(si, s.tree, r);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-1, kExtent + 1);
    ob::ScopedState<> state(si);
    for (int i = 0; i < 2000; ++i)
    {
        state[0] = u(rng);
        state[1] = u(rng);
        double nearest = std::numeric_limits<double>::infinity();
        for (const Point3 &p : s.cloud.points)
            nearest = std::min(nearest, (p.head<2>() - Eigen::Vector2d(state[0], state[1])).norm());
        const bool inside = state[0] >= 0 && state[0] <= kExtent && state[1] >= 0 && state[1] <= kExtent;
        EXPECT_EQ(checker.isValid(state.get()), inside && nearest > r);
        EXPECT_NEAR(checker.clearance(state.get()), nearest - r, 1e-12);
    }
    EXPECT_THROW(TreeValidityChecker<2>(si, nullptr, r), ompl::Exception);
    EXPECT_THROW(TreeValidityChecker<2>(si, s.tree, -1), ompl::Exception);
    EXPECT_THROW(TreeValidityChecker<3>(si, std::make_shared<const AdaptiveTree<3>>(), r), ompl::Exception);
}

TEST(OmplBridge, ExactMotionCheckSeesAThinWallTheDiscreteOneSkips)
{
    // A wall of points along x = 12 (1 cm apart), robot radius 1 cm: a band 4 cm wide, thinner than
    // OMPL's default step (1% of the space's extent, 34 cm here).
    PointCloud cloud;
    for (double y = 0; y <= kExtent; y += 0.01)
        cloud.points.emplace_back(12, y, 0);
    auto tree = std::make_shared<const AdaptiveTree<2>>(
        cloud, TreeResolution::leafSize(0.25), Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kExtent)));
    auto si = std::make_shared<ob::SpaceInformation>(boxSpace<2>());
    si->setStateValidityChecker(std::make_shared<TreeValidityChecker<2>>(si, tree, 0.01));
    si->setup();
    ob::ScopedState<> a(si), b(si);
    a[0] = 10.0;
    a[1] = 5;
    b[0] = 13.9;
    b[1] = 5;
    const ob::DiscreteMotionValidator discrete(si);
    ASSERT_TRUE(discrete.checkMotion(a.get(), b.get())) << "the premise: OMPL's sampling steps over the wall";
    const TreeMotionValidator<2> exact(si, tree, 0.01);
    EXPECT_FALSE(exact.checkMotion(a.get(), b.get()));
    ob::ScopedState<> last(si);
    std::pair<ob::State *, double> lastValid{last.get(), 0.0};
    EXPECT_FALSE(exact.checkMotion(a.get(), b.get(), lastValid));
    // The motion is valid until the robot's radius before the wall: x = 11.99, fraction 1.99 / 3.9.
    EXPECT_NEAR(lastValid.second, 1.99 / 3.9, 1e-5);
    EXPECT_NEAR(last[0], 11.99, 1e-4);
    b[0] = 11.5;
    EXPECT_TRUE(exact.checkMotion(a.get(), b.get()));
}

TEST(OmplBridge, JpsPlannerSolves2d)
{
    solvesAndChecks<2>();
}
TEST(OmplBridge, JpsPlannerSolves3d)
{
    solvesAndChecks<3>();
}
TEST(OmplBridge, JpsPlannerWithTheAnyAngleRouteSolves2d)
{
    solvesAndChecks<2>(true);
}
TEST(OmplBridge, JpsPlannerWithTheAnyAngleRouteSolves3d)
{
    solvesAndChecks<3>(true);
}

TEST(OmplBridge, JpsPlannerOnSe2KeepsTheStartOrientation)
{
    const Scene<2> s = scene<2>(1);
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(kExtent);
    space->setBounds(bounds);
    og::SimpleSetup ss = setup<2>(s, space, 0.2);
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(1, 1);
    start->setYaw(0.5);
    goal->setXY(23, 23);
    goal->setYaw(-1);
    ASSERT_TRUE(ss.getStateValidityChecker()->isValid(start.get()));
    ASSERT_TRUE(ss.getStateValidityChecker()->isValid(goal.get()));
    ss.setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &states = ss.getSolutionPath().getStates();
    EXPECT_DOUBLE_EQ(states.front()->as<ob::SE2StateSpace::StateType>()->getYaw(), 0.5);
    EXPECT_DOUBLE_EQ(states.back()->as<ob::SE2StateSpace::StateType>()->getYaw(), -1.0);
    EXPECT_TRUE(ss.getSolutionPath().check());
}

TEST(OmplBridge, BadProblemsGetTheRightStatus)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Scene<2> s = scene<2>(2);
    const double r = 0.2;
    const Eigen::Vector2d onPoint = s.cloud.points[10].head<2>();
    {
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), r);
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        start[0] = onPoint.x();
        start[1] = onPoint.y();
        std::mt19937_64 rng(1);
        randomValid(ss, goal, rng, 2);
        ss.setStartAndGoalStates(start, goal);
        EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_START);
    }
    {
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), r);
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        std::mt19937_64 rng(2);
        randomValid(ss, start, rng, 2);
        goal[0] = kExtent + 5;  // outside the bounds
        goal[1] = 1;
        ss.setStartAndGoalStates(start, goal);
        EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    }
    {
        // A space JpsPlanner does not plan in: ABORT, no crash.
        og::SimpleSetup ss(std::make_shared<ob::SO2StateSpace>());
        ss.setStateValidityChecker([](const ob::State *) { return true; });
        ss.setPlanner(std::make_shared<JpsPlanner<2>>(ss.getSpaceInformation(), s.tree));
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        start[0] = 0.1;
        goal[0] = 1.0;
        ss.setStartAndGoalStates(start, goal);
        EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::ABORT);
    }
    {
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), r);
        const auto [start, goal] = setRandomProblem(ss, 3, 2);
        ss.setup();
        EXPECT_EQ(ss.getPlanner()->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    }
    {
        // A goal JpsPlanner cannot sample (a region known only by isSatisfied): the planner says
        // so in its specs and its status, and throws nothing.
        struct RightHalf : ob::Goal
        {
            using ob::Goal::Goal;
            bool isSatisfied(const ob::State *state) const override
            {
                return state->as<ob::RealVectorStateSpace::StateType>()->values[0] > kExtent / 2;
            }
        };
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), r);
        EXPECT_EQ(ss.getPlanner()->getSpecs().recognizedGoal, ob::GOAL_SAMPLEABLE_REGION);
        const auto [start, goal] = setRandomProblem(ss, 5, 2);
        ss.setGoal(std::make_shared<RightHalf>(ss.getSpaceInformation()));
        ob::PlannerStatus status;
        EXPECT_NO_THROW(status = ss.solve(1.0));
        EXPECT_EQ(status, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
    auto planner = std::make_shared<JpsPlanner<2>>(std::make_shared<ob::SpaceInformation>(boxSpace<2>()), s.tree);
    EXPECT_THROW(planner->setMapping("voxel"), ompl::Exception);
    EXPECT_THROW(planner->params().setParam("mapping", "voxel"), ompl::Exception);
    EXPECT_EQ(planner->getMapping(), "adaptive") << "a refused value changes nothing";
    EXPECT_TRUE(planner->params().setParam("max_refinements", "2"));
    EXPECT_EQ(planner->getMaxRefinements(), 2);
    EXPECT_TRUE(planner->params().setParam("mapping", "fixed"));
    EXPECT_EQ(planner->getMapping(), "fixed");
    EXPECT_DOUBLE_EQ(planner->getCorridor(), 2.0);
    EXPECT_TRUE(planner->params().setParam("corridor", "0"));
    EXPECT_DOUBLE_EQ(planner->getCorridor(), 0.0);
    EXPECT_THROW(planner->setCorridor(-1), ompl::Exception);
    EXPECT_THROW(planner->setCorridor(std::nan("")), ompl::Exception);
    EXPECT_DOUBLE_EQ(planner->getCorridor(), 0.0) << "a refused value changes nothing";
    EXPECT_TRUE(planner->params().setParam("corridor", "1e9")) << "wider than the map: the whole fine grid";
    EXPECT_DOUBLE_EQ(planner->getCorridor(), 1e9);
    planner->setCorridor(std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isinf(planner->getCorridor()));
    EXPECT_FALSE(planner->getAnyAngle());
    EXPECT_TRUE(planner->params().setParam("any_angle", "1"));
    EXPECT_TRUE(planner->getAnyAngle());
}

TEST(OmplBridge, KpieceWithTheTreeCellProjectionFindsAValidPath)
{
    const Scene<2> s = scene<2>(0);
    auto space = boxSpace<2>();
    const auto projection = std::make_shared<ompl_bridge::TreeCellProjection<2>>(space.get(), s.tree, s.tree->depth() - 2);
    og::SimpleSetup ss = setup<2>(s, space, 0.2);
    // Given to the planner: a default projection registered on the space is replaced by the
    // space's own when it is set up.
    auto kpiece = std::make_shared<og::KPIECE1>(ss.getSpaceInformation());
    kpiece->setProjectionEvaluator(projection);
    ss.setPlanner(kpiece);
    ss.setup();
    EXPECT_EQ(projection->getCellSizes(), std::vector<double>(2, s.tree->cellSize(s.tree->depth() - 2)));
    ob::ScopedState<> state(space);
    state[0] = 3.5;
    state[1] = 7.25;
    Eigen::VectorXd projected(2);
    projection->project(state.get(), projected);
    EXPECT_EQ(projected, Eigen::Vector2d(3.5, 7.25));

    std::mt19937_64 rng(5);
    ob::ScopedState<> start(space), goal(space);
    randomValid(ss, start, rng, 2);
    randomValid(ss, goal, rng, 2);
    ss.setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
    EXPECT_THROW(ompl_bridge::TreeCellProjection<2>(space.get(), nullptr), ompl::Exception);
}

namespace
{
    /// A validity checker that is the tree's and also forbids a box (a zone the points do not show).
    template <int D>
    class ZoneChecker : public TreeValidityChecker<D>
    {
    public:
        ZoneChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const AdaptiveTree<D>> tree, double r,
                    const Eigen::AlignedBox<double, D> &zone)
          : TreeValidityChecker<D>(si, std::move(tree), r)
          , zone_(zone)
        {
        }
        bool isValid(const ob::State *state) const override
        {
            return !zone_.contains(positionOf<D>(state)) && TreeValidityChecker<D>::isValid(state);
        }

    private:
        Eigen::AlignedBox<double, D> zone_;
    };

    /// A plain function checker: the tree's answer and a forbidden zone, not a TreeValidityChecker.
    template <int D>
    ob::StateValidityCheckerFn zoneFunction(const og::SimpleSetup &ss, const Scene<D> &s, double r,
                                            const Eigen::AlignedBox<double, D> &zone)
    {
        auto tree = std::make_shared<TreeValidityChecker<D>>(ss.getSpaceInformation(), s.tree, r);
        return [tree, zone](const ob::State *state) {
            return !zone.contains(positionOf<D>(state)) && tree->isValid(state);
        };
    }

    /// Start (6, 12) and goal (18, 12): a straight query across the middle of the 2D scenes.
    void setAcrossTheMiddle(og::SimpleSetup &ss)
    {
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        start[0] = 6;
        start[1] = 12;
        goal[0] = 18;
        goal[1] = 12;
        ss.setStartAndGoalStates(start, goal);
    }

    double solutionLength(og::SimpleSetup &ss)
    {
        return ss.getSolutionPath().length();
    }
}  // namespace

TEST(OmplBridge, RepeatedSolvesAnswerAlike)
{
    // OMPL planners answer every solve(); JpsPlanner takes the problem's start states each time.
    const Scene<2> s = scene<2>(1);
    og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), 0.2);
    const auto [start, goal] = setRandomProblem(ss, 4, 2);
    ASSERT_EQ(ss.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = solutionLength(ss);
    for (int again = 0; again < 3; ++again)
    {
        ASSERT_EQ(ss.getPlanner()->solve(2.0), ob::PlannerStatus::EXACT_SOLUTION) << "solve " << again + 2;
        EXPECT_DOUBLE_EQ(solutionLength(ss), first);
    }
    // A goal region sampled afresh each time (GoalStates hands out its states in turn).
    auto goals = std::make_shared<ob::GoalStates>(ss.getSpaceInformation());
    goals->addState(goal);
    ss.setGoal(goals);
    for (int again = 0; again < 2; ++again)
        EXPECT_EQ(ss.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION) << "goal region, solve " << again + 1;
}

TEST(OmplBridge, APathThroughStatesTheCheckerForbidsIsNeverReturned)
{
    // The zone lies across the straight line between start and goal in open space: the tree
    // sees nothing there, so the planner's straight answer crosses it; through si the path is
    // refused (ABORT), never returned as an exact solution that fails path.check().
    const Scene<2> s{PointCloud{}, std::make_shared<const AdaptiveTree<2>>(
                                       test::obstacleCloud<2>(0, 2, 1, 0.2), TreeResolution::leafSize(0.25),
                                       Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kExtent)))};
    const Eigen::AlignedBox2d zone(Eigen::Vector2d(11, 5), Eigen::Vector2d(13, 19));
    for (const bool subclass : {true, false})
    {
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), 0.2);
        if (subclass)
            ss.setStateValidityChecker(std::make_shared<ZoneChecker<2>>(ss.getSpaceInformation(), s.tree, 0.2, zone));
        else
            ss.setStateValidityChecker(zoneFunction<2>(ss, s, 0.2, zone));
        ss.getSpaceInformation()->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(ss.getSpaceInformation()));
        setAcrossTheMiddle(ss);
        const ob::PlannerStatus status = ss.solve(2.0);
        EXPECT_EQ(status, ob::PlannerStatus::ABORT) << (subclass ? "subclass" : "function");
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            EXPECT_TRUE(ss.getSolutionPath().check());
        }
    }
}

TEST(OmplBridge, ATreeMotionValidatorWithALargerRadiusIsStillAsked)
{
    // JpsPlanner skips the motion validator only when it is the tree's own with no larger radius
    // (its final check proved that much). Here the planner keeps 0.1 m and the validator asks 0.4 m:
    // the straight answer passes 0.25 m from the one point, so the validator refuses it (ABORT).
    PointCloud cloud;
    cloud.points.emplace_back(12, 12.25, 0);
    const Eigen::AlignedBox2d box(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kExtent));
    const Scene<2> s{cloud, std::make_shared<const AdaptiveTree<2>>(cloud, TreeResolution::leafSize(0.25), box)};
    for (const double validatorRadius : {0.1, 0.4})
    {
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), 0.1);
        const auto si = ss.getSpaceInformation();
        si->setMotionValidator(std::make_shared<TreeMotionValidator<2>>(si, s.tree, validatorRadius));
        setAcrossTheMiddle(ss);
        const ob::PlannerStatus status = ss.solve(2.0);
        if (validatorRadius == 0.1)
        {
            EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        }
        else
        {
            EXPECT_EQ(status, ob::PlannerStatus::ABORT);
        }
    }
}

TEST(OmplBridge, BadSettingsAreRefusedAndChangeNothing)
{
    const Scene<2> s = scene<2>(0);
    auto planner = std::make_shared<JpsPlanner<2>>(std::make_shared<ob::SpaceInformation>(boxSpace<2>()), s.tree);
    const std::vector<std::pair<std::string, std::string>> bad{
        {"base_depth", "99"},   {"base_depth", "-5"},        {"max_refinements", "-5"},  {"max_refinements", "40"},
        {"robot_radius", "-5"}, {"inflation", "-2"},         {"corridor", "-1"},         {"max_cells", "0"},
        {"max_cells", "-3"},    {"heuristic_weight", "0.5"}, {"heuristic_weight", "-1"}, {"detour_tolerance", "-0.1"}};
    for (const auto &[name, value] : bad)
    {
        const std::string before = planner->params()[name].getValue();
        EXPECT_THROW(planner->params().setParam(name, value), ompl::Exception) << name << " = " << value;
        EXPECT_EQ(planner->params()[name].getValue(), before) << name << " = " << value << " changed the value";
    }
    // OMPL's own parser refuses "nan" and "inf" for real parameters; the setters take them.
    EXPECT_THROW(planner->setRobotRadius(std::nan("")), ompl::Exception);
    EXPECT_THROW(planner->setRobotRadius(std::numeric_limits<double>::infinity()), ompl::Exception);
    EXPECT_THROW(planner->setInflation(std::numeric_limits<double>::infinity()), ompl::Exception);
    EXPECT_THROW(planner->setHeuristicWeight(std::numeric_limits<double>::infinity()), ompl::Exception);
    EXPECT_THROW(planner->setHeuristicWeight(std::nan("")), ompl::Exception);
    EXPECT_THROW(planner->setDetourTolerance(std::nan("")), ompl::Exception);
    EXPECT_THROW(planner->setDetourTolerance(std::numeric_limits<double>::infinity()), ompl::Exception);
    EXPECT_DOUBLE_EQ(planner->getDetourTolerance(), kDefaultDetourTolerance);
    EXPECT_TRUE(planner->params().setParam("detour_tolerance", "0"));
    EXPECT_DOUBLE_EQ(planner->getDetourTolerance(), 0);
    EXPECT_TRUE(planner->params().setParam("heuristic_weight", "1.5"));
    EXPECT_DOUBLE_EQ(planner->getHeuristicWeight(), 1.5);
    EXPECT_DOUBLE_EQ(planner->getRobotRadius(), -1);
    EXPECT_TRUE(planner->params().setParam("robot_radius", "0.3"));
    EXPECT_DOUBLE_EQ(planner->getRobotRadius(), 0.3);
    EXPECT_TRUE(planner->params().setParam("max_cells", "5000"));
    EXPECT_DOUBLE_EQ(planner->getMaxCells(), 5000);

    // An inflation far beyond the map blocks every cell at a cost of rows, not points x cells
    // (ss.solve(10) ran past a minute): the query ends, without a path.
    og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), 0.2);
    ss.getPlanner()->params().setParam("inflation", "1e9");
    const auto [start, goal] = setRandomProblem(ss, 9, 2);
    const ob::PlannerStatus status = ss.solve(10.0);
    EXPECT_TRUE(status == ob::PlannerStatus::ABORT || status == ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
    if (status == ob::PlannerStatus::EXACT_SOLUTION)
    {
        EXPECT_TRUE(ss.getSolutionPath().check()) << "only a straight segment can be found";
    }
}

TEST(OmplBridge, AGridOverTheCellBudgetIsRefusedNotBuilt)
{
    const Scene<3> s = scene<3>(0);
    og::SimpleSetup ss = setup<3>(s, boxSpace<3>(), 0.2);
    auto planner = ss.getPlanner()->as<JpsPlanner<3>>();
    planner->setBaseDepth(s.tree->depth());  // 96^3 cells of 0.25 m
    planner->setMaxCells(1e5);
    const auto [start, goal] = setRandomProblem(ss, 6, 3);
    try
    {
        ss.setup();
        ADD_FAILURE() << "setup() built a grid over the budget";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("budget"), std::string::npos) << e.what();
    }
    // solve() after a parameter change builds lazily: the same refusal is an ABORT, not a throw.
    planner->setMaxCells(2e5);
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::ABORT);
}

TEST(OmplBridge, RandomConfigurationsNeverThrowOrReturnABadPath)
{
    // 100 seeded configurations: parameters, goal types, checkers, repeated solves. No exception
    // but setup's ompl::Exception leaves, an exact path passes path.check(), a repeat agrees.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::array<Scene<2>, 2> scenes{scene<2>(2), scene<2>(3)};
    std::size_t exact = 0, refused = 0;
    for (unsigned seed = 0; seed < 100; ++seed)
    {
        std::mt19937_64 rng(seed);
        const Scene<2> &s = scenes[seed % 2];
        std::uniform_real_distribution<double> u(0, 1);
        const double r = u(rng) < 0.3 ? 0.0 : 0.4 * u(rng);
        og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), r);
        if (u(rng) < 0.25)
            ss.setStateValidityChecker(
                zoneFunction<2>(ss, s, r, Eigen::AlignedBox2d(Eigen::Vector2d(8, 0), Eigen::Vector2d(10, 16))));
        ob::ParamSet &params = ss.getPlanner()->params();
        const auto maybeSet = [&](const std::string &name, const std::string &value) {
            if (u(rng) < 0.5)
                params.setParam(name, value);
        };
        maybeSet("mapping", u(rng) < 0.5 ? "fixed" : "adaptive");
        maybeSet("base_depth", std::to_string(static_cast<int>(u(rng) * (s.tree->depth() + 3)) - 1));
        maybeSet("max_refinements", std::to_string(static_cast<int>(u(rng) * 5)));
        maybeSet("robot_radius", u(rng) < 0.5 ? "-1" : std::to_string(0.5 * u(rng)));
        maybeSet("inflation", u(rng) < 0.5 ? "-1" : std::to_string(0.5 * u(rng)));
        maybeSet("corridor", u(rng) < 0.3 ? "0" : u(rng) < 0.5 ? "2" : "1e9");
        maybeSet("shortcut", u(rng) < 0.5 ? "0" : "1");
        maybeSet("any_angle", u(rng) < 0.5 ? "0" : "1");
        maybeSet("max_cells", u(rng) < 0.5 ? "1000" : "100000");
        maybeSet("heuristic_weight", u(rng) < 0.5 ? "1" : "2.5");
        ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
        randomValid(ss, start, rng, 2);
        randomValid(ss, goal, rng, 2);
        if (u(rng) < 0.1)
            start[0] = -3;  // outside the bounds
        ss.setStartState(start);
        if (u(rng) < 0.3)
        {
            auto goals = std::make_shared<ob::GoalStates>(ss.getSpaceInformation());
            goals->addState(goal);
            ss.setGoal(goals);
        }
        else
            ss.setGoalState(goal);
        try
        {
            ss.setup();
        }
        catch (const ompl::Exception &)
        {
            ++refused;
            continue;
        }
        ob::PlannerStatus first;
        double firstLength = 0;
        EXPECT_NO_THROW(first = ss.getPlanner()->solve(1.0)) << "seed " << seed;
        if (first == ob::PlannerStatus::EXACT_SOLUTION)
        {
            ++exact;
            firstLength = ss.getProblemDefinition()->getSolutionPath()->length();
            EXPECT_TRUE(ss.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>()->check()) << "seed " << seed;
        }
        ss.getProblemDefinition()->clearSolutionPaths();
        ob::PlannerStatus second;
        EXPECT_NO_THROW(second = ss.getPlanner()->solve(1.0)) << "seed " << seed;
        if (first != ob::PlannerStatus::TIMEOUT && second != ob::PlannerStatus::TIMEOUT)
        {
            EXPECT_EQ(ob::PlannerStatus::StatusType(second), ob::PlannerStatus::StatusType(first)) << "seed " << seed;
            if (second == ob::PlannerStatus::EXACT_SOLUTION && first == ob::PlannerStatus::EXACT_SOLUTION)
            {
                EXPECT_DOUBLE_EQ(ss.getProblemDefinition()->getSolutionPath()->length(), firstLength) << "seed " << seed;
            }
        }
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    EXPECT_GT(exact, 30u);
    EXPECT_GT(refused, 0u) << "some configurations exceed the budget";
}

TEST(OmplBridge, SpaceTheScanDidNotSeeIsFree)
{
    // The tree covers only the points' box (5..15 m); the space's bounds are 0..24 m. Starts and
    // goals outside the tree's box, inside the bounds, are planned (they were INVALID_START).
    const PointCloud cloud = test::obstacleCloud<2>(4, 10, 6, 0.15);
    PointCloud shifted;
    for (const Point3 &p : cloud.points)
        shifted.points.emplace_back(p.x() + 5, p.y() + 5, 0);
    const Scene<2> s{shifted, std::make_shared<const AdaptiveTree<2>>(shifted, TreeResolution::leafSize(0.25))};
    ASSERT_GT(s.tree->domain().min().x(), 4.0);
    og::SimpleSetup ss = setup<2>(s, boxSpace<2>(), 0.2);
    ss.getPlanner()->as<JpsPlanner<2>>()->setBaseDepth(-1);
    ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
    start[0] = 1;
    start[1] = 10;
    goal[0] = 23;
    goal[1] = 10.5;
    ss.setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
    std::vector<Eigen::Vector2d> vertices;
    for (const ob::State *state : ss.getSolutionPath().getStates())
        vertices.push_back(positionOf<2>(state));
    const Eigen::AlignedBox2d box(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(kExtent));
    EXPECT_EQ(test::brutePathProblem<2>(shifted, vertices, 0.2, box), "");
}

TEST(OmplBridge, ATerminatedConditionOnAFreshPlannerBuildsNothing)
{
    // solve() on a planner that was never set up builds its grids inside the termination
    // condition: one that has already fired returns TIMEOUT before any grid (set-up took 2.3 s
    // on a room scan outside it).
    const Scene<3> s = scene<3>(1);
    og::SimpleSetup ss = setup<3>(s, boxSpace<3>(), 0.2);
    const auto [start, goal] = setRandomProblem(ss, 8, 3);
    auto planner = ss.getPlanner()->as<JpsPlanner<3>>();
    planner->setProblemDefinition(ss.getProblemDefinition());
    EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    ob::PlannerData data(ss.getSpaceInformation());
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties.count("cells INTEGER"), 0u) << "no query ran";
    // A start on a point is answered before any grid too.
    ob::ScopedState<> onPoint(ss.getStateSpace());
    for (unsigned a = 0; a < 3; ++a)
        onPoint[a] = s.cloud.points.front()[a];
    ss.setStartAndGoalStates(onPoint, goal);
    planner->setProblemDefinition(ss.getProblemDefinition());
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_START) << "and again";
}
