#include "aoctomap/scenes/moving_obstacles.h"

#include "aoctomap/error.h"

#include "seeded_random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace aoctomap
{
    namespace
    {
        /// The entry of the ray o + s d (s >= 0) into the slab [lo, hi] of one axis, as an
        /// interval of s narrowed into [enter, leave]; false when it misses.
        bool clipSlab(double o, double d, double lo, double hi, double &enter, double &leave)
        {
            if (d == 0)
                return o >= lo && o <= hi;
            double s0 = (lo - o) / d, s1 = (hi - o) / d;
            if (s0 > s1)
                std::swap(s0, s1);
            enter = std::max(enter, s0);
            leave = std::min(leave, s1);
            return enter <= leave;
        }
    }  // namespace

    Point3 MovingObstacle::centreAt(double t) const
    {
        if (track == Track::Circle)
        {
            const double angle = phase + (radius > 0 ? speed * t / radius : 0);
            return from + radius * Point3(std::cos(angle), std::sin(angle), 0);
        }
        const double length = (to - from).norm();
        if (length == 0)
            return from;
        // Back and forth: the position along the track folds every 2 lengths.
        const double s = std::fmod(phase + speed * t, 2 * length);
        const double along = s <= length ? s : 2 * length - s;
        return from + (along / length) * (to - from);
    }

    double MovingObstacle::distance(const Point3 &p, double t, int dims) const
    {
        const Point3 c = centreAt(t);
        const Point3 v = p - c;
        if (shape == Shape::Box)
        {
            Point3 excess = (v.cwiseAbs() - halfSize).cwiseMax(0.0);
            if (dims == 2)
                excess.z() = 0;
            return excess.norm();
        }
        const double radial = std::max(std::hypot(v.x(), v.y()) - halfSize.x(), 0.0);
        const double vertical = dims == 2 ? 0.0 : std::max(std::abs(v.z()) - halfSize.z(), 0.0);
        return std::hypot(radial, vertical);
    }

    double MovingObstacle::rayHit(const Point3 &o, const Point3 &d, double t, int dims) const
    {
        const Point3 c = centreAt(t);
        double enter = 0, leave = std::numeric_limits<double>::infinity();
        if (shape == Shape::Box)
        {
            for (int a = 0; a < dims; ++a)
                if (!clipSlab(o[a], d[a], c[a] - halfSize[a], c[a] + halfSize[a], enter, leave))
                    return -1;
            return enter;
        }
        // The vertical cylinder: the disc in xy (a quadratic in s), then the slab in z.
        const double ox = o.x() - c.x(), oy = o.y() - c.y(), R = halfSize.x();
        const double a = d.x() * d.x() + d.y() * d.y(), b = ox * d.x() + oy * d.y(), k = ox * ox + oy * oy - R * R;
        if (a == 0)
        {
            if (k > 0)
                return -1;
        }
        else
        {
            const double disc = b * b - a * k;
            if (disc < 0)
                return -1;
            const double root = std::sqrt(disc);
            enter = std::max(enter, (-b - root) / a);
            leave = std::min(leave, (-b + root) / a);
            if (enter > leave)
                return -1;
        }
        if (dims == 3 && !clipSlab(o.z(), d.z(), c.z() - halfSize.z(), c.z() + halfSize.z(), enter, leave))
            return -1;
        return enter;
    }

    std::vector<MovingObstacle> randomObstacles(const Box3 &area, const MovingObstacleOptions &options)
    {
        if (options.count < 0)
            throw InvalidArgument("moving obstacles: count " + std::to_string(options.count) + " must be >= 0");
        if (!(options.minSpeed > 0 && options.minSpeed <= options.maxSpeed && std::isfinite(options.maxSpeed)))
            throw InvalidArgument("moving obstacles: speeds must satisfy 0 < minSpeed <= maxSpeed (finite)");
        if (!(options.minSize > 0 && options.minSize <= options.maxSize && std::isfinite(options.maxSize)))
            throw InvalidArgument("moving obstacles: sizes must satisfy 0 < minSize <= maxSize (finite)");
        if (area.empty() || !area.min.allFinite() || !area.max.allFinite())
            throw InvalidArgument("moving obstacles: the area must be a finite, non-empty box");
        const Point3 size = area.max - area.min;
        const double margin = options.maxSize;
        if (size.x() < 4 * margin + 2 || size.y() < 4 * margin + 2)
            throw InvalidArgument("moving obstacles: the area is too small for a track (under " + std::to_string(4 * margin + 2) +
                                  " m across)");
        scenes_detail::SplitMix64 random(scenes_detail::streamKey(options.seed, 0x6d6f7665));
        const auto inside = [&](double z) {
            return Point3(random.uniform(area.min.x() + margin, area.max.x() - margin),
                          random.uniform(area.min.y() + margin, area.max.y() - margin), z);
        };
        std::vector<MovingObstacle> obstacles;
        for (int i = 0; i < options.count; ++i)
        {
            MovingObstacle o;
            o.shape = random.uniform() < 0.5 ? MovingObstacle::Shape::Cylinder : MovingObstacle::Shape::Box;
            const double half = random.uniform(options.minSize, options.maxSize);
            o.halfSize = Point3(
                half, o.shape == MovingObstacle::Shape::Box ? random.uniform(options.minSize, options.maxSize) : half, 0.8);
            o.speed = random.uniform(options.minSpeed, options.maxSpeed);
            const double z = area.min.z() + 0.8;
            if (i % 2 == 0)
            {
                o.track = MovingObstacle::Track::Straight;
                o.from = inside(z);
                do
                    o.to = inside(z);
                while ((o.to - o.from).norm() < 2);
                o.phase = random.uniform(0, 2 * (o.to - o.from).norm());
            }
            else
            {
                o.track = MovingObstacle::Track::Circle;
                const double most = std::min(size.x(), size.y()) / 2 - margin;
                o.radius = random.uniform(1.0, std::max(1.0, std::min(most, 6.0)));
                o.from = Point3(random.uniform(area.min.x() + margin + o.radius, area.max.x() - margin - o.radius),
                                random.uniform(area.min.y() + margin + o.radius, area.max.y() - margin - o.radius), z);
                o.phase = random.uniform(0, 2 * std::numbers::pi);
            }
            obstacles.push_back(o);
        }
        return obstacles;
    }
}  // namespace aoctomap
