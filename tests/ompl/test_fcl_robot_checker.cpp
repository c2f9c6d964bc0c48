// RigidBodyValidityChecker against a brute force written here, apart from FCL: every leaf's box
// recomputed from its points, and for each box an exact separating-axis test (3D boxes, 2D
// rectangles), the distance to the centre (2D discs), or alternating projections with a
// separating-plane certificate (3D cylinders). Random states on synthetic scenes and on a real scan,
// hand-made cases 1 mm either side of contact, clearance against exact distances, bad arguments,
// RigidBodyMotionValidator against the brute force on states 2 mm of travel apart, and RRTConnect
// in SE3 through a wall with a hole too small for the body unless it turns.

#include "../planning/planning_support.h"
#include "ompl/ompl_seed.h"
#include "test_support.h"

#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/ompl/fcl_robot_checker.h"
#include "aoctomap/ompl/rigid_body_motion_validator.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace aoctomap;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_bridge::RigidBody;
using ompl_bridge::RigidBodyMotionValidator;
using ompl_bridge::RigidBodyValidityChecker;
using ::testing::HasSubstr;

namespace
{
    using Vec3 = Eigen::Vector3d;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    /// Nearer to contact than this, the brute force gives no verdict (FCL decides contact to about 1e-6).
    constexpr double kMargin = 1e-5;

    enum class Verdict
    {
        Clear,
        Hit,
        Unsure
    };

    /// A leaf's points' box; z unused in 2D.
    struct Aabb
    {
        Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
    };

    struct Pose
    {
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        Vec3 position = Vec3::Zero();
    };

    template <int D>
    std::vector<Aabb> leafBoxes(const AdaptiveTree<D> &tree)
    {
        std::vector<Aabb> boxes;
        tree.forEachLeaf([&](auto leaf) {
            Aabb box;
            if (D == 2)
                box.lo.z() = box.hi.z() = 0;
            for (const auto &p : tree.leafPoints(leaf))
            {
                box.lo.head<D>() = box.lo.head<D>().cwiseMin(p);
                box.hi.head<D>() = box.hi.head<D>().cwiseMax(p);
            }
            boxes.push_back(box);
        });
        return boxes;
    }

    template <int D>
    Pose poseOf(const ob::State *state)
    {
        Pose pose;
        if constexpr (D == 2)
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            const double c = std::cos(s->getYaw()), n = std::sin(s->getYaw());
            pose.rotation << c, -n, 0, n, c, 0, 0, 0, 1;
            pose.position = Vec3(s->getX(), s->getY(), 0);
        }
        else
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            const auto &q = s->rotation();
            pose.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
            pose.position = Vec3(s->getX(), s->getY(), s->getZ());
        }
        return pose;
    }

    Vec3 clampTo(const Aabb &box, const Vec3 &p)
    {
        return p.cwiseMax(box.lo).cwiseMin(box.hi);
    }

    /// The separating-axis test of a turned box (half sizes `half` along the pose's axes) and an
    /// axis-aligned one: the largest gap between their projections on the candidate axes. > 0: apart;
    /// < 0: overlapping by that depth. 3D: the 3 + 3 face normals and 9 edge cross products; 2D: the
    /// 2 + 2 edge normals in the plane.
    template <int D>
    double boxGap(const Pose &pose, const Vec3 &half, const Aabb &box)
    {
        std::vector<Vec3> axes;
        for (int a = 0; a < D; ++a)
        {
            axes.push_back(Vec3::Unit(a));
            axes.push_back(pose.rotation.col(a));
        }
        if (D == 3)
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    axes.push_back(Vec3::Unit(a).cross(pose.rotation.col(b)));
        const Vec3 boxCentre = (box.lo + box.hi) / 2, boxHalf = (box.hi - box.lo) / 2;
        double gap = -kInf;
        for (const Vec3 &axis : axes)
        {
            if (axis.norm() < 1e-9)
                continue;  // parallel edges: covered by the face normals
            const Vec3 n = axis.normalized();
            double reach = 0;
            for (int a = 0; a < D; ++a)
                reach += std::abs(n.dot(pose.rotation.col(a))) * half[a] + std::abs(n[a]) * boxHalf[a];
            gap = std::max(gap, std::abs(n.dot(pose.position - boxCentre)) - reach);
        }
        return gap;
    }

    Verdict fromGap(double gap)
    {
        return gap > kMargin ? Verdict::Clear : gap < -kMargin ? Verdict::Hit : Verdict::Unsure;
    }

    /// A cylinder (axis along the pose's z) and a box: alternating projections between them. The
    /// cylinder shrunk by kMargin reaching the box is a certain hit; a plane normal to the nearest
    /// pair's difference with a gap over kMargin between the two shapes' supports is a certain miss.
    Verdict cylinderVerdict(const Pose &pose, double radius, double halfLength, const Aabb &box)
    {
        const Vec3 c = pose.position, u = pose.rotation.col(2);
        const auto ontoCylinder = [&](const Vec3 &p, double r, double l) {
            const Vec3 d = p - c;
            const double t = d.dot(u);
            Vec3 radial = d - t * u;
            if (radial.norm() > r)
                radial *= r / radial.norm();
            return Vec3(c + std::clamp(t, -l, l) * u + radial);
        };
        const auto gapAlong = [&](const Vec3 &n) {
            // n points from the box to the cylinder.
            const double lowest = n.dot(c) - halfLength * std::abs(n.dot(u)) - radius * (n - n.dot(u) * u).norm();
            double highest = 0;
            for (int a = 0; a < 3; ++a)
                highest += n[a] * (n[a] > 0 ? box.hi[a] : box.lo[a]);
            return lowest - highest;
        };
        Vec3 full = c, shrunk = c;
        for (int i = 0; i < 4000; ++i)
        {
            const Vec3 onBox = clampTo(box, full);
            full = ontoCylinder(onBox, radius, halfLength);
            if ((full - onBox).norm() > 0 && gapAlong((full - onBox).normalized()) > kMargin)
                return Verdict::Clear;
            const Vec3 shrunkOnBox = clampTo(box, shrunk);
            shrunk = ontoCylinder(shrunkOnBox, radius - kMargin, halfLength - kMargin);
            if ((shrunk - shrunkOnBox).norm() < 1e-10)
                return Verdict::Hit;
        }
        return Verdict::Unsure;
    }

    double boundingRadius(const RigidBody &body, int dim)
    {
        if (body.shape == RigidBody::Shape::Box)
            return (dim == 2 ? body.size.head<2>().norm() : body.size.norm()) / 2;
        return dim == 2 ? body.radius : std::hypot(body.radius, body.length / 2);
    }

    template <int D>
    Verdict pairVerdict(const RigidBody &body, const Pose &pose, const Aabb &box)
    {
        const double far = (clampTo(box, pose.position) - pose.position).template head<D>().norm() - boundingRadius(body, D);
        if (far > kMargin)
            return Verdict::Clear;
        if (body.shape == RigidBody::Shape::Box)
            return fromGap(boxGap<D>(pose, body.size / 2, box));
        if (D == 2)
            return fromGap((clampTo(box, pose.position) - pose.position).template head<2>().norm() - body.radius);
        return cylinderVerdict(pose, body.radius, body.length / 2, box);
    }

    /// In the bounds (closed) and no box met.
    template <int D>
    Verdict bruteVerdict(const std::vector<Aabb> &boxes, const RigidBody &body, const ob::State *state,
                         const ob::RealVectorBounds &bounds)
    {
        const Pose pose = poseOf<D>(state);
        for (int a = 0; a < D; ++a)
            if (pose.position[a] < bounds.low[a] || pose.position[a] > bounds.high[a])
                return Verdict::Hit;
        Verdict verdict = Verdict::Clear;
        for (const Aabb &box : boxes)
        {
            const Verdict v = pairVerdict<D>(body, pose, box);
            if (v == Verdict::Hit)
                return v;
            if (v == Verdict::Unsure)
                verdict = v;
        }
        return verdict;
    }

    /// The exact distance from an unturned box (3D) or a disc (2D) to the nearest leaf box.
    template <int D>
    double bruteDistance(const std::vector<Aabb> &boxes, const RigidBody &body, const Pose &pose)
    {
        double nearest = kInf;
        for (const Aabb &box : boxes)
        {
            if (D == 2)
                nearest =
                    std::min(nearest, (clampTo(box, pose.position) - pose.position).template head<2>().norm() - body.radius);
            else
            {
                const Vec3 lo = pose.position - body.size / 2, hi = pose.position + body.size / 2;
                nearest = std::min(nearest, (box.lo - hi).cwiseMax(lo - box.hi).cwiseMax(0.0).norm());
            }
        }
        return std::max(0.0, nearest);
    }

    template <int D>
    ob::StateSpacePtr space(const Vec3 &low, const Vec3 &high)
    {
        ob::RealVectorBounds bounds(D);
        for (int a = 0; a < D; ++a)
        {
            bounds.setLow(a, low[a]);
            bounds.setHigh(a, high[a]);
        }
        if constexpr (D == 2)
        {
            auto s = std::make_shared<ob::SE2StateSpace>();
            s->setBounds(bounds);
            return s;
        }
        else
        {
            auto s = std::make_shared<ob::SE3StateSpace>();
            s->setBounds(bounds);
            return s;
        }
    }

    template <int D>
    const ob::RealVectorBounds &boundsOf(const ob::StateSpacePtr &space)
    {
        if constexpr (D == 2)
            return space->as<ob::SE2StateSpace>()->getBounds();
        else
            return space->as<ob::SE3StateSpace>()->getBounds();
    }

    /// A state at the position (z unused in 2D) and orientation (yaw; or a quaternion w, x, y, z).
    template <int D>
    void setPose(ob::State *state, const Vec3 &p, const Eigen::Quaterniond &q)
    {
        if constexpr (D == 2)
        {
            auto *s = state->as<ob::SE2StateSpace::StateType>();
            s->setXY(p.x(), p.y());
            s->setYaw(2 * std::atan2(q.z(), q.w()));  // q turns about z only
        }
        else
        {
            auto *s = state->as<ob::SE3StateSpace::StateType>();
            s->setXYZ(p.x(), p.y(), p.z());
            s->rotation().w = q.w();
            s->rotation().x = q.x();
            s->rotation().y = q.y();
            s->rotation().z = q.z();
        }
    }

    Eigen::Quaterniond aboutZ(double angle)
    {
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
    }

    template <int D>
    std::shared_ptr<const AdaptiveTree<D>> treeOf(const PointCloud &cloud, double leaf, double extent)
    {
        const Eigen::AlignedBox<double, D> domain(Eigen::Matrix<double, D, 1>::Zero(),
                                                  Eigen::Matrix<double, D, 1>::Constant(extent));
        return std::make_shared<const AdaptiveTree<D>>(cloud, TreeResolution::leafSize(leaf), domain);
    }

    struct Tally
    {
        int clear = 0, hit = 0, outside = 0, unsure = 0;  ///< hit: in the bounds, meeting a box
    };

    /// Random states over the bounds and 0.2 m past them and near leaf boxes, the checker against brute force;
    /// clearance() is 0 exactly where the body meets a box.
    template <int D>
    Tally compareRandom(const std::shared_ptr<const AdaptiveTree<D>> &tree, const RigidBody &body, const Vec3 &low,
                        const Vec3 &high, int states, unsigned seed)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space<D>(low, high));
        const RigidBodyValidityChecker<D> checker(si, tree, body);
        EXPECT_EQ(checker.getObstacleCount(), tree->leafCount());
        const std::vector<Aabb> boxes = leafBoxes<D>(*tree);
        std::mt19937_64 rng(seed);
        std::normal_distribution<double> normal;
        ob::ScopedState<> state(si);
        Tally tally;
        for (int i = 0; i < states; ++i)
        {
            // Every other state near a leaf box, so that contacts are many on sparse scenes too.
            const Aabb &near = boxes[std::uniform_int_distribution<std::size_t>(0, boxes.size() - 1)(rng)];
            Vec3 p = Vec3::Zero();
            for (int a = 0; a < D; ++a)
                p[a] = i % 2 ? std::uniform_real_distribution<double>(near.lo[a] - 0.4, near.hi[a] + 0.4)(rng)
                             : std::uniform_real_distribution<double>(low[a] - 0.2, high[a] + 0.2)(rng);
            const Eigen::Quaterniond q =
                D == 2 ? aboutZ(std::uniform_real_distribution<double>(-M_PI, M_PI)(rng))
                       : Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
            setPose<D>(state.get(), p, q);
            const Verdict expected = bruteVerdict<D>(boxes, body, state.get(), boundsOf<D>(si->getStateSpace()));
            if (expected == Verdict::Unsure)
            {
                ++tally.unsure;
                continue;
            }
            EXPECT_EQ(checker.isValid(state.get()), expected == Verdict::Clear) << "state " << i << " at " << p.transpose();
            if (!si->satisfiesBounds(state.get()))
            {
                ++tally.outside;
                continue;
            }
            (expected == Verdict::Clear ? tally.clear : tally.hit)++;
            EXPECT_EQ(checker.clearance(state.get()) > 0, expected == Verdict::Clear) << "state " << i;
        }
        EXPECT_LE(tally.unsure, states / 50);
        EXPECT_GE(tally.outside, 1);
        return tally;
    }

    /// Blobs of points and single points scattered apart from them (leaves of zero size).
    template <int D>
    PointCloud scatteredScene(unsigned seed, double extent)
    {
        PointCloud cloud = test::obstacleCloud<D>(seed, extent, D == 2 ? 12 : 8, D == 2 ? 0.15 : 0.3);
        std::mt19937_64 rng(seed + 100);
        std::uniform_real_distribution<double> u(0, extent);
        for (int i = 0; i < 40; ++i)
            cloud.points.emplace_back(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
        return cloud;
    }

    const RigidBody kBox = RigidBody::box(Vec3(0.6, 0.3, 0.2));
    const RigidBody kCylinder = RigidBody::cylinder(0.25, 0.6);

    template <int D>
    void randomStatesMatch(const RigidBody &body)
    {
        constexpr double extent = 8;
        const auto tree = treeOf<D>(scatteredScene<D>(3, extent), 0.5, extent);
        const Tally tally = compareRandom<D>(tree, body, Vec3::Zero(), Vec3::Constant(extent), 600, 11);
        EXPECT_GE(tally.clear, 100);
        EXPECT_GE(tally.hit, 100);
    }

    /// clearance() against the exact distance, from random positions: unturned boxes in 3D (the
    /// brute force's distance is exact only for those), discs at any yaw in 2D.
    template <int D>
    void clearanceMatches(const RigidBody &body, double tolerance)
    {
        constexpr double extent = 8;
        const auto tree = treeOf<D>(scatteredScene<D>(5, extent), 0.5, extent);
        auto si = std::make_shared<ob::SpaceInformation>(space<D>(Vec3::Zero(), Vec3::Constant(extent)));
        const RigidBodyValidityChecker<D> checker(si, tree, body);
        const auto boxes = leafBoxes<D>(*tree);
        std::mt19937_64 rng(4);
        std::uniform_real_distribution<double> u(0, extent);
        ob::ScopedState<> state(si);
        for (int i = 0; i < 200; ++i)
        {
            const Vec3 p(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
            setPose<D>(state.get(), p, D == 2 ? aboutZ(u(rng)) : Eigen::Quaterniond::Identity());
            EXPECT_NEAR(checker.clearance(state.get()), bruteDistance<D>(boxes, body, poseOf<D>(state.get())), tolerance)
                << p.transpose();
        }
    }
}  // namespace

TEST(FclRobotChecker, Se2BoxMatchesBruteForce)
{
    randomStatesMatch<2>(kBox);
}
TEST(FclRobotChecker, Se2DiscMatchesBruteForce)
{
    randomStatesMatch<2>(kCylinder);
}
TEST(FclRobotChecker, Se3BoxMatchesBruteForce)
{
    randomStatesMatch<3>(kBox);
}
TEST(FclRobotChecker, Se3CylinderMatchesBruteForce)
{
    randomStatesMatch<3>(kCylinder);
}

TEST(FclRobotChecker, RoomScanMatchesBruteForce)
{
    const PointCloud scan = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
    const auto tree = std::make_shared<const AdaptiveTree<3>>(scan, TreeResolution::leafSize(0.25));
    const Box3 bounds = scan.bounds();
    for (const RigidBody &body : {kBox, kCylinder})
    {
        const Tally tally = compareRandom<3>(tree, body, bounds.min, bounds.max, 300, 5);
        EXPECT_GE(tally.clear, 50);
        EXPECT_GE(tally.hit, 50);
    }
}

TEST(FclRobotChecker, NearContactCasesOneMillimetreApart)
{
    constexpr double mm = 1e-3;
    // Points on the edges of the cube [1, 2]^3, all in one leaf: its box is the cube.
    PointCloud cube;
    for (double t = 1; t <= 2.0001; t += 0.25)
        for (const Vec3 &p : {Vec3(t, 1, 1), Vec3(1, t, 1), Vec3(1, 1, t), Vec3(t, 2, 2), Vec3(2, t, 2), Vec3(2, 2, t)})
            cube.points.push_back(p);
    // One point alone (a leaf of zero size) and a wall of zero thickness, in other leaves.
    PointCloud single, wall;
    single.points.emplace_back(1.5, 1.5, 1.5);
    for (double y = 1; y <= 2.0001; y += 0.1)
        for (double z = 1; z <= 2.0001; z += 0.1)
            wall.points.emplace_back(2, y, z);

    struct Case
    {
        const char *name;
        const PointCloud *cloud;
        RigidBody body;
        Vec3 position;
        Eigen::Quaterniond rotation;
        bool valid;
    };
    const double half45 = std::sqrt(0.5);  // half diagonal of a unit square
    const Eigen::Quaterniond none = Eigen::Quaterniond::Identity(), lying(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
    const RigidBody cubeBody = RigidBody::box(Vec3(0.5, 0.5, 0.5)), unitSquare = RigidBody::box(Vec3(1, 1, 0.5)),
                    disc = RigidBody::cylinder(0.3, 0.5);
    std::vector<Case> cases;
    for (const double side : {1.0, -1.0})
    {
        const bool apart = side > 0;
        const double d = side * mm;
        cases.push_back({"face to face", &cube, cubeBody, Vec3(2.25 + d, 1.5, 1.5), none, apart});
        cases.push_back({"corner to face", &cube, unitSquare, Vec3(2 + half45 + d, 1.5, 1.5), aboutZ(M_PI / 4), apart});
        cases.push_back({"rim to face", &cube, disc, Vec3(2.3 + d, 1.5, 1.5), none, apart});
        cases.push_back({"rim to edge", &cube, disc, Vec3(2 + (0.3 + d) * half45, 2 + (0.3 + d) * half45, 1.5), none, apart});
        cases.push_back({"cap to face", &cube, disc, Vec3(2.25 + d, 1.5, 1.5), lying, apart});
        cases.push_back({"face to a single point", &single, cubeBody, Vec3(1.75 + d, 1.5, 1.5), none, apart});
        cases.push_back({"rim to a single point", &single, disc, Vec3(1.8 + d, 1.5, 1.5), none, apart});
        cases.push_back({"corner to a thin wall", &wall, unitSquare, Vec3(2 - half45 - d, 1.5, 1.5), aboutZ(M_PI / 4), apart});
    }
    for (const Case &c : cases)
    {
        for (const int dim : {2, 3})
        {
            // In 2D the same cases, seen from above (the lying cylinder's footprint is no disc).
            if (dim == 2 && c.rotation.isApprox(lying))
                continue;
            bool valid = false;
            if (dim == 2)
            {
                auto si = std::make_shared<ob::SpaceInformation>(space<2>(Vec3::Zero(), Vec3::Constant(4)));
                const RigidBodyValidityChecker<2> checker(si, treeOf<2>(*c.cloud, 4, 4), c.body);
                ob::ScopedState<> state(si);
                setPose<2>(state.get(), c.position, c.rotation);
                valid = checker.isValid(state.get());
            }
            else
            {
                auto si = std::make_shared<ob::SpaceInformation>(space<3>(Vec3::Zero(), Vec3::Constant(4)));
                const RigidBodyValidityChecker<3> checker(si, treeOf<3>(*c.cloud, 4, 4), c.body);
                ob::ScopedState<> state(si);
                setPose<3>(state.get(), c.position, c.rotation);
                valid = checker.isValid(state.get());
            }
            EXPECT_EQ(valid, c.valid) << c.name << " in " << dim << "D, " << (c.valid ? "1 mm apart" : "1 mm into it");
        }
    }
}

TEST(FclRobotChecker, ClearanceIsTheExactDistance)
{
    clearanceMatches<3>(kBox, 1e-6);
    // GJK on a curved shape stops within about 1e-5 of the distance.
    clearanceMatches<2>(kCylinder, 2e-5);
    // No points: nothing to meet.
    auto si = std::make_shared<ob::SpaceInformation>(space<3>(Vec3::Zero(), Vec3::Constant(8)));
    const RigidBodyValidityChecker<3> empty(si, std::make_shared<const AdaptiveTree<3>>(), kBox);
    ob::ScopedState<> state(si);
    setPose<3>(state.get(), Vec3::Constant(1), Eigen::Quaterniond::Identity());
    EXPECT_TRUE(empty.isValid(state.get()));
    EXPECT_EQ(empty.clearance(state.get()), kInf);
}

TEST(FclRobotChecker, BadArgumentsAreNamed)
{
    const auto tree2 = treeOf<2>(scatteredScene<2>(1, 8), 0.5, 8);
    const auto tree3 = treeOf<3>(scatteredScene<3>(1, 8), 0.5, 8);
    auto se2 = std::make_shared<ob::SpaceInformation>(space<2>(Vec3::Zero(), Vec3::Constant(8)));
    auto se3 = std::make_shared<ob::SpaceInformation>(space<3>(Vec3::Zero(), Vec3::Constant(8)));
    const auto message = [](const auto &make) {
        try
        {
            make();
        }
        catch (const InvalidArgument &e)
        {
            return std::string(e.what());
        }
        return std::string("no InvalidArgument");
    };
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se3, tree3, RigidBody::box(Vec3(0.5, -1, 0.2))); }), HasSubstr("-1"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se3, tree3, RigidBody::box(Vec3(0.5, 0.3, 0))); }),
                HasSubstr("0.3, 0)"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se3, tree3, RigidBody::box(Vec3(NAN, 1, 1))); }), HasSubstr("nan"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se3, tree3, RigidBody::cylinder(0, 1)); }), HasSubstr("radius"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se3, tree3, RigidBody::cylinder(0.2, kInf)); }), HasSubstr("length"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<2>(se2, tree2, RigidBody::cylinder(0.2, NAN)); }), HasSubstr("length"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<2>(se2, tree2, RigidBody::box(Vec3(0.5, 0, 0))); }),
                HasSubstr("(0.5, 0, 0)"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se3, nullptr, kBox); }), HasSubstr("null"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(se2, tree3, kBox); }), HasSubstr("SE3"));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<2>(se3, tree2, kBox); }), HasSubstr("SE2"));
    auto vector = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
    EXPECT_THAT(message([&] { RigidBodyValidityChecker<3>(vector, tree3, kBox); }), HasSubstr("RealVector"));
    // In 2D the height of the body does not matter.
    EXPECT_NO_THROW(RigidBodyValidityChecker<2>(se2, tree2, RigidBody::box(Vec3(0.5, 0.3, 0))));
    EXPECT_NO_THROW(RigidBodyValidityChecker<2>(se2, tree2, RigidBody::cylinder(0.3, 0)));
    // A state with a NaN is invalid, not a crash.
    const RigidBodyValidityChecker<3> checker(se3, tree3, kBox);
    ob::ScopedState<> state(se3);
    setPose<3>(state.get(), Vec3(NAN, 1, 1), Eigen::Quaterniond::Identity());
    EXPECT_FALSE(checker.isValid(state.get()));
}

namespace
{
    /// Random motions between valid states, turning as they go: a motion the validator passes
    /// must be clear at every state 2 mm of body travel apart (brute force).
    template <int D>
    void motionsMatchBruteForce(const std::shared_ptr<const AdaptiveTree<D>> &tree, const Vec3 &low, const Vec3 &high,
                                const RigidBody &body)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space<D>(low, high));
        auto checker = std::make_shared<RigidBodyValidityChecker<D>>(si, tree, body);
        si->setStateValidityChecker(checker);
        const RigidBodyMotionValidator<D> validator(si, checker);
        const std::vector<Aabb> boxes = leafBoxes<D>(*tree);
        const ob::RealVectorBounds &bounds = boundsOf<D>(si->getStateSpace());
        std::mt19937_64 rng(8);
        std::uniform_real_distribution<double> turn(-M_PI, M_PI), unit(-1, 1);
        ob::ScopedState<> a(si), b(si), between(si);
        // Anywhere, or near a leaf box (so that many motions head for an obstacle).
        const auto randomPose = [&](ob::State *state, bool nearBox) {
            do
            {
                const Aabb &near = boxes[std::uniform_int_distribution<std::size_t>(0, boxes.size() - 1)(rng)];
                Vec3 p = Vec3::Zero();
                for (int axis = 0; axis < D; ++axis)
                    p[axis] = nearBox ? std::uniform_real_distribution<double>(near.lo[axis] - 0.5, near.hi[axis] + 0.5)(rng)
                                      : std::uniform_real_distribution<double>(low[axis], high[axis])(rng);
                const Eigen::Quaterniond q =
                    D == 2 ? aboutZ(turn(rng)) : Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
                setPose<D>(state, p, q);
            } while (!checker->isValid(state));
        };
        int passed = 0, refused = 0, refusedButSeenClear = 0;
        for (int i = 0; i < 200; ++i)
        {
            // From a valid pose to one near a leaf box, or 1.5 m towards a pose anywhere (turning the
            // same fraction of the way), so that many motions pass and many meet an obstacle.
            randomPose(a.get(), false);
            randomPose(b.get(), i % 2 == 1);
            const Vec3 from = poseOf<D>(a.get()).position, to = poseOf<D>(b.get()).position;
            const double fraction = i % 2 == 1 ? 1.0 : std::min(1.0, 1.5 / std::max(1e-9, (to - from).norm()));
            si->getStateSpace()->interpolate(a.get(), b.get(), fraction, b.get());
            if (!checker->isValid(b.get()))
                continue;
            std::pair<ob::State *, double> last(between.get(), -1);
            const bool valid = validator.checkMotion(a.get(), b.get(), last);
            EXPECT_EQ(validator.checkMotion(a.get(), b.get()), valid);
            const int steps = static_cast<int>(std::ceil(checker->maxPointTravel(a.get(), b.get()) / 2e-3)) + 1;
            bool seenHit = false;
            for (int k = 0; k <= steps && !seenHit; ++k)
            {
                si->getStateSpace()->interpolate(a.get(), b.get(), double(k) / steps, between.get());
                seenHit = bruteVerdict<D>(boxes, body, between.get(), bounds) == Verdict::Hit;
            }
            if (valid)
            {
                EXPECT_FALSE(seenHit) << "motion " << i << ": passed, but the body meets a box along it";
                ++passed;
            }
            else
            {
                ++refused;
                refusedButSeenClear += !seenHit;
                // Up to its lastValid fraction the motion was proved clear.
                ASSERT_GE(last.second, 0.0);
                ASSERT_LT(last.second, 1.0);
                for (int k = 0; k <= 20; ++k)
                {
                    si->getStateSpace()->interpolate(a.get(), b.get(), last.second * k / 20, between.get());
                    EXPECT_NE(bruteVerdict<D>(boxes, body, between.get(), bounds), Verdict::Hit) << "motion " << i;
                }
            }
        }
        EXPECT_GE(passed, 30) << refused << " refused";
        EXPECT_GE(refused, 30) << passed << " passed";
        // A refusal with no contact seen comes only from the margin (0.1 mm) or a graze thinner
        // than the 2 mm steps: rare.
        EXPECT_LE(refusedButSeenClear, refused / 10) << refusedButSeenClear << " of " << refused;
    }
}  // namespace

TEST(RigidBodyMotionValidator, Se2MotionsMatchBruteForce)
{
    constexpr double extent = 8;
    const auto tree = treeOf<2>(scatteredScene<2>(7, extent), 0.5, extent);
    for (const RigidBody &body : {kBox, kCylinder})
        motionsMatchBruteForce<2>(tree, Vec3::Constant(0.5), Vec3::Constant(extent - 0.5), body);
}

TEST(RigidBodyMotionValidator, Se3MotionsMatchBruteForce)
{
    constexpr double extent = 8;
    const auto tree = treeOf<3>(scatteredScene<3>(7, extent), 0.5, extent);
    for (const RigidBody &body : {kBox, kCylinder})
        motionsMatchBruteForce<3>(tree, Vec3::Constant(0.5), Vec3::Constant(extent - 0.5), body);
}

// A thin body sweeping across a single point: both ends are clear, the middle is not. A discrete
// validator that looks only at the ends passes it; this one must not.
TEST(RigidBodyMotionValidator, CatchesAHitBetweenTwoClearEnds)
{
    PointCloud cloud;
    cloud.points.emplace_back(2, 2, 2);
    const auto tree = treeOf<3>(cloud, 0.25, 4);
    auto si = std::make_shared<ob::SpaceInformation>(space<3>(Vec3::Zero(), Vec3::Constant(4)));
    auto checker = std::make_shared<RigidBodyValidityChecker<3>>(si, tree, RigidBody::box(Vec3(0.02, 0.8, 0.02)));
    si->setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(0.99);
    si->setup();
    ob::ScopedState<> a(si), b(si);
    setPose<3>(a.get(), Vec3(1.5, 2, 2), Eigen::Quaterniond::Identity());
    setPose<3>(b.get(), Vec3(2.5, 2, 2), Eigen::Quaterniond::Identity());
    ASSERT_TRUE(checker->isValid(a.get()));
    ASSERT_TRUE(checker->isValid(b.get()));
    EXPECT_TRUE(ob::DiscreteMotionValidator(si).checkMotion(a.get(), b.get())) << "the discrete check looks at the ends only";
    const RigidBodyMotionValidator<3> validator(si, checker);
    std::pair<ob::State *, double> last(nullptr, -1);
    EXPECT_FALSE(validator.checkMotion(a.get(), b.get(), last));
    EXPECT_NEAR(last.second, 0.49, 0.011) << "the body's face reaches the point at x = 1.99";
    // 5 cm beside the point (the body spans y 2.05 to 2.85) the same sweep is clear.
    setPose<3>(a.get(), Vec3(1.5, 2.45, 2), Eigen::Quaterniond::Identity());
    setPose<3>(b.get(), Vec3(2.5, 2.45, 2), Eigen::Quaterniond::Identity());
    EXPECT_TRUE(validator.checkMotion(a.get(), b.get()));
    EXPECT_THROW(RigidBodyMotionValidator<3>(si, nullptr), InvalidArgument);
}

TEST(FclRobotChecker, RrtConnectTurnsTheBodyThroughAHole)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // A wall at x = 2 of points 2 cm apart, with a 0.6 m square hole around (2, 2, 2). The body is
    // 0.8 m along y: it fits through only turned.
    PointCloud cloud;
    for (int i = 0; i < 200; ++i)
        for (int j = 0; j < 200; ++j)
        {
            const double y = i * 0.02, z = j * 0.02;
            if (std::abs(y - 2) > 0.3 || std::abs(z - 2) > 0.3)
                cloud.points.emplace_back(2, y, z);
        }
    const auto tree = treeOf<3>(cloud, 0.25, 4);
    const RigidBody body = RigidBody::box(Vec3(0.2, 0.8, 0.2));
    // The centre may not go past the wall's ends, so the hole is the only way.
    const Vec3 low(0.5, 0.5, 0.5), high(3.5, 3.5, 3.5);

    og::SimpleSetup ss(space<3>(low, high));
    const auto si = ss.getSpaceInformation();
    auto checker = std::make_shared<RigidBodyValidityChecker<3>>(si, tree, body);
    ss.setStateValidityChecker(checker);
    si->setMotionValidator(std::make_shared<RigidBodyMotionValidator<3>>(si, checker));
    ss.setPlanner(std::make_shared<og::RRTConnect>(si));
    ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
    setPose<3>(start.get(), Vec3(1, 2, 2), Eigen::Quaterniond::Identity());
    setPose<3>(goal.get(), Vec3(3, 2, 2), Eigen::Quaterniond::Identity());
    ss.setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);

    og::PathGeometric path = ss.getSolutionPath();
    EXPECT_TRUE(path.check());
    const auto boxes = leafBoxes<3>(*tree);
    const ob::RealVectorBounds &bounds = boundsOf<3>(ss.getStateSpace());
    // The path's own states were checked by the checker: clear by brute force.
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        EXPECT_NE(bruteVerdict<3>(boxes, body, path.getState(i), bounds), Verdict::Hit) << "waypoint " << i;
    }
    // Cut into 2 cm pieces, the path has states the planner never looked at: the motion
    // validator proved them clear, and the brute force must agree on every one.
    path.interpolate(static_cast<unsigned>(std::ceil(path.length() / 0.02)) + 1);
    int unsure = 0, hits = 0;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const Verdict v = bruteVerdict<3>(boxes, body, path.getState(i), bounds);
        if (v != Verdict::Unsure)
        {
            EXPECT_EQ(checker->isValid(path.getState(i)), v == Verdict::Clear) << "state " << i << " of " << path.getStateCount();
        }
        unsure += v == Verdict::Unsure;
        hits += v == Verdict::Hit;
    }
    EXPECT_LE(unsure, 2);
    EXPECT_EQ(hits, 0);
    // The body did turn: somewhere near the wall its long axis is off y by more than 45 degrees.
    double turned = 0;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const Pose pose = poseOf<3>(path.getState(i));
        if (std::abs(pose.position.x() - 2) < 0.2)
            turned = std::max(turned, std::acos(std::min(1.0, std::abs(pose.rotation.col(1).y()))));
    }
    EXPECT_GT(turned, M_PI / 4);
}
