// A box robot in SE3 through a real room scan: the scan's tree as FCL boxes (one per leaf, the tight
// box of its points) in RigidBodyValidityChecker, its motions checked with no gap by
// RigidBodyMotionValidator, RRTConnect in a SimpleSetup, the path simplified
// and every state of it, and of it cut at the motion check's resolution, checked again. Writes the
// path as CSV (position and quaternion per state) and a top view as PNG: the points at the heights
// the box passes grey, the path red, the box's outline at some of its states blue.
// Usage: ompl_rigid_body_3d [--cloud FILE] [--start x,y,z] [--goal x,y,z] [--box sx,sy,sz]
//                           [--leaf L] [--time T] [--seed S] [--out DIR]
// The defaults plan from inside the room of room_scan1.pcd (tests/data/pointclouds), out of
// its open side and round to the far side of its wall.

#include <aoctomap/io/point_cloud_io.h>
#include <aoctomap/ompl/fcl_robot_checker.h>
#include <aoctomap/ompl/rigid_body_motion_validator.h>
#include <aoctomap/render/image.h>

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Geometry>

#include "cli.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace aoctomap;
namespace po = boost::program_options;
using ompl_bridge::RigidBody;
using ompl_bridge::RigidBodyMotionValidator;
using ompl_bridge::RigidBodyValidityChecker;

namespace
{
    /// "1.5,-2,0.25" -> (1.5, -2, 0.25).
    Eigen::Vector3d triple(const po::variables_map &values, const std::string &flag)
    {
        const std::string text = values[flag].as<std::string>();
        std::istringstream in(text);
        Eigen::Vector3d v;
        char comma1 = 0, comma2 = 0;
        if (!(in >> v.x() >> comma1 >> v.y() >> comma2 >> v.z()) || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof() ||
            !v.allFinite())
            throw cli::UsageError("--" + flag + " " + text + ": expected three numbers x,y,z");
        return v;
    }

    /// A flag's value, cli::UsageError unless it is a finite number > 0.
    double positive(const po::variables_map &values, const std::string &flag)
    {
        const double value = values[flag].as<double>();
        if (!(value > 0) || !std::isfinite(value))
            throw cli::UsageError("--" + flag + " " + cli::shortestNumber(value) + ": expected a number > 0");
        return value;
    }

    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    Eigen::Isometry3d poseOf(const ob::State *state)
    {
        const auto *s = state->as<ob::SE3StateSpace::StateType>();
        const auto &q = s->rotation();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
        return pose;
    }

    /// The box's twelve edges seen from above: its outline is among them.
    void drawBoxFromAbove(Image &image, const WorldView &view, const Eigen::Isometry3d &pose, const Eigen::Vector3d &size,
                          Rgb colour)
    {
        const auto corner = [&](int bits) {
            const Eigen::Vector3d signs((bits & 1) ? 0.5 : -0.5, (bits & 2) ? 0.5 : -0.5, (bits & 4) ? 0.5 : -0.5);
            return Eigen::Vector3d(pose * signs.cwiseProduct(size));
        };
        for (int bits = 0; bits < 8; ++bits)
            for (int axis = 0; axis < 3; ++axis)
                if (!(bits & (1 << axis)))
                {
                    const Eigen::Vector3d a = corner(bits), b = corner(bits | (1 << axis));
                    image.drawLine(view.px(a.x()), view.py(a.y()), view.px(b.x()), view.py(b.y()), colour, 1.5);
                }
    }

    void writeCsv(const std::string &path, const og::PathGeometric &solution)
    {
        std::ofstream out(path);
        out << "state,x,y,z,qx,qy,qz,qw\n" << std::setprecision(17);
        for (std::size_t i = 0; i < solution.getStateCount(); ++i)
        {
            const auto *s = solution.getState(i)->as<ob::SE3StateSpace::StateType>();
            const auto &q = s->rotation();
            out << i << ',' << s->getX() << ',' << s->getY() << ',' << s->getZ() << ',' << q.x << ',' << q.y << ',' << q.z << ','
                << q.w << '\n';
        }
        if (!out)
            throw Error("cannot write " + path);
    }

    /// Top view around the path: the points within the heights the box sweeps along the path
    /// (floor and ceiling left out, they would cover everything) grey, the path, outlines of the box
    /// at about a dozen states, start green and goal red.
    void writeTopView(const std::string &path, const PointCloud &cloud, const og::PathGeometric &dense,
                      const Eigen::Vector3d &box)
    {
        double low = INFINITY, high = -INFINITY;
        for (std::size_t i = 0; i < dense.getStateCount(); ++i)
        {
            const double z = poseOf(dense.getState(i)).translation().z();
            low = std::min(low, z - box.norm() / 2);
            high = std::max(high, z + box.norm() / 2);
        }
        PointCloud band;
        for (const Point3 &p : cloud.points)
            if (p.z() >= low && p.z() <= high)
                band.points.emplace_back(p.x(), p.y(), 0.0);  // flat: drawn grey
        // The path's surroundings: 2.5 m around it.
        Box3 around;
        for (std::size_t i = 0; i < dense.getStateCount(); ++i)
            around.extend(poseOf(dense.getState(i)).translation());
        around.min -= Eigen::Vector3d::Constant(2.5);
        around.max += Eigen::Vector3d::Constant(2.5);
        const WorldView view(around, 1600);
        Image image = renderCloudTopView(band, view);
        const std::size_t last = dense.getStateCount() - 1, every = std::max<std::size_t>(1, last / 12);
        const auto outline = [&](std::size_t i) {
            drawBoxFromAbove(image, view, poseOf(dense.getState(i)), box, {40, 90, 220});
        };
        for (std::size_t i = 0; i < last; i += every)
            outline(i);
        outline(last);
        for (std::size_t i = 0; i + 1 < dense.getStateCount(); ++i)
        {
            const Eigen::Vector3d a = poseOf(dense.getState(i)).translation(), b = poseOf(dense.getState(i + 1)).translation();
            image.drawLine(view.px(a.x()), view.py(a.y()), view.px(b.x()), view.py(b.y()), {220, 30, 30}, 2.5);
        }
        const Eigen::Vector3d start = poseOf(dense.getState(0)).translation(), goal = poseOf(dense.getState(last)).translation();
        image.fillCircle(view.px(start.x()), view.py(start.y()), 6, {20, 170, 40});
        image.fillCircle(view.px(goal.x()), view.py(goal.y()), 6, {220, 30, 30});
        image.writePng(path);
    }

    int run(const po::variables_map &values)
    {
        // The first OMPL call of the program, or runs are not reproducible.
        ompl::RNG::setSeed(values["seed"].as<std::uint32_t>());
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const std::string cloudPath = values["cloud"].as<std::string>();
        const Eigen::Vector3d startAt = triple(values, "start");
        const Eigen::Vector3d goalAt = triple(values, "goal");
        const Eigen::Vector3d box = triple(values, "box");
        if (!(box.minCoeff() > 0))
            throw cli::UsageError("--box " + values["box"].as<std::string>() + ": expected three sides > 0");
        const double leaf = positive(values, "leaf");
        const double time = positive(values, "time");
        const std::string out = values["out"].as<std::string>();

        const auto begin = std::chrono::steady_clock::now();
        const PointCloud cloud = readPointCloud(cloudPath);
        const auto tree = std::make_shared<const AdaptiveTree<3>>(cloud, TreeResolution::leafSize(leaf));
        const double treeSeconds = secondsSince(begin);

        // The centre stays within the scan's bounds.
        auto space = std::make_shared<ob::SE3StateSpace>();
        const Box3 bounds = cloud.bounds();
        ob::RealVectorBounds spaceBounds(3);
        for (int a = 0; a < 3; ++a)
        {
            spaceBounds.setLow(a, bounds.min[a]);
            spaceBounds.setHigh(a, bounds.max[a]);
        }
        space->setBounds(spaceBounds);
        og::SimpleSetup ss(space);
        const auto si = ss.getSpaceInformation();
        const auto checkerStart = std::chrono::steady_clock::now();
        const auto checker = std::make_shared<RigidBodyValidityChecker<3>>(si, tree, RigidBody::box(box));
        const double checkerSeconds = secondsSince(checkerStart);
        ss.setStateValidityChecker(checker);
        // Motions checked with no gap (conservative advancement on FCL's distances); the quick
        // first look runs at a fraction of the box's smallest side.
        si->setStateValidityCheckingResolution(box.minCoeff() / 4 / space->getMaximumExtent());
        si->setMotionValidator(std::make_shared<RigidBodyMotionValidator<3>>(si, checker));
        ss.setPlanner(std::make_shared<og::RRTConnect>(si));

        ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
        start->setXYZ(startAt.x(), startAt.y(), startAt.z());
        start->rotation().setIdentity();
        goal->setXYZ(goalAt.x(), goalAt.y(), goalAt.z());
        goal->rotation().setIdentity();
        for (const auto &[name, state] : {std::pair{"start", start.get()}, std::pair{"goal", goal.get()}})
            if (!checker->isValid(state))
            {
                std::cerr << "the " << name << " is not valid: the box meets the scan there or the point is out of its bounds\n";
                return 1;
            }
        ss.setStartAndGoalStates(start, goal);

        const ob::PlannerStatus status = ss.solve(time);
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
        {
            std::cerr << "no path: " << status.asString() << " after " << time << " s\n";
            return 1;
        }
        const double planSeconds = ss.getLastPlanComputationTime();
        const std::size_t rawStates = ss.getSolutionPath().getStateCount();
        ss.simplifySolution(time);
        const og::PathGeometric &solution = ss.getSolutionPath();

        // Checked again, apart from the planner: every state, and the path cut at the motion
        // check's resolution (what the planner's motions were checked at).
        const auto validStates = [&](const og::PathGeometric &path) {
            std::size_t count = 0;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                count += checker->isValid(path.getState(i));
            return count;
        };
        og::PathGeometric dense = solution;
        dense.interpolate();
        const std::size_t valid = validStates(solution), denseValid = validStates(dense);
        double travel = 0;  // metres the centre moves (the path's length() also counts turning)
        for (std::size_t i = 0; i + 1 < dense.getStateCount(); ++i)
            travel += (poseOf(dense.getState(i + 1)).translation() - poseOf(dense.getState(i)).translation()).norm();
        const bool allValid = valid == solution.getStateCount() && denseValid == dense.getStateCount() && solution.check();

        std::filesystem::create_directories(out);
        writeCsv(out + "/ompl_rigid_body_3d_path.csv", solution);
        writeTopView(out + "/ompl_rigid_body_3d.png", cloud, dense, box);

        std::cout << std::filesystem::path(cloudPath).filename().string() << ": " << cloud.size() << " points, "
                  << checker->getObstacleCount() << " leaf boxes of " << leaf << " m (tree " << std::setprecision(3)
                  << treeSeconds << " s, FCL " << checkerSeconds << " s); box " << box.x() << " x " << box.y() << " x " << box.z()
                  << " m; RRTConnect " << planSeconds << " s, " << rawStates << " states, simplified to "
                  << solution.getStateCount() << " states, " << travel << " m of travel; valid " << valid << "/"
                  << solution.getStateCount() << " states, " << denseValid << "/" << dense.getStateCount()
                  << " interpolated; wrote " << out << "/ompl_rigid_body_3d{_path.csv,.png}\n";
        return allValid ? 0 : 1;
    }

    int parseAndRun(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("cloud", po::value<std::string>()->default_value(AOCTOMAP_DATA_DIR "/pointclouds/room_scan1.pcd"),
                              "the scan (.xyz .ply .pcd .bt ...)")(
            "start", po::value<std::string>()->default_value("-0.6,1.4,-0.5"), "the box's start centre x,y,z")(
            "goal", po::value<std::string>()->default_value("0.5,-3,-0.3"), "the box's goal centre x,y,z")(
            "box", po::value<std::string>()->default_value("0.8,0.5,0.4"), "the box's sides sx,sy,sz in metres")(
            "leaf", po::value<double>()->default_value(0.1, "0.1"), "the tree's leaf edge in metres, > 0")(
            "time", po::value<double>()->default_value(10), "seconds for RRTConnect, and again for simplifying, > 0")(
            "seed", po::value<std::uint32_t>()->default_value(1),
            "OMPL's random seed")("out", po::value<std::string>()->default_value("."),
                                  "where ompl_rigid_body_3d_path.csv and ompl_rigid_body_3d.png go");
        po::variables_map values;
        if (!cli::parseOptions("ompl_rigid_body_3d",
                               "[--cloud FILE] [--start x,y,z] [--goal x,y,z] [--box sx,sy,sz] [--leaf L] [--time T] [--seed S] "
                               "[--out DIR]",
                               args, options, values))
            return 0;
        return run(values);
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("ompl_rigid_body_3d", argc, argv, parseAndRun);
}
