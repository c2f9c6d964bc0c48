// Seeded scenes of arches, helices, cylinders and cuboids sampled on their surfaces.

#include "aoctomap/scenes/shapes_scene.h"

#include "aoctomap/error.h"

#include "option_check.h"
#include "seeded_random.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace aoctomap
{
    namespace
    {
        using scenes_detail::SplitMix64;
        using scenes_detail::streamKey;

        constexpr double kPi = 3.14159265358979323846;
        constexpr double kTwoPi = 2 * kPi;

        // Free space between footprints and to the walls, so a robot can pass between shapes.
        constexpr double kGap = 1.0;
        constexpr double kWallMargin = 0.5;
        // Shapes stay below this fraction of the box height, leaving room to fly over them.
        constexpr double kTopFraction = 0.9;
        constexpr int kPlacementTries = 2000;
        constexpr int kMaxShapesPerKind = 1000;
        constexpr double kMaxPoints = 2e8;

        using scenes_detail::str;

        void check(bool ok, const std::string &name, const std::string &value, const std::string &expected)
        {
            scenes_detail::checkOption(ok, "ShapesSceneOptions", name, value, expected);
        }

        void validate(const ShapesSceneOptions &o)
        {
            check(std::isfinite(o.width) && o.width >= 1 && o.width <= 1e6, "width", str(o.width), "1 <= width <= 1e6 (metres)");
            check(std::isfinite(o.depth) && o.depth >= 1 && o.depth <= 1e6, "depth", str(o.depth), "1 <= depth <= 1e6 (metres)");
            check(std::isfinite(o.height) && o.height >= 2 && o.height <= 1e6, "height", str(o.height),
                  "2 <= height <= 1e6 (metres), so arches and helices fit");
            check(std::isfinite(o.spacing) && o.spacing > 0 && o.spacing <= 1, "spacing", str(o.spacing),
                  "0 < spacing <= 1 (metres)");
            const auto count = [](const std::string &name, int n) {
                check(n >= 0 && n <= kMaxShapesPerKind, name, std::to_string(n), "0 <= " + name + " <= 1000");
            };
            count("arches", o.arches);
            count("helices", o.helices);
            count("cylinders", o.cylinders);
            count("cuboids", o.cuboids);
        }

        /// Number of patches of about `spacing` along a length; at least one.
        std::size_t patches(double length, double spacing)
        {
            return static_cast<std::size_t>(std::max(1.0, std::ceil(length / spacing)));
        }

        struct Frame
        {
            Point3 base;
            double c, s;

            explicit Frame(const Shape &shape)
              : base(shape.base)
              , c(std::cos(shape.yaw))
              , s(std::sin(shape.yaw))
            {
            }

            Point3 toWorld(const Point3 &l) const
            {
                return Point3(base.x() + c * l.x() - s * l.y(), base.y() + s * l.x() + c * l.y(), base.z() + l.z());
            }

            Point3 toLocal(const Point3 &w) const
            {
                const Point3 d = w - base;
                return Point3(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
            }
        };

        // Helix centre line and its first two derivatives in the shape's frame.
        struct HelixCurve
        {
            double radius, rise, z0, tMax;

            explicit HelixCurve(const Shape &h)
              : radius(h.radius)
              , rise(h.pitch / kTwoPi)
              , z0(h.tubeRadius)
              , tMax(kTwoPi * h.turns)
            {
            }

            Point3 at(double t) const { return Point3(radius * std::cos(t), radius * std::sin(t), z0 + rise * t); }
            double distanceSquared(const Point3 &p, double t) const { return (at(t) - p).squaredNorm(); }
        };

        double helixCentreDistance(const Shape &shape, const Point3 &p)
        {
            const HelixCurve curve(shape);
            // A coarse scan finds the basin of the nearest point (basins are a turn wide), golden
            // section search then pins it down.
            const double step = kTwoPi / 96;
            const auto steps = static_cast<std::size_t>(std::ceil(curve.tMax / step));
            double bestT = 0;
            double best = curve.distanceSquared(p, 0);
            for (std::size_t i = 1; i <= steps; ++i)
            {
                const double t = std::min(curve.tMax, static_cast<double>(i) * step);
                const double d = curve.distanceSquared(p, t);
                if (d < best)
                {
                    best = d;
                    bestT = t;
                }
            }
            double lo = std::max(0.0, bestT - step);
            double hi = std::min(curve.tMax, bestT + step);
            const double ratio = 0.61803398874989484820;
            double a = hi - ratio * (hi - lo);
            double b = lo + ratio * (hi - lo);
            double fa = curve.distanceSquared(p, a);
            double fb = curve.distanceSquared(p, b);
            for (int i = 0; i < 100 && hi - lo > 1e-13; ++i)
            {
                if (fa < fb)
                {
                    hi = b;
                    b = a;
                    fb = fa;
                    a = hi - ratio * (hi - lo);
                    fa = curve.distanceSquared(p, a);
                }
                else
                {
                    lo = a;
                    a = b;
                    fa = fb;
                    b = lo + ratio * (hi - lo);
                    fb = curve.distanceSquared(p, b);
                }
            }
            best = std::min({best, fa, fb, curve.distanceSquared(p, lo), curve.distanceSquared(p, hi)});
            return std::sqrt(best);
        }

        /// Distance from p to the rectangle {p[axis] = offset, |p[u] - cu| <= hu, |p[v] - cv| <= hv}.
        double rectangleDistance(const Point3 &p, int axis, double offset, double cu, double hu, double cv, double hv)
        {
            const int u = (axis + 1) % 3;
            const int v = (axis + 2) % 3;
            const double dn = p[axis] - offset;
            const double du = std::max(0.0, std::abs(p[u] - cu) - hu);
            const double dv = std::max(0.0, std::abs(p[v] - cv) - hv);
            return std::sqrt(dn * dn + du * du + dv * dv);
        }

        /// Approximate surface area, to bound the number of points before sampling.
        double surfaceArea(const Shape &s)
        {
            switch (s.kind)
            {
            case Shape::Kind::Arch:
                return kPi * s.radius * kTwoPi * s.tubeRadius;
            case Shape::Kind::Helix:
                return kTwoPi * s.tubeRadius * kTwoPi * s.turns *
                       std::sqrt(s.radius * s.radius + (s.pitch / kTwoPi) * (s.pitch / kTwoPi));
            case Shape::Kind::Cylinder:
                return kTwoPi * s.radius * s.height + (s.hollow ? 0 : kPi * s.radius * s.radius);
            case Shape::Kind::Cuboid:
                return s.size.x() * s.size.y() + 2 * s.size.z() * (s.size.x() + s.size.y());
            }
            return 0;
        }

        /// Seeded dimensions of one shape, scaled down where the box is low.
        Shape drawShape(Shape::Kind kind, double boxHeight, SplitMix64 &rng)
        {
            const double top = kTopFraction * boxHeight;
            Shape s;
            s.kind = kind;
            switch (kind)
            {
            case Shape::Kind::Arch:
                s.tubeRadius = std::min(rng.uniform(0.25, 0.5), top / 5);
                s.radius = std::min(rng.uniform(2.0, 4.0), top - s.tubeRadius);
                s.height = s.radius + s.tubeRadius;
                s.size = Eigen::Vector3d(2 * s.height, 2 * s.tubeRadius, s.height);
                s.footprintRadius = s.radius + s.tubeRadius;
                break;
            case Shape::Kind::Helix:
            {
                s.radius = rng.uniform(1.0, 2.0);
                const double helixTop = rng.uniform(0.6, 1.0) * top;
                s.tubeRadius = std::min(rng.uniform(0.12, 0.25), helixTop / 6);
                s.pitch = rng.uniform(1.2, 2.2);
                // At least one turn; the pitch shrinks for low boxes but stays above two tube
                // diameters (helixTop >= 6 tubeRadius), so turns never touch.
                const double rise = helixTop - 2 * s.tubeRadius;
                s.pitch = std::min(s.pitch, rise);
                s.turns = rise / s.pitch;
                s.height = helixTop;
                s.size = Eigen::Vector3d(2 * (s.radius + s.tubeRadius), 2 * (s.radius + s.tubeRadius), s.height);
                s.footprintRadius = s.radius + s.tubeRadius;
                break;
            }
            case Shape::Kind::Cylinder:
                s.radius = rng.uniform(0.4, 1.8);
                s.height = rng.uniform(0.3, 1.0) * top;
                s.hollow = rng.next() % 2 == 0;
                s.size = Eigen::Vector3d(2 * s.radius, 2 * s.radius, s.height);
                s.footprintRadius = s.radius;
                break;
            case Shape::Kind::Cuboid:
            {
                const double sx = rng.uniform(1.0, 5.0);
                const double sy = rng.uniform(1.0, 5.0);
                const double sz = rng.uniform(0.15, 0.75) * boxHeight;
                s.size = Eigen::Vector3d(sx, sy, sz);
                s.height = sz;
                s.footprintRadius = 0.5 * std::sqrt(sx * sx + sy * sy);
                break;
            }
            }
            return s;
        }

        class SurfaceSampler
        {
        public:
            SurfaceSampler(std::vector<Point3> &out, double spacing, SplitMix64 &rng)
              : out_(out)
              , spacing_(spacing)
              , rng_(rng)
            {
            }

            /// One point in each of the patches of a rectangle in its own (u, v) parameters;
            /// `at` maps u in [0, lengthU) and v in [0, lengthV) to a local point.
            template <class At>
            void rectangle(double lengthU, double lengthV, const Frame &frame, At at)
            {
                const std::size_t nu = patches(lengthU, spacing_);
                const std::size_t nv = patches(lengthV, spacing_);
                for (std::size_t j = 0; j < nv; ++j)
                    for (std::size_t i = 0; i < nu; ++i)
                    {
                        const double u = (static_cast<double>(i) + rng_.uniform()) / static_cast<double>(nu) * lengthU;
                        const double v = (static_cast<double>(j) + rng_.uniform()) / static_cast<double>(nv) * lengthV;
                        out_.push_back(frame.toWorld(at(u, v)));
                    }
            }

            void arch(const Shape &s, const Frame &frame)
            {
                const double r = s.radius;
                const double a = s.tubeRadius;
                // Rows around the tube; each row's length along the arch depends on its side
                // (outer rows are longer), so each gets its own patch count.
                const std::size_t rows = patches(kTwoPi * a, spacing_);
                for (std::size_t k = 0; k < rows; ++k)
                {
                    const double rowPhi = kTwoPi * (static_cast<double>(k) + 0.5) / static_cast<double>(rows);
                    const std::size_t n = patches(kPi * (r + a * std::cos(rowPhi)), spacing_);
                    for (std::size_t l = 0; l < n; ++l)
                    {
                        const double phi = kTwoPi * (static_cast<double>(k) + rng_.uniform()) / static_cast<double>(rows);
                        const double theta = kPi * (static_cast<double>(l) + rng_.uniform()) / static_cast<double>(n);
                        const double ring = r + a * std::cos(phi);
                        out_.push_back(frame.toWorld(Point3(ring * std::cos(theta), a * std::sin(phi), ring * std::sin(theta))));
                    }
                }
            }

            void helix(const Shape &s, const Frame &frame)
            {
                const HelixCurve curve(s);
                const double a = s.tubeRadius;
                const double speed = std::sqrt(curve.radius * curve.radius + curve.rise * curve.rise);
                const std::size_t along = patches(speed * curve.tMax, spacing_);
                const std::size_t around = patches(kTwoPi * a, spacing_);
                for (std::size_t i = 0; i < along; ++i)
                    for (std::size_t k = 0; k < around; ++k)
                    {
                        const double t = (static_cast<double>(i) + rng_.uniform()) / static_cast<double>(along) * curve.tMax;
                        const double phi = kTwoPi * (static_cast<double>(k) + rng_.uniform()) / static_cast<double>(around);
                        const double ct = std::cos(t);
                        const double st = std::sin(t);
                        // Frenet frame: the normal points to the axis, the binormal is tilted by
                        // the rise.
                        const Point3 normal(-ct, -st, 0);
                        const Point3 binormal(curve.rise * st / speed, -curve.rise * ct / speed, curve.radius / speed);
                        const Point3 p = curve.at(t) + a * (std::cos(phi) * normal + std::sin(phi) * binormal);
                        out_.push_back(frame.toWorld(p));
                    }
            }

            void cylinder(const Shape &s, const Frame &frame)
            {
                const double r = s.radius;
                const double h = s.height;
                rectangle(kTwoPi * r, h, frame, [r](double u, double z) {
                    const double angle = u / r;
                    return Point3(r * std::cos(angle), r * std::sin(angle), z);
                });
                if (s.hollow)
                    return;
                // The top disc in rings of equal width, uniform in area within each ring.
                const std::size_t rings = patches(r, spacing_);
                for (std::size_t k = 0; k < rings; ++k)
                {
                    const double r0 = r * static_cast<double>(k) / static_cast<double>(rings);
                    const double r1 = r * static_cast<double>(k + 1) / static_cast<double>(rings);
                    const std::size_t n = patches(kPi * (r0 + r1), spacing_);
                    for (std::size_t l = 0; l < n; ++l)
                    {
                        const double rho = std::sqrt(r0 * r0 + rng_.uniform() * (r1 * r1 - r0 * r0));
                        const double angle = kTwoPi * (static_cast<double>(l) + rng_.uniform()) / static_cast<double>(n);
                        out_.push_back(frame.toWorld(Point3(rho * std::cos(angle), rho * std::sin(angle), h)));
                    }
                }
            }

            void cuboid(const Shape &s, const Frame &frame)
            {
                const double hx = s.size.x() / 2;
                const double hy = s.size.y() / 2;
                const double sz = s.size.z();
                rectangle(s.size.x(), s.size.y(), frame, [&](double u, double v) { return Point3(u - hx, v - hy, sz); });
                for (const double side : {-1.0, 1.0})
                {
                    rectangle(s.size.y(), sz, frame, [&](double u, double z) { return Point3(side * hx, u - hy, z); });
                    rectangle(s.size.x(), sz, frame, [&](double u, double z) { return Point3(u - hx, side * hy, z); });
                }
            }

        private:
            std::vector<Point3> &out_;
            double spacing_;
            SplitMix64 &rng_;
        };
    }  // namespace

    std::string_view shapeKindName(Shape::Kind kind)
    {
        switch (kind)
        {
        case Shape::Kind::Arch:
            return "arch";
        case Shape::Kind::Helix:
            return "helix";
        case Shape::Kind::Cylinder:
            return "cylinder";
        case Shape::Kind::Cuboid:
            return "cuboid";
        }
        return "unknown";
    }

    ShapesScene buildShapesScene(const ShapesSceneOptions &options)
    {
        validate(options);
        SplitMix64 placement(streamKey(options.seed, 3));
        SplitMix64 sampling(streamKey(options.seed, 4));

        // The largest shapes go first: they are the hardest to fit once the floor fills up.
        std::vector<Shape::Kind> kinds;
        kinds.insert(kinds.end(), static_cast<std::size_t>(options.arches), Shape::Kind::Arch);
        kinds.insert(kinds.end(), static_cast<std::size_t>(options.cuboids), Shape::Kind::Cuboid);
        kinds.insert(kinds.end(), static_cast<std::size_t>(options.cylinders), Shape::Kind::Cylinder);
        kinds.insert(kinds.end(), static_cast<std::size_t>(options.helices), Shape::Kind::Helix);

        ShapesScene scene;
        double expectedPoints = options.floor ? options.width * options.depth / (options.spacing * options.spacing) : 0;
        for (const Shape::Kind kind : kinds)
        {
            Shape shape = drawShape(kind, options.height, placement);
            shape.yaw = placement.uniform(0, kTwoPi);
            const double reach = shape.footprintRadius + kWallMargin;
            bool placed = false;
            if (2 * reach < options.width && 2 * reach < options.depth)
                for (int attempt = 0; attempt < kPlacementTries && !placed; ++attempt)
                {
                    shape.base = Point3(placement.uniform(reach, options.width - reach),
                                        placement.uniform(reach, options.depth - reach), 0);
                    placed = std::all_of(scene.shapes.begin(), scene.shapes.end(), [&](const Shape &other) {
                        return (shape.base - other.base).norm() >= shape.footprintRadius + other.footprintRadius + kGap;
                    });
                }
            if (!placed)
                throw InvalidArgument("buildShapesScene: no room for " + std::string(shapeKindName(kind)) + " #" +
                                      std::to_string(scene.shapes.size() + 1) + " (footprint radius " +
                                      str(shape.footprintRadius) + " m) in a " + str(options.width) + " x " + str(options.depth) +
                                      " m box with " + std::to_string(scene.shapes.size()) +
                                      " shapes placed: expected a larger box or fewer shapes");
            expectedPoints += surfaceArea(shape) / (options.spacing * options.spacing);
            scene.shapes.push_back(shape);
        }
        if (expectedPoints > kMaxPoints)
            throw InvalidArgument("ShapesSceneOptions::spacing = " + str(options.spacing) + " would give about " +
                                  str(expectedPoints) + " points: expected at most 2e8, use a larger spacing");

        std::vector<Point3> &points = scene.cloud.points;
        points.reserve(static_cast<std::size_t>(expectedPoints * 1.05) + 64);
        SurfaceSampler sampler(points, options.spacing, sampling);
        for (Shape &shape : scene.shapes)
        {
            shape.firstPoint = points.size();
            const Frame frame(shape);
            switch (shape.kind)
            {
            case Shape::Kind::Arch:
                sampler.arch(shape, frame);
                break;
            case Shape::Kind::Helix:
                sampler.helix(shape, frame);
                break;
            case Shape::Kind::Cylinder:
                sampler.cylinder(shape, frame);
                break;
            case Shape::Kind::Cuboid:
                sampler.cuboid(shape, frame);
                break;
            }
            shape.pointCount = points.size() - shape.firstPoint;
        }
        if (options.floor)
        {
            const std::size_t before = points.size();
            Shape plane;
            plane.yaw = 0;
            sampler.rectangle(options.width, options.depth, Frame(plane), [](double x, double y) { return Point3(x, y, 0); });
            scene.floorPoints = points.size() - before;
        }
        return scene;
    }

    PointCloud generateShapesScene(const ShapesSceneOptions &options)
    {
        return buildShapesScene(options).cloud;
    }

    double surfaceDistance(const Shape &shape, const Point3 &p)
    {
        const Point3 l = Frame(shape).toLocal(p);
        switch (shape.kind)
        {
        case Shape::Kind::Arch:
        {
            const Point3 left(-shape.radius, 0, 0);
            const Point3 right(shape.radius, 0, 0);
            const double centre = l.z() >= 0 ? std::hypot(std::hypot(l.x(), l.z()) - shape.radius, l.y())
                                             : std::min((l - left).norm(), (l - right).norm());
            return std::abs(centre - shape.tubeRadius);
        }
        case Shape::Kind::Helix:
            return std::abs(helixCentreDistance(shape, l) - shape.tubeRadius);
        case Shape::Kind::Cylinder:
        {
            const double rho = std::hypot(l.x(), l.y());
            const double dz = l.z() - std::clamp(l.z(), 0.0, shape.height);
            double d = std::hypot(rho - shape.radius, dz);
            if (!shape.hollow)
                d = std::min(d, std::hypot(std::max(0.0, rho - shape.radius), l.z() - shape.height));
            return d;
        }
        case Shape::Kind::Cuboid:
        {
            const double hx = shape.size.x() / 2;
            const double hy = shape.size.y() / 2;
            const double hz = shape.size.z() / 2;
            // Top (normal z), then the sides x = +-hx (axes y, z) and y = +-hy (axes z, x).
            double d = rectangleDistance(l, 2, shape.size.z(), 0, hx, 0, hy);
            for (const double side : {-1.0, 1.0})
            {
                d = std::min(d, rectangleDistance(l, 0, side * hx, 0, hy, hz, hz));
                d = std::min(d, rectangleDistance(l, 1, side * hy, hz, hz, 0, hx));
            }
            return d;
        }
        }
        return 0;
    }
}  // namespace aoctomap
