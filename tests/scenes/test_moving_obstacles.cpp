// Moving obstacles: exact ray casts against a fine march along the ray, tracks and speeds, seeded
// placement, and the sensor seeing them.

#include "aoctomap/scenes/moving_obstacles.h"

#include "aoctomap/error.h"
#include "aoctomap/scenes/range_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace aoctomap;

namespace
{
    /// The first s in [0, maxRange] on a grid of `step` where o + s d lies in the solid (distance
    /// 0), or -1: the brute-force reference of rayHit.
    double marchedHit(const MovingObstacle &o, const Point3 &from, const Point3 &d, double t, int dims, double maxRange,
                      double step)
    {
        for (double s = 0; s <= maxRange; s += step)
            if (o.distance(from + s * d, t, dims) == 0)
                return s;
        return -1;
    }

    const Box3 kArea{Point3(0, 0, 0), Point3(20, 15, 3)};
}  // namespace

TEST(MovingObstacles, RayHitsMatchAFineMarch)
{
    MovingObstacleOptions options;
    options.count = 8;
    options.seed = 4;
    const auto obstacles = randomObstacles(kArea, options);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    int hits = 0;
    for (const int dims : {2, 3})
        for (int q = 0; q < 400; ++q)
        {
            const MovingObstacle &o = obstacles[static_cast<std::size_t>(q) % obstacles.size()];
            const double t = 10 * u(rng);
            // Rays aimed near the obstacle, from outside it.
            const Point3 c = o.centreAt(t);
            Point3 from(20 * u(rng), 15 * u(rng), dims == 3 ? 3 * u(rng) : c.z());
            if (o.distance(from, t, dims) == 0)
                continue;
            Point3 aim = c + Point3(u(rng) - 0.5, u(rng) - 0.5, dims == 3 ? u(rng) - 0.5 : 0.0);
            if (dims == 2)
                aim.z() = from.z();
            const Point3 d = (aim - from).normalized();
            const double exact = o.rayHit(from, d, t, dims);
            const double marched = marchedHit(o, from, d, t, dims, 40, 1e-3);
            ASSERT_EQ(exact < 0, marched < 0)
                << "dims " << dims << " ray " << q << ": exact " << exact << ", marched " << marched;
            if (exact < 0)
                continue;
            ++hits;
            EXPECT_NEAR(exact, marched, 1.01e-3);
            EXPECT_NEAR(o.distance(from + exact * d, t, dims), 0.0, 1e-9);
        }
    EXPECT_GT(hits, 400);
}

TEST(MovingObstacles, TracksHaveTheirSpeedAndStayInTheArea)
{
    MovingObstacleOptions options;
    options.count = 6;
    const auto obstacles = randomObstacles(kArea, options);
    ASSERT_EQ(obstacles.size(), 6u);
    for (const MovingObstacle &o : obstacles)
    {
        EXPECT_GE(o.speed, options.minSpeed);
        EXPECT_LE(o.speed, options.maxSpeed);
        for (double t = 0; t < 60; t += 0.37)
        {
            const Point3 c = o.centreAt(t);
            EXPECT_GE(c.x() - o.halfSize.x(), kArea.min.x() - 1e-9);
            EXPECT_LE(c.x() + o.halfSize.x(), kArea.max.x() + 1e-9);
            EXPECT_GE(c.y() - o.halfSize.y(), kArea.min.y() - 1e-9);
            EXPECT_LE(c.y() + o.halfSize.y(), kArea.max.y() + 1e-9);
            // Over a short step the centre moves at the track's speed (a chord of the circle is
            // barely shorter; a straight track's turn may fall inside the step).
            const double moved = (o.centreAt(t + 1e-4) - c).norm() / 1e-4;
            if (o.track == MovingObstacle::Track::Circle)
                EXPECT_NEAR(moved, o.speed, 1e-3 * o.speed);
            else
                EXPECT_LE(moved, o.speed * (1 + 1e-6));
        }
    }
    // The same seed gives the same obstacles; another seed others.
    EXPECT_EQ(randomObstacles(kArea, options)[2].centreAt(3.5), obstacles[2].centreAt(3.5));
    options.seed = 2;
    EXPECT_NE(randomObstacles(kArea, options)[2].centreAt(3.5), obstacles[2].centreAt(3.5));
}

TEST(MovingObstacles, TheSensorSeesThem)
{
    // An empty world and one box in front of a planar sensor: the beams that meet the box stop on
    // its face, the others return nothing.
    const AdaptiveTree<2> world(PointCloud{}, TreeResolution::depth(3),
                                AdaptiveTree<2>::Box(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 20)));
    MovingObstacle box;
    box.shape = MovingObstacle::Shape::Box;
    box.halfSize = Point3(0.5, 1.0, 0.8);
    box.from = box.to = Point3(8, 10, 0.8);
    const RangeSensor<2> sensor(planarBeams(181, 180), {30, 0.05, 0, 1});
    const PointCloud hits = sensor.scan(world, {box}, 0, Point3(2, 10, 0.5), Eigen::Quaterniond::Identity());
    ASSERT_GT(hits.size(), 5u);
    for (const Point3 &h : hits.points)
    {
        EXPECT_NEAR(h.x(), 7.5, 1e-9);
        EXPECT_LE(std::abs(h.y() - 10), 1.0 + 1e-9);
    }
    // Beams within the box's angle all hit: atan(1 / 5.5) either side of x, one degree apart.
    const int expected = 2 * static_cast<int>(std::floor(std::atan(1.0 / 5.5) * 180 / M_PI)) + 1;
    EXPECT_EQ(static_cast<int>(hits.size()), expected);
    // From inside the box every beam starts in it: range 0, below the blind zone, no hit at all.
    EXPECT_TRUE(sensor.scan(world, {box}, 0, Point3(8, 10, 0.5), Eigen::Quaterniond::Identity()).empty());
}

TEST(MovingObstacles, BadOptionsAreRefused)
{
    MovingObstacleOptions options;
    options.count = -1;
    EXPECT_THROW(randomObstacles(kArea, options), InvalidArgument);
    options = {};
    options.minSpeed = 0;
    EXPECT_THROW(randomObstacles(kArea, options), InvalidArgument);
    options = {};
    options.maxSize = options.minSize / 2;
    EXPECT_THROW(randomObstacles(kArea, options), InvalidArgument);
    EXPECT_THROW(randomObstacles(Box3{Point3(0, 0, 0), Point3(2, 2, 2)}, {}), InvalidArgument);
    EXPECT_THROW(randomObstacles(Box3{}, {}), InvalidArgument);
}
