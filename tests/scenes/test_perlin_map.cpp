// Perlin maps: determinism, the obstacle fraction, point counts, start/goal clearance (against
// brute force), narrow passages, and option validation.

#include "aoctomap/error.h"
#include "aoctomap/scenes/perlin_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace aoctomap
{
    namespace
    {
        using ::testing::HasSubstr;

        // FNV-1a over the bytes of the coordinates: any change of any bit shows.
        std::uint64_t checksum(const std::vector<Point3> &points, std::size_t count)
        {
            std::uint64_t h = 0xCBF29CE484222325ULL;
            for (std::size_t i = 0; i < std::min(count, points.size()); ++i)
                for (int axis = 0; axis < 3; ++axis)
                {
                    std::uint64_t bits;
                    const double v = points[i][axis];
                    std::memcpy(&bits, &v, sizeof bits);
                    for (int b = 0; b < 8; ++b)
                    {
                        h ^= (bits >> (8 * b)) & 0xFF;
                        h *= 0x100000001B3ULL;
                    }
                }
            return h;
        }

        bool identical(const PointCloud &a, const PointCloud &b)
        {
            return a.size() == b.size() && std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(Point3)) == 0;
        }

        double nearestDistance(const PointCloud &cloud, const Point3 &p)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const Point3 &q : cloud.points)
                best = std::min(best, (q - p).squaredNorm());
            return std::sqrt(best);
        }

        // The default map is the expensive one; build it once for the whole suite.
        const PerlinMap &defaultMap()
        {
            static const PerlinMap map{PerlinMapOptions{}};
            return map;
        }

        const PointCloud &defaultPoints()
        {
            static const PointCloud cloud = defaultMap().samplePoints();
            return cloud;
        }
    }  // namespace

    TEST(PerlinMap, SameSeedGivesTheSamePointsBitForBit)
    {
        const PerlinMap again{PerlinMapOptions{}};
        EXPECT_TRUE(identical(defaultPoints(), again.samplePoints()));
        EXPECT_EQ(defaultMap().threshold(), again.threshold());

        const PerlinMap a(PerlinMap::small(7));
        const PerlinMap b(PerlinMap::small(7));
        EXPECT_TRUE(identical(a.samplePoints(), b.samplePoints()));
        EXPECT_EQ(a.start(), b.start());
        EXPECT_EQ(a.goal(), b.goal());
    }

    TEST(PerlinMap, OneThreadGivesTheSamePointsAsEvery)
    {
        // The noise is evaluated in parallel rows; limited to one thread the map is the same.
        std::optional<PerlinMap> serial;
        {
            const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
            serial.emplace(PerlinMapOptions{});
        }
        EXPECT_TRUE(identical(defaultPoints(), serial->samplePoints()));
        EXPECT_EQ(defaultMap().threshold(), serial->threshold());
    }

    TEST(PerlinMap, KnownChecksumPinsTheGenerator)
    {
        // Recorded from this implementation; a change means every stored benchmark map changes.
        EXPECT_EQ(checksum(defaultPoints().points, 10'000), 0x6631fc66e0653255ULL);
        const PerlinMap small(PerlinMap::small(0));
        EXPECT_EQ(checksum(small.samplePoints().points, 10'000), 0x7994bcb1cd3d3411ULL);
        EXPECT_EQ(defaultMap().start(), Point3(5, 75, 0));
        EXPECT_EQ(defaultMap().goal(), Point3(189.3125, 61.75, 0));
        EXPECT_EQ(small.start(), Point3(5, 75, 0));
    }

    TEST(PerlinMap, DifferentSeedsGiveDifferentMaps)
    {
        const PerlinMap a(PerlinMap::small(1));
        const PerlinMap b(PerlinMap::small(2));
        EXPECT_NE(checksum(a.samplePoints().points, 1000), checksum(b.samplePoints().points, 1000));
        std::size_t disagree = 0;
        for (int i = 0; i < 100; ++i)
            for (int j = 0; j < 75; ++j)
                disagree += a.isObstacle(2.0 * i + 1, 2.0 * j + 1) != b.isObstacle(2.0 * i + 1, 2.0 * j + 1);
        EXPECT_GT(disagree, 7500u / 4);
    }

    TEST(PerlinMap, LatticeObstacleFractionIsExact)
    {
        const PerlinMap small(PerlinMap::small(3));
        for (const PerlinMap *map : {&defaultMap(), &small})
        {
            const double sites = static_cast<double>(map->columns() * map->rows());
            EXPECT_EQ(map->pointCount(), static_cast<std::size_t>(std::round(0.45 * sites)));
            EXPECT_NEAR(static_cast<double>(map->pointCount()) / sites, 0.45, 0.45 * 0.005);
        }
    }

    TEST(PerlinMap, AreaObstacleFractionMatchesOffTheLattice)
    {
        // A regular grid unrelated to the jittered lattice sees the same fraction of obstacle.
        const PerlinMap &map = defaultMap();
        std::size_t obstacle = 0;
        const int nx = 1000, ny = 750;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                obstacle += map.isObstacle((i + 0.5) * 200.0 / nx, (j + 0.5) * 150.0 / ny);
        EXPECT_NEAR(static_cast<double>(obstacle) / (nx * ny), 0.45, 0.45 * 0.005);
    }

    TEST(PerlinMap, PointCountsMatchTheRequest)
    {
        EXPECT_NEAR(static_cast<double>(defaultPoints().size()), 1.2e6, 1.2e6 * 0.01);
        EXPECT_EQ(defaultPoints().size(), defaultMap().pointCount());
        for (std::uint64_t seed : {0u, 5u})
        {
            const PerlinMap small(PerlinMap::small(seed));
            EXPECT_NEAR(static_cast<double>(small.samplePoints().size()), 35'000, 35'000 * 0.01);
        }
        PerlinMapOptions options;
        options.points = 100'000;
        options.width = 50;
        options.height = 300;
        EXPECT_NEAR(static_cast<double>(PerlinMap(options).pointCount()), 1e5, 1e5 * 0.01);
    }

    TEST(PerlinMap, EveryPointIsInsideTheBoxAndInObstacle)
    {
        const PerlinMap &map = defaultMap();
        for (const Point3 &p : defaultPoints().points)
        {
            ASSERT_TRUE(p.x() >= 0 && p.x() <= 200 && p.y() >= 0 && p.y() <= 150 && p.z() == 0) << p.transpose();
            ASSERT_TRUE(map.isObstacle(p.x(), p.y())) << p.transpose();
        }
        const Box3 box = map.bounds();
        EXPECT_EQ(box.min, Point3(0, 0, 0));
        EXPECT_EQ(box.max, Point3(200, 150, 0));
    }

    TEST(PerlinMap, LatticeSitesAgreeWithTheNoise)
    {
        const PerlinMap map(PerlinMap::small(11));
        for (std::size_t row = 0; row < map.rows(); ++row)
            for (std::size_t column = 0; column < map.columns(); ++column)
            {
                const Point3 p = map.site(column, row);
                ASSERT_GE(p.x(), column * map.cellWidth());
                ASSERT_LT(p.x(), (column + 1) * map.cellWidth());
                ASSERT_GE(p.y(), row * map.cellHeight());
                ASSERT_LT(p.y(), (row + 1) * map.cellHeight());
                ASSERT_EQ(map.siteIsObstacle(column, row), map.isObstacle(p.x(), p.y()));
            }
    }

    TEST(PerlinMap, NoiseIsBoundedAndContinuous)
    {
        const PerlinMap &map = defaultMap();
        double largest = 0;
        for (int i = 0; i < 400; ++i)
            for (int j = 0; j < 300; ++j)
            {
                const double x = i * 0.5, y = j * 0.5;
                const double n = map.noise(x, y);
                largest = std::max(largest, std::abs(n));
                // The finest octave has a 12 m period: a 1 mm step changes the noise very little.
                ASSERT_LT(std::abs(map.noise(x + 1e-3, y) - n), 1e-3);
            }
        EXPECT_LT(largest, 1.0);
        EXPECT_GT(largest, 0.3);
        EXPECT_GT(map.threshold(), 0);
        EXPECT_LT(map.threshold(), largest);
    }

    TEST(PerlinMap, StartAndGoalAreFreeWithClearanceAgainstBruteForce)
    {
        for (std::uint64_t seed : {0u, 1u, 2u, 3u})
        {
            PerlinMapOptions options;
            options.seed = seed;
            const PerlinMap map = seed == 0 ? defaultMap() : PerlinMap(options);
            const PointCloud cloud = seed == 0 ? defaultPoints() : map.samplePoints();
            for (const Point3 &spot : {map.start(), map.goal()})
            {
                SCOPED_TRACE("seed " + std::to_string(seed));
                EXPECT_FALSE(map.isObstacle(spot.x(), spot.y()));
                EXPECT_GT(nearestDistance(cloud, spot), 1.0);
                EXPECT_TRUE(spot.x() >= 1 && spot.x() <= 199 && spot.y() >= 1 && spot.y() <= 149);
                EXPECT_EQ(spot.z(), 0);
            }
            EXPECT_LT((map.start() - Point3(5, 75, 0)).norm(), 25);
            EXPECT_LT((map.goal() - Point3(195, 75, 0)).norm(), 25);
        }
    }

    TEST(PerlinMap, FreeSpotIsTheNearestQualifyingCandidate)
    {
        // Seeds whose start or goal lies metres away from its target.
        for (std::uint64_t seed : {3u, 6u, 11u, 19u})
        {
            const PerlinMap map(PerlinMap::small(seed));
            const PointCloud cloud = map.samplePoints();
            for (const bool isStart : {true, false})
            {
                SCOPED_TRACE("seed " + std::to_string(seed) + (isStart ? " start" : " goal"));
                const Point3 target(isStart ? 5 : 195, 75, 0);
                const Point3 found = isStart ? map.start() : map.goal();
                const double reach = (found - target).norm();
                // Brute force over the candidates closer than the answer, against the points
                // that could be within the clearance of any of them.
                std::vector<Point3> near;
                for (const Point3 &p : cloud.points)
                    if ((p - target).norm() <= reach + 1.5)
                        near.push_back(p);
                const PointCloud nearCloud{near};
                const auto steps = static_cast<int>(std::ceil(reach * 16));
                for (int j = -steps; j <= steps; ++j)
                    for (int i = -steps; i <= steps; ++i)
                    {
                        const Point3 c(target.x() + i / 16.0, target.y() + j / 16.0, 0);
                        if ((c - target).norm() >= reach - 1e-12)
                            continue;
                        if (c.x() < 1 || c.x() > 199 || c.y() < 1 || c.y() > 149 || map.isObstacle(c.x(), c.y()))
                            continue;
                        ASSERT_LE(nearestDistance(nearCloud, c), 1.0) << "closer free spot " << c.transpose();
                    }
                // A free spot is its own nearest free spot.
                EXPECT_EQ(map.freeSpotNear(found.x(), found.y(), 1.0), found);
            }
        }
    }

    TEST(PerlinMap, SmallMapStartGoalClearance)
    {
        for (std::uint64_t seed = 0; seed < 6; ++seed)
        {
            const PerlinMap map(PerlinMap::small(seed));
            const PointCloud cloud = map.samplePoints();
            EXPECT_GT(nearestDistance(cloud, map.start()), 1.0);
            EXPECT_GT(nearestDistance(cloud, map.goal()), 1.0);
            EXPECT_FALSE(map.isObstacle(map.start().x(), map.start().y()));
            EXPECT_FALSE(map.isObstacle(map.goal().x(), map.goal().y()));
        }
    }

    TEST(PerlinMap, ClearanceOptionIsHonoured)
    {
        PerlinMapOptions options = PerlinMap::small(2);
        options.clearance = 2.5;
        const PerlinMap map(options);
        const PointCloud cloud = map.samplePoints();
        EXPECT_GT(nearestDistance(cloud, map.start()), 2.5);
        EXPECT_GT(nearestDistance(cloud, map.goal()), 2.5);
    }

    TEST(PerlinMap, FreeSpaceHasNarrowNecks)
    {
        // Distance from each free cell centre of a 0.25 m grid to the nearest point (up to 3 m).
        // A neck is a ridge of that distance field: a cell whose clearance is a local maximum
        // across the channel (along one of the four grid directions) but not along all of them
        // (which would be a peak, the middle of an open area).
        const PointCloud &cloud = defaultPoints();
        const double h = 0.25;
        const int nx = 800, ny = 600;
        const double cap = 3.0;
        std::vector<float> clearance(static_cast<std::size_t>(nx) * ny, static_cast<float>(cap * cap));
        const int reach = static_cast<int>(std::ceil(cap / h));
        for (const Point3 &p : cloud.points)
        {
            const int ci = static_cast<int>(p.x() / h), cj = static_cast<int>(p.y() / h);
            for (int j = std::max(0, cj - reach); j <= std::min(ny - 1, cj + reach); ++j)
                for (int i = std::max(0, ci - reach); i <= std::min(nx - 1, ci + reach); ++i)
                {
                    const double dx = (i + 0.5) * h - p.x(), dy = (j + 0.5) * h - p.y();
                    float &c = clearance[static_cast<std::size_t>(j) * nx + i];
                    c = std::min(c, static_cast<float>(dx * dx + dy * dy));
                }
        }
        for (float &c : clearance)
            c = std::sqrt(c);
        const auto at = [&](int i, int j) {
            return clearance[static_cast<std::size_t>(j) * nx + i];
        };

        double neckLength = 0;  // metres of ridge with 1 m <= clearance <= 2 m (necks 2-4 m wide)
        double freeCells = 0;
        for (int j = 1; j < ny - 1; ++j)
            for (int i = 1; i < nx - 1; ++i)
            {
                const float c = at(i, j);
                if (defaultMap().isObstacle((i + 0.5) * h, (j + 0.5) * h))
                    continue;
                ++freeCells;
                int across = 0;
                for (const auto &[di, dj] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}, std::pair{1, -1}})
                    across += c >= at(i - di, j - dj) && c >= at(i + di, j + dj);
                if (across > 0 && across < 4 && c >= 1 && c <= 2)
                    neckLength += h;
            }
        EXPECT_NEAR(freeCells / ((nx - 2) * (ny - 2)), 0.55, 0.01);
        // 465 m of such ridge for seed 0: many 2-4 m necks, not just one.
        EXPECT_GT(neckLength, 200) << "metres of 2-4 m wide necks";
    }

    TEST(PerlinMap, BadOptionsThrowNamingTheValue)
    {
        const auto expectInvalid = [](PerlinMapOptions options, const std::string &fragment) {
            try
            {
                PerlinMap map(options);
                ADD_FAILURE() << "no exception for " << fragment;
            }
            catch (const InvalidArgument &e)
            {
                EXPECT_THAT(e.what(), HasSubstr(fragment));
                EXPECT_THAT(e.what(), HasSubstr("expected"));
            }
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        PerlinMapOptions o;
        o = {};
        o.width = 0;
        expectInvalid(o, "width = 0");
        o = {};
        o.width = -3;
        expectInvalid(o, "width = -3");
        o = {};
        o.width = nan;
        expectInvalid(o, "width = nan");
        o = {};
        o.height = inf;
        expectInvalid(o, "height = inf");
        o = {};
        o.height = -1;
        expectInvalid(o, "height = -1");
        o = {};
        o.points = 0;
        expectInvalid(o, "points = 0");
        o = {};
        o.obstacleFraction = 0;
        expectInvalid(o, "obstacleFraction = 0");
        o = {};
        o.obstacleFraction = 1;
        expectInvalid(o, "obstacleFraction = 1");
        o = {};
        o.obstacleFraction = 1.5;
        expectInvalid(o, "0 < obstacleFraction < 1");
        o = {};
        o.obstacleFraction = nan;
        expectInvalid(o, "obstacleFraction = nan");
        o = {};
        o.octaves = 0;
        expectInvalid(o, "octaves = 0");
        o = {};
        o.octaves = -2;
        expectInvalid(o, "1 <= octaves");
        o = {};
        o.firstPeriod = 0;
        expectInvalid(o, "firstPeriod = 0");
        o = {};
        o.firstPeriod = -48;
        expectInvalid(o, "firstPeriod = -48");
        o = {};
        o.lacunarity = 0;
        expectInvalid(o, "lacunarity = 0");
        o = {};
        o.persistence = nan;
        expectInvalid(o, "persistence = nan");
        o = {};
        o.clearance = -1;
        expectInvalid(o, "clearance = -1");

        const PerlinMap map(PerlinMap::small(0));
        EXPECT_THROW(map.noise(nan, 0), InvalidArgument);
        EXPECT_THROW(map.isObstacle(0, inf), InvalidArgument);
        EXPECT_THROW(map.freeSpotNear(0, 0, -1), InvalidArgument);
    }

    TEST(PerlinMap, NoFreeSpotThrows)
    {
        // A clearance larger than the map leaves no candidate.
        const PerlinMap map(PerlinMap::small(0));
        EXPECT_THROW(map.freeSpotNear(100, 75, 80), Error);
    }
}  // namespace aoctomap
