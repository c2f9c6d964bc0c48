// Shapes scenes: determinism, bounds, every point on its shape's analytic surface, density,
// placement without overlap, the distance function itself, and option validation.

#include "aoctomap/error.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>

namespace aoctomap
{
    namespace
    {
        using ::testing::HasSubstr;
        constexpr double kPi = 3.14159265358979323846;

        bool identical(const PointCloud &a, const PointCloud &b)
        {
            return a.size() == b.size() && std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(Point3)) == 0;
        }

        const ShapesScene &defaultScene()
        {
            static const ShapesScene scene = buildShapesScene(ShapesSceneOptions{});
            return scene;
        }

        // World point of a local one, for the distance-function tests.
        Point3 world(const Shape &s, const Point3 &l)
        {
            const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
            return s.base + Point3(c * l.x() - sn * l.y(), sn * l.x() + c * l.y(), l.z());
        }

        double exactArea(const Shape &s)
        {
            switch (s.kind)
            {
            case Shape::Kind::Arch:
                return kPi * s.radius * 2 * kPi * s.tubeRadius;  // Pappus: half the torus
            case Shape::Kind::Helix:
            {
                const double rise = s.pitch / (2 * kPi);
                return 2 * kPi * s.tubeRadius * 2 * kPi * s.turns * std::sqrt(s.radius * s.radius + rise * rise);
            }
            case Shape::Kind::Cylinder:
                return 2 * kPi * s.radius * s.height + (s.hollow ? 0 : kPi * s.radius * s.radius);
            case Shape::Kind::Cuboid:
                return s.size.x() * s.size.y() + 2 * s.size.z() * (s.size.x() + s.size.y());
            }
            return 0;
        }
    }  // namespace

    TEST(ShapesScene, SameSeedGivesTheSameCloudBitForBit)
    {
        const ShapesScene again = buildShapesScene(ShapesSceneOptions{});
        EXPECT_TRUE(identical(defaultScene().cloud, again.cloud));
        ASSERT_EQ(defaultScene().shapes.size(), again.shapes.size());
        for (std::size_t i = 0; i < again.shapes.size(); ++i)
        {
            EXPECT_EQ(defaultScene().shapes[i].base, again.shapes[i].base);
            EXPECT_EQ(defaultScene().shapes[i].yaw, again.shapes[i].yaw);
        }
        EXPECT_TRUE(identical(generateShapesScene(ShapesSceneOptions{}), again.cloud));
    }

    TEST(ShapesScene, DifferentSeedsDiffer)
    {
        ShapesSceneOptions options;
        options.seed = 1;
        const ShapesScene other = buildShapesScene(options);
        EXPECT_FALSE(identical(defaultScene().cloud, other.cloud));
        EXPECT_NE(defaultScene().shapes.front().base, other.shapes.front().base);
    }

    TEST(ShapesScene, ShapesMatchTheRequestedCounts)
    {
        std::map<Shape::Kind, int> counts;
        for (const Shape &s : defaultScene().shapes)
            ++counts[s.kind];
        EXPECT_EQ(counts[Shape::Kind::Arch], 3);
        EXPECT_EQ(counts[Shape::Kind::Helix], 3);
        EXPECT_EQ(counts[Shape::Kind::Cylinder], 4);
        EXPECT_EQ(counts[Shape::Kind::Cuboid], 5);
        EXPECT_EQ(shapeKindName(Shape::Kind::Helix), "helix");
    }

    TEST(ShapesScene, PointCountIsInTheExpectedRange)
    {
        for (std::uint64_t seed = 0; seed < 4; ++seed)
        {
            ShapesSceneOptions options;
            options.seed = seed;
            const PointCloud cloud = seed == 0 ? defaultScene().cloud : generateShapesScene(options);
            EXPECT_GE(cloud.size(), 150'000u) << "seed " << seed;
            EXPECT_LE(cloud.size(), 400'000u) << "seed " << seed;
        }
    }

    TEST(ShapesScene, AllPointsAreInsideTheBox)
    {
        for (const Point3 &p : defaultScene().cloud.points)
            ASSERT_TRUE(p.x() >= 0 && p.x() <= 40 && p.y() >= 0 && p.y() <= 40 && p.z() >= 0 && p.z() <= 10) << p.transpose();
    }

    TEST(ShapesScene, EveryPointLiesOnItsShapesSurface)
    {
        for (std::uint64_t seed : {0u, 7u})
        {
            ShapesSceneOptions options;
            options.seed = seed;
            const ShapesScene scene = seed == 0 ? defaultScene() : buildShapesScene(options);
            std::size_t covered = 0;
            for (const Shape &s : scene.shapes)
            {
                ASSERT_EQ(s.firstPoint, covered) << "ranges are consecutive";
                ASSERT_GT(s.pointCount, 0u);
                covered += s.pointCount;
                double worst = 0;
                for (std::size_t i = s.firstPoint; i < s.firstPoint + s.pointCount; ++i)
                    worst = std::max(worst, surfaceDistance(s, scene.cloud.points[i]));
                // Exactly on the surface up to rounding (well below the required spacing).
                EXPECT_LT(worst, 1e-6) << shapeKindName(s.kind) << " seed " << seed;
                EXPECT_LT(worst, options.spacing);
            }
            EXPECT_EQ(covered, scene.cloud.size());
        }
    }

    TEST(ShapesScene, DensityMatchesTheSpacing)
    {
        for (const Shape &s : defaultScene().shapes)
        {
            const double expected = exactArea(s) / (0.05 * 0.05);
            EXPECT_GT(static_cast<double>(s.pointCount), 0.95 * expected) << shapeKindName(s.kind);
            EXPECT_LT(static_cast<double>(s.pointCount), 1.25 * expected) << shapeKindName(s.kind);
        }
        // No holes in a surface: every point of a cuboid has a neighbour within 2 spacings.
        for (const Shape &s : defaultScene().shapes)
        {
            if (s.kind != Shape::Kind::Cuboid)
                continue;
            const auto begin = defaultScene().cloud.points.begin() + static_cast<std::ptrdiff_t>(s.firstPoint);
            for (std::size_t i = 0; i < s.pointCount; i += 997)
            {
                const Point3 &p = begin[static_cast<std::ptrdiff_t>(i)];
                double best = std::numeric_limits<double>::infinity();
                for (std::size_t j = 0; j < s.pointCount; ++j)
                    if (j != i)
                        best = std::min(best, (begin[static_cast<std::ptrdiff_t>(j)] - p).norm());
                EXPECT_LT(best, 2 * 0.05);
            }
            break;
        }
    }

    TEST(ShapesScene, FootprintsDoNotOverlap)
    {
        const auto &shapes = defaultScene().shapes;
        for (std::size_t i = 0; i < shapes.size(); ++i)
        {
            EXPECT_GE(shapes[i].base.x() - shapes[i].footprintRadius, 0);
            EXPECT_LE(shapes[i].base.x() + shapes[i].footprintRadius, 40);
            EXPECT_GE(shapes[i].base.y() - shapes[i].footprintRadius, 0);
            EXPECT_LE(shapes[i].base.y() + shapes[i].footprintRadius, 40);
            EXPECT_LE(shapes[i].height, 10);
            for (std::size_t j = i + 1; j < shapes.size(); ++j)
                EXPECT_GE((shapes[i].base - shapes[j].base).norm(),
                          shapes[i].footprintRadius + shapes[j].footprintRadius + 1.0 - 1e-9);
        }
        // And the points respect the footprints.
        for (const Shape &s : shapes)
            for (std::size_t i = s.firstPoint; i < s.firstPoint + s.pointCount; i += 13)
            {
                const Point3 d = defaultScene().cloud.points[i] - s.base;
                ASSERT_LE(std::hypot(d.x(), d.y()), s.footprintRadius + 1e-9);
                ASSERT_LE(d.z(), s.height + 1e-9);
            }
    }

    TEST(ShapesScene, SurfaceDistanceOfKnownPoints)
    {
        Shape arch;
        arch.kind = Shape::Kind::Arch;
        arch.base = Point3(10, 10, 0);
        arch.yaw = 0.7;
        arch.radius = 3;
        arch.tubeRadius = 0.4;
        EXPECT_NEAR(surfaceDistance(arch, world(arch, Point3(0, 0, 0))), 2.6, 1e-12);
        EXPECT_NEAR(surfaceDistance(arch, world(arch, Point3(0, 0, 3.4))), 0, 1e-12);
        EXPECT_NEAR(surfaceDistance(arch, world(arch, Point3(0, 0, 4))), 0.6, 1e-12);
        EXPECT_NEAR(surfaceDistance(arch, world(arch, Point3(3, 1, 0))), 0.6, 1e-12);

        Shape helix;
        helix.kind = Shape::Kind::Helix;
        helix.base = Point3(5, 5, 0);
        helix.yaw = 1.1;
        helix.radius = 1.5;
        helix.tubeRadius = 0.2;
        helix.pitch = 1.6;
        helix.turns = 3;
        // On the axis, level with the centre line at t = pi: the nearest centre-line point is
        // the coil radius away.
        EXPECT_NEAR(surfaceDistance(helix, world(helix, Point3(0, 0, 0.2 + 0.8))), 1.3, 1e-9);
        // Outside the coil at t = 2 pi, 0.5 m out from the tube's centre.
        EXPECT_NEAR(surfaceDistance(helix, world(helix, Point3(2.0, 0, 0.2 + 1.6))), 0.3, 1e-9);

        Shape pipe;
        pipe.kind = Shape::Kind::Cylinder;
        pipe.base = Point3(1, 2, 0);
        pipe.radius = 1;
        pipe.height = 4;
        pipe.hollow = true;
        EXPECT_NEAR(surfaceDistance(pipe, Point3(1, 2, 2)), 1, 1e-12);
        EXPECT_NEAR(surfaceDistance(pipe, Point3(1, 2, 5)), std::sqrt(2.0), 1e-12);
        pipe.hollow = false;
        EXPECT_NEAR(surfaceDistance(pipe, Point3(1, 2, 3.5)), 0.5, 1e-12);
        EXPECT_NEAR(surfaceDistance(pipe, Point3(1, 2, 5)), 1, 1e-12);

        Shape box;
        box.kind = Shape::Kind::Cuboid;
        box.base = Point3(20, 20, 0);
        box.yaw = 0.3;
        box.size = Eigen::Vector3d(4, 2, 3);
        EXPECT_NEAR(surfaceDistance(box, world(box, Point3(0, 0, 1.5))), 1, 1e-12);
        EXPECT_NEAR(surfaceDistance(box, world(box, Point3(0, 0, 4))), 1, 1e-12);
        EXPECT_NEAR(surfaceDistance(box, world(box, Point3(3, 0, 1))), 1, 1e-12);
        EXPECT_NEAR(surfaceDistance(box, world(box, Point3(3, 2, 4))), std::sqrt(3.0), 1e-12);
    }

    TEST(ShapesScene, FloorIsSampledWhenAsked)
    {
        ShapesSceneOptions options;
        options.spacing = 0.2;
        options.floor = true;
        const ShapesScene scene = buildShapesScene(options);
        const double expected = 40 * 40 / (0.2 * 0.2);
        EXPECT_NEAR(static_cast<double>(scene.floorPoints), expected, expected * 0.01);
        for (std::size_t i = scene.cloud.size() - scene.floorPoints; i < scene.cloud.size(); ++i)
        {
            const Point3 &p = scene.cloud.points[i];
            ASSERT_TRUE(p.z() == 0 && p.x() >= 0 && p.x() <= 40 && p.y() >= 0 && p.y() <= 40);
        }
        EXPECT_EQ(scene.shapes.back().firstPoint + scene.shapes.back().pointCount, scene.cloud.size() - scene.floorPoints);
    }

    TEST(ShapesScene, LowBoxesScaleTheShapesDown)
    {
        ShapesSceneOptions options;
        options.height = 2;
        options.spacing = 0.1;
        const ShapesScene scene = buildShapesScene(options);
        for (const Shape &s : scene.shapes)
        {
            EXPECT_LE(s.height, 2 * 0.9 + 1e-12) << shapeKindName(s.kind);
            for (std::size_t i = s.firstPoint; i < s.firstPoint + s.pointCount; ++i)
            {
                ASSERT_LE(scene.cloud.points[i].z(), 2);
                ASSERT_GE(scene.cloud.points[i].z(), 0);
                ASSERT_LT(surfaceDistance(s, scene.cloud.points[i]), 1e-6);
            }
        }
    }

    TEST(ShapesScene, BadOptionsThrowNamingTheValue)
    {
        const auto expectInvalid = [](ShapesSceneOptions options, const std::string &fragment) {
            try
            {
                buildShapesScene(options);
                ADD_FAILURE() << "no exception for " << fragment;
            }
            catch (const InvalidArgument &e)
            {
                EXPECT_THAT(e.what(), HasSubstr(fragment));
                EXPECT_THAT(e.what(), HasSubstr("expected"));
            }
        };
        ShapesSceneOptions o;
        o = {};
        o.width = 0;
        expectInvalid(o, "width = 0");
        o = {};
        o.depth = std::numeric_limits<double>::quiet_NaN();
        expectInvalid(o, "depth = nan");
        o = {};
        o.height = 1;
        expectInvalid(o, "height = 1");
        o = {};
        o.spacing = 0;
        expectInvalid(o, "spacing = 0");
        o = {};
        o.spacing = -0.1;
        expectInvalid(o, "spacing = -0.1");
        o = {};
        o.arches = -1;
        expectInvalid(o, "arches = -1");
        o = {};
        o.cuboids = 5000;
        expectInvalid(o, "cuboids = 5000");
        o = {};
        o.spacing = 0.001;
        expectInvalid(o, "spacing = 0.001");
        o = {};
        o.width = 6;
        o.depth = 6;
        expectInvalid(o, "no room");
    }

    TEST(ShapesScene, NoShapesGiveAnEmptyCloud)
    {
        ShapesSceneOptions options;
        options.arches = options.helices = options.cylinders = options.cuboids = 0;
        EXPECT_TRUE(generateShapesScene(options).empty());
    }
}  // namespace aoctomap
