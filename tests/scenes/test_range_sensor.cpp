// The simulated range sensor: every beam's first hit against brute force over all world points
// (random worlds in 2D and 3D, and the real room scan), the beam patterns, the pose, the
// determinism and size of the noise, and the bad inputs.

#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/range_sensor.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

namespace aoctomap
{
    namespace
    {
        /// The first hit by definition: the least projection (clamped at 0) of the points within
        /// r of the ray from o along d, up to maxRange; -1 for none.
        template <int D>
        double bruteForceHit(const PointCloud &world, const Eigen::Matrix<double, D, 1> &o, const Eigen::Matrix<double, D, 1> &d,
                             double r, double maxRange)
        {
            double best = -1;
            for (const Point3 &point : world.points)
            {
                const Eigen::Matrix<double, D, 1> p = point.head<D>();
                const double t = (p - o).dot(d);
                const double distance = (p - (o + std::max(t, 0.0) * d)).norm();
                if (distance <= r && t <= maxRange && (best < 0 || std::max(t, 0.0) < best))
                    best = std::max(t, 0.0);
            }
            return best;
        }

        template <int D>
        Eigen::Matrix<double, D, 1> randomUnit(std::mt19937_64 &rng)
        {
            std::normal_distribution<double> normal;
            Eigen::Matrix<double, D, 1> v;
            for (int a = 0; a < D; ++a)
                v[a] = normal(rng);
            return v.normalized();
        }

        /// room_scan1.pcd as a world, in a tree of 0.1 m leaves, with the middle of its box.
        struct RoomScene
        {
            PointCloud world = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
            AdaptiveTree<3> tree{world, TreeResolution::leafSize(0.1)};
            Eigen::Vector3d centre = (world.bounds().min + world.bounds().max) / 2;
        };

        template <int D>
        void firstHitsMatchBruteForce()
        {
            std::mt19937_64 rng(D);
            std::uniform_real_distribution<double> coordinate(0, 20);
            PointCloud world;
            for (int i = 0; i < (D == 2 ? 3000 : 8000); ++i)
                world.points.emplace_back(coordinate(rng), coordinate(rng), D == 3 ? coordinate(rng) : 0.0);
            const AdaptiveTree<D> tree(world, TreeResolution::leafSize(0.5));
            RangeSensorOptions options;
            options.maxRange = 12;
            options.hitRadius = D == 2 ? 0.05 : 0.3;
            const RangeSensor<D> sensor(D == 2 ? planarBeams(8, 360) : ringBeams({0}, 8), options);
            int hits = 0, misses = 0;
            for (int q = 0; q < 400; ++q)
            {
                Eigen::Matrix<double, D, 1> o;
                for (int a = 0; a < D; ++a)
                    o[a] = coordinate(rng);
                const Eigen::Matrix<double, D, 1> d = randomUnit<D>(rng);
                const double expected = bruteForceHit<D>(world, o, d, options.hitRadius, options.maxRange);
                const double got = sensor.firstHit(tree, o, d);
                (expected < 0 ? misses : hits)++;
                if (expected < 0)
                    EXPECT_LT(got, 0) << "query " << q;
                else
                    EXPECT_NEAR(got, expected, 1e-9) << "query " << q;
            }
            EXPECT_GT(hits, 100);
            EXPECT_GT(misses, 10) << "the range limit is exercised";
        }

        bool identical(const PointCloud &a, const PointCloud &b)
        {
            return a.size() == b.size() && std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(Point3)) == 0;
        }
    }  // namespace

    TEST(RangeSensor, FirstHitsMatchBruteForce2D)
    {
        firstHitsMatchBruteForce<2>();
    }
    TEST(RangeSensor, FirstHitsMatchBruteForce3D)
    {
        firstHitsMatchBruteForce<3>();
    }

    TEST(RangeSensor, AHitJustPastAPieceEndIsNotMissed)
    {
        // The ray is walked in pieces of 6 m here (20 hit radii). A lies past the first piece's
        // end but within the hit radius of it, so the first piece finds it; B lies nearer along
        // the ray but farther from that end than the radius, so only the second piece finds it.
        // The nearer one must win.
        const PointCloud world{{Point3(6.1, 0.2, 0), Point3(6.05, 0.299, 0), Point3(20, 20, 20)}};
        const AdaptiveTree<3> tree(world, TreeResolution::leafSize(0.5));
        RangeSensorOptions options;
        options.hitRadius = 0.3;
        const RangeSensor<3> sensor(ringBeams({0}, 1), options);
        EXPECT_NEAR(sensor.firstHit(tree, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()), 6.05, 1e-12);
        EXPECT_NEAR(bruteForceHit<3>(world, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.3, 30), 6.05, 1e-12);
    }

    TEST(RangeSensor, PatternsHaveTheirBeams)
    {
        const BeamPattern planar = planarBeams(720, 270);
        ASSERT_EQ(planar.directions.size(), 720u);
        EXPECT_NEAR(std::atan2(planar.directions.front().y(), planar.directions.front().x()), -135 * std::numbers::pi / 180,
                    1e-12);
        EXPECT_NEAR(std::atan2(planar.directions.back().y(), planar.directions.back().x()), 135 * std::numbers::pi / 180, 1e-12);
        const std::vector<double> rings = hdl32Elevations();
        ASSERT_EQ(rings.size(), 32u);
        EXPECT_NEAR(rings.front(), -30.67, 1e-12);
        EXPECT_NEAR(rings.back(), 10.67, 1e-9);
        const BeamPattern spinning = ringBeams(rings, 1024);
        EXPECT_EQ(spinning.directions.size(), 32u * 1024u);
        for (const Eigen::Vector3d &d : spinning.directions)
            ASSERT_NEAR(d.norm(), 1, 1e-12);
    }

    TEST(RangeSensor, ScansTheRealRoomLikeBruteForce)
    {
        // room_scan1.pcd as the world, scanned from the middle of its box by a 32-ring sensor: a
        // sample of the beams against brute force over all 112,586 points.
        const RoomScene room;
        const PointCloud &world = room.world;
        const AdaptiveTree<3> &tree = room.tree;
        const Eigen::Vector3d &centre = room.centre;
        RangeSensorOptions options;
        options.hitRadius = 0.05;
        const RangeSensor<3> sensor(ringBeams(hdl32Elevations(), 128), options);
        const PointCloud scan = sensor.scan(tree, centre, Eigen::Quaterniond::Identity());
        EXPECT_GT(scan.size(), sensor.pattern().directions.size() / 2) << "an indoor scan sees walls on most beams";
        for (std::size_t beam = 0; beam < sensor.pattern().directions.size(); beam += 97)
        {
            const Eigen::Vector3d d = sensor.pattern().directions[beam];
            const double expected = bruteForceHit<3>(world, centre, d, options.hitRadius, options.maxRange);
            const double got = sensor.firstHit(tree, centre, d);
            if (expected < 0)
                EXPECT_LT(got, 0) << "beam " << beam;
            else
                EXPECT_NEAR(got, expected, 1e-9) << "beam " << beam;
        }
        for (const Point3 &hit : scan.points)
            ASSERT_TRUE(tree.anyPointNear(hit, options.hitRadius + 1e-9)) << "a hit lies at a world point";
    }

    TEST(RangeSensor, MissesAreTheBeamsWithoutAReturn)
    {
        // The room scan from the middle of its box, turned so the beams leave through its open
        // parts too: every beam is a hit or a miss at maxRange along it, in beam order, and a miss
        // is exactly a beam whose first hit (checked against brute force above) is beyond range.
        const RoomScene room;
        const AdaptiveTree<3> &tree = room.tree;
        const Eigen::Vector3d &centre = room.centre;
        RangeSensorOptions options;
        options.maxRange = 3;
        const RangeSensor<3> sensor(ringBeams(hdl32Elevations(), 64), options);
        const Eigen::Quaterniond pose(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
        PointCloud misses;
        misses.points.emplace_back(1, 2, 3);  // a stale point: the call replaces what was there
        const PointCloud hits = sensor.scan(tree, centre, pose, 0, &misses);
        ASSERT_EQ(hits.size() + misses.size(), sensor.pattern().directions.size());
        ASSERT_GT(misses.size(), 50u);
        ASSERT_GT(hits.size(), 50u);
        std::size_t hit = 0, miss = 0;
        for (const Eigen::Vector3d &beam : sensor.pattern().directions)
        {
            const Eigen::Vector3d d = pose * beam;
            if (sensor.firstHit(tree, centre, d) < 0)
                ASSERT_TRUE(misses.points[miss++].isApprox(centre + options.maxRange * d, 1e-12));
            else
                ASSERT_NEAR((hits.points[hit++] - centre).normalized().dot(d), 1, 1e-12);
        }
        EXPECT_EQ(hits.points, sensor.scan(tree, centre, pose).points) << "asking for misses changes no hit";

        // A beam cut short by the blind zone returned something: it is neither a hit nor a miss.
        PointCloud wall;
        for (int i = -20; i <= 20; ++i)
            wall.points.emplace_back(0.05, 0.01 * i, 0);
        const RangeSensor<2> blind(planarBeams(3, 20));
        const PointCloud none = blind.scan(AdaptiveTree<2>(wall, TreeResolution::leafSize(0.25)), Eigen::Vector3d::Zero(),
                                           Eigen::Quaterniond::Identity(), 0, &misses);
        EXPECT_TRUE(none.empty());
        EXPECT_TRUE(misses.empty());
    }

    TEST(RangeSensor, ThePoseTurnsAndMovesTheBeams)
    {
        // A wall at x = 10 (2D): a sensor at (2, 1) facing +x sees it at range 8; turned by 90
        // degrees its forward beam runs parallel to the wall and misses.
        PointCloud wall;
        for (int i = -200; i <= 200; ++i)
            wall.points.emplace_back(10, 0.05 * i, 0);
        const AdaptiveTree<2> tree(wall, TreeResolution::leafSize(0.25));
        const RangeSensor<2> sensor(planarBeams(1, 90));
        const PointCloud ahead = sensor.scan(tree, Eigen::Vector3d(2, 1, 0), Eigen::Quaterniond::Identity());
        ASSERT_EQ(ahead.size(), 1u);
        EXPECT_NEAR(ahead.points[0].x(), 10, 0.05 + 1e-9);
        EXPECT_NEAR(ahead.points[0].y(), 1, 1e-12);
        const Eigen::Quaterniond left(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
        EXPECT_TRUE(sensor.scan(tree, Eigen::Vector3d(2, 1, 0), left).empty());
        // Pitch and roll do not tilt a planar scanner: only the heading of its x axis counts.
        const RangeSensor<2> fan(planarBeams(31, 120));
        const Eigen::Quaterniond tilted = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())) *
                                          Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitX());
        const Eigen::Quaterniond heading(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
        const PointCloud level = fan.scan(tree, Eigen::Vector3d(2, 1, 0), heading);
        const PointCloud tiltedScan = fan.scan(tree, Eigen::Vector3d(2, 1, 0), tilted);
        ASSERT_GT(level.size(), 10u);
        ASSERT_EQ(tiltedScan.size(), level.size());
        for (std::size_t i = 0; i < level.size(); ++i)
            EXPECT_TRUE(tiltedScan.points[i].isApprox(level.points[i], 1e-12)) << i;
    }

    TEST(RangeSensor, NoiseIsSeededAndHasItsSigma)
    {
        PointCloud wall;
        for (int i = -400; i <= 400; ++i)
            for (int j = -400; j <= 400; j += 4)
                wall.points.emplace_back(10, 0.025 * i, 0.025 * j);
        const AdaptiveTree<3> tree(wall, TreeResolution::leafSize(0.25));
        RangeSensorOptions options;
        options.noiseSigma = 0.02;
        options.hitRadius = 0.06;
        const RangeSensor<3> sensor(ringBeams({-5, 0, 5}, 400), options);
        const PointCloud a = sensor.scan(tree, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), 7);
        const PointCloud b = sensor.scan(tree, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), 7);
        const PointCloud c = sensor.scan(tree, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), 8);
        EXPECT_TRUE(identical(a, b)) << "the same seed and frame give the same scan";
        EXPECT_FALSE(identical(a, c)) << "another frame draws other noise";
        RangeSensorOptions exact = options;
        exact.noiseSigma = 0;
        const RangeSensor<3> exactSensor(sensor.pattern(), exact);
        const PointCloud truth = exactSensor.scan(tree, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), 7);
        ASSERT_EQ(truth.size(), a.size());
        ASSERT_GT(a.size(), 200u);
        double sum = 0, squares = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            const double error = a.points[i].norm() - truth.points[i].norm();
            sum += error;
            squares += error * error;
        }
        const double n = static_cast<double>(a.size());
        EXPECT_NEAR(sum / n, 0, 4 * options.noiseSigma / std::sqrt(n));
        EXPECT_NEAR(std::sqrt(squares / n), options.noiseSigma, 0.2 * options.noiseSigma);
    }

    TEST(RangeSensor, BadSettingsAreRefused)
    {
        EXPECT_THROW(planarBeams(0, 270), InvalidArgument);
        EXPECT_THROW(planarBeams(10, 0), InvalidArgument);
        EXPECT_THROW(planarBeams(10, 400), InvalidArgument);
        EXPECT_THROW(ringBeams({}, 10), InvalidArgument);
        EXPECT_THROW(ringBeams({0}, 0), InvalidArgument);
        EXPECT_THROW(ringBeams({95}, 10), InvalidArgument);
        EXPECT_THROW(RangeSensor<2>(BeamPattern{}), InvalidArgument);
        EXPECT_THROW(RangeSensor<2>(ringBeams({10}, 4)), InvalidArgument) << "a 2D sensor's beams lie in the plane";
        EXPECT_THROW(RangeSensor<3>(BeamPattern{{Eigen::Vector3d(2, 0, 0)}}), InvalidArgument);
        for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
        {
            RangeSensorOptions options;
            options.maxRange = bad;
            EXPECT_THROW(RangeSensor<2>(planarBeams(4, 90), options), InvalidArgument) << bad;
            options = {};
            options.hitRadius = bad;
            EXPECT_THROW(RangeSensor<2>(planarBeams(4, 90), options), InvalidArgument) << bad;
        }
        RangeSensorOptions noisy;
        noisy.noiseSigma = -0.1;
        EXPECT_THROW(RangeSensor<2>(planarBeams(4, 90), noisy), InvalidArgument);
        for (const double bad : {-0.1, 30.0, std::nan("")})
        {
            RangeSensorOptions blind;
            blind.minRange = bad;
            EXPECT_THROW(RangeSensor<2>(planarBeams(4, 90), blind), InvalidArgument) << bad;
        }
        const AdaptiveTree<2> tree(PointCloud{{Point3(1, 1, 0)}}, TreeResolution::leafSize(1));
        const RangeSensor<2> sensor(planarBeams(4, 90));
        EXPECT_THROW(sensor.scan(tree, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Quaterniond::Identity()), InvalidArgument);
        EXPECT_THROW(sensor.scan(tree, Eigen::Vector3d::Zero(), Eigen::Quaterniond(0, 0, 0, 0)), InvalidArgument);
    }
}  // namespace aoctomap
