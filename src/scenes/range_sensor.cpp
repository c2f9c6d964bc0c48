#include "aoctomap/scenes/range_sensor.h"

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
        constexpr double kDegree = std::numbers::pi / 180;

        /// Gaussian with unit variance from two stateless draws (Box-Muller): the same
        /// (key, index) gives the same value in any order.
        double gaussianAt(std::uint64_t key, std::uint64_t index)
        {
            const double u = 1 - scenes_detail::unitDouble(scenes_detail::hashAt(key, 2 * index));  // (0, 1]
            const double v = scenes_detail::unitDouble(scenes_detail::hashAt(key, 2 * index + 1));
            return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
        }
    }  // namespace

    BeamPattern planarBeams(int beams, double fieldOfViewDeg)
    {
        if (beams < 1)
            throw InvalidArgument("planar scanner: " + std::to_string(beams) + " beams, expected 1 or more");
        if (!(fieldOfViewDeg > 0 && fieldOfViewDeg <= 360))
            throw InvalidArgument("planar scanner: field of view " + std::to_string(fieldOfViewDeg) +
                                  " degrees, expected (0, 360]");
        BeamPattern pattern;
        const bool full = fieldOfViewDeg == 360;
        const double step = beams == 1 ? 0 : fieldOfViewDeg / (full ? beams : beams - 1);
        for (int i = 0; i < beams; ++i)
        {
            const double angle = (beams == 1 ? 0 : -fieldOfViewDeg / 2 + i * step) * kDegree;
            pattern.directions.emplace_back(std::cos(angle), std::sin(angle), 0);
        }
        return pattern;
    }

    BeamPattern ringBeams(const std::vector<double> &elevationsDeg, int azimuthSteps)
    {
        if (elevationsDeg.empty())
            throw InvalidArgument("ring scanner: no ring elevation given");
        if (azimuthSteps < 1)
            throw InvalidArgument("ring scanner: " + std::to_string(azimuthSteps) + " azimuth steps, expected 1 or more");
        BeamPattern pattern;
        for (const double elevation : elevationsDeg)
        {
            if (!(elevation >= -90 && elevation <= 90))
                throw InvalidArgument("ring scanner: elevation " + std::to_string(elevation) + " degrees, expected [-90, 90]");
            const double e = elevation * kDegree;
            for (int i = 0; i < azimuthSteps; ++i)
            {
                const double a = 2 * std::numbers::pi * i / azimuthSteps;
                pattern.directions.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
            }
        }
        return pattern;
    }

    std::vector<double> hdl32Elevations()
    {
        std::vector<double> elevations;
        for (int ring = 0; ring < 32; ++ring)
            elevations.push_back(-30.67 + ring * (41.34 / 31));
        return elevations;
    }

    template <int D>
    RangeSensor<D>::RangeSensor(BeamPattern pattern, const RangeSensorOptions &options)
      : pattern_(std::move(pattern))
      , options_(options)
    {
        if (pattern_.directions.empty())
            throw InvalidArgument("range sensor: the beam pattern has no beam");
        for (std::size_t i = 0; i < pattern_.directions.size(); ++i)
        {
            const Eigen::Vector3d &d = pattern_.directions[i];
            if (!d.allFinite() || std::abs(d.norm() - 1) > 1e-9 || (D == 2 && d.z() != 0))
                throw InvalidArgument("range sensor: beam " + std::to_string(i) + " is not a unit direction" +
                                      (D == 2 ? " in the xy-plane" : ""));
        }
        if (!(options.maxRange > 0) || !std::isfinite(options.maxRange))
            throw InvalidArgument("range sensor: max range " + std::to_string(options.maxRange) + " must be finite and > 0");
        if (!(options.hitRadius > 0) || !std::isfinite(options.hitRadius))
            throw InvalidArgument("range sensor: hit radius " + std::to_string(options.hitRadius) + " must be finite and > 0");
        if (!(options.minRange >= 0 && options.minRange < options.maxRange))
            throw InvalidArgument("range sensor: min range " + std::to_string(options.minRange) + " must be in [0, max range)");
        if (!(options.noiseSigma >= 0) || !std::isfinite(options.noiseSigma))
            throw InvalidArgument("range sensor: noise sigma " + std::to_string(options.noiseSigma) + " must be finite and >= 0");
    }

    template <int D>
    double RangeSensor<D>::firstHit(const AdaptiveTree<D> &world, const Eigen::Matrix<double, D, 1> &origin,
                                    const Eigen::Matrix<double, D, 1> &direction) const
    {
        const double r = options_.hitRadius, maxRange = options_.maxRange;
        const double piece = std::max(2.0, 20 * r);
        double best = std::numeric_limits<double>::infinity();
        for (double begin = 0; begin < maxRange; begin += piece)
        {
            const double end = std::min(begin + piece, maxRange);
            for (const std::size_t slot : world.pointsNearSegment(origin + begin * direction, origin + end * direction, r))
                best = std::min(best, std::max((world.point(slot) - origin).dot(direction), 0.0));
            // A point of the next piece projects no nearer than end - r: once the best hit lies
            // before that, no later piece can beat it.
            if (best <= end - r)
                break;
        }
        return best <= maxRange ? best : -1;
    }

    template <int D>
    PointCloud RangeSensor<D>::scan(const AdaptiveTree<D> &world, const Eigen::Vector3d &origin,
                                    const Eigen::Quaterniond &orientation, std::uint64_t frame, PointCloud *misses) const
    {
        return scan(world, {}, 0, origin, orientation, frame, misses);
    }

    template <int D>
    PointCloud RangeSensor<D>::scan(const AdaptiveTree<D> &world, const std::vector<MovingObstacle> &obstacles, double t,
                                    const Eigen::Vector3d &origin, const Eigen::Quaterniond &orientation, std::uint64_t frame,
                                    PointCloud *misses) const
    {
        if (!std::isfinite(t))
            throw InvalidArgument("range sensor: the time must be finite");
        if (!origin.allFinite() || !orientation.coeffs().allFinite() || !(orientation.norm() > 0))
            throw InvalidArgument("range sensor: the pose must be finite, with a non-zero quaternion");
        Eigen::Matrix3d rotation = orientation.normalized().toRotationMatrix();
        if constexpr (D == 2)
        {
            // Only the heading turns a planar scanner (that of its x axis): beams stay in the plane.
            const double heading = std::atan2(rotation(1, 0), rotation(0, 0));
            rotation = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
        const Eigen::Matrix<double, D, 1> from = origin.head<D>();
        const std::uint64_t noiseKey = scenes_detail::streamKey(options_.seed, frame);
        PointCloud hits;
        hits.points.reserve(pattern_.directions.size());
        if (misses)
            misses->points.clear();
        for (std::size_t beam = 0; beam < pattern_.directions.size(); ++beam)
        {
            const Eigen::Vector3d d = rotation * pattern_.directions[beam];
            const Eigen::Matrix<double, D, 1> direction = d.head<D>();
            double range = firstHit(world, from, direction);
            // d is the beam in 3D; a planar beam has no z (turned about z only).
            for (const MovingObstacle &obstacle : obstacles)
            {
                const double hit = obstacle.rayHit(origin, d, t, D);
                if (hit >= 0 && hit <= options_.maxRange && (range < 0 || hit < range))
                    range = hit;
            }
            const auto alongBeam = [&](double distance) {
                Point3 p = origin;
                p.head<D>() += distance * direction;
                return p;
            };
            if (range < 0)
            {
                if (misses)
                    misses->points.push_back(alongBeam(options_.maxRange));
                continue;
            }
            if (options_.noiseSigma > 0)
                range = std::clamp(range + options_.noiseSigma * gaussianAt(noiseKey, beam), 0.0, options_.maxRange);
            if (range < options_.minRange)
                continue;
            hits.points.push_back(alongBeam(range));
        }
        return hits;
    }

    template class RangeSensor<2>;
    template class RangeSensor<3>;
}  // namespace aoctomap
