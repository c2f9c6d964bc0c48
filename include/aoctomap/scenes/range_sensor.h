#pragma once
// RangeSensor<D>: a simulated 2D or 3D LiDAR that scans a world given as points (a scene's dense
// surface samples, or a real scan) held in an AdaptiveTree.
//
// - A beam is a ray from the sensor's origin along one direction of its BeamPattern, turned by
//   the sensor's orientation. It hits the first world point within hitRadius of the ray (the
//   surface samples stand for the surface: a radius of about half their spacing closes it), at
//   the range of that point's projection on the ray; a beam with no hit within maxRange returns
//   nothing. The hit reported is on the ray: origin + range * direction.
// - Range noise (optional) is Gaussian with sigma noiseSigma along the beam, drawn from the seed,
//   the frame number and the beam index alone: the same inputs give the same scan, in any order
//   and on any thread. Ranges stay in [0, maxRange].
// - 2D sensors read x and y of the pose and turn directions about z; 3D sensors use the full pose.
// - A beam walks its ray in pieces of a few metres and stops at the first piece with a hit, so a
//   scan costs about what the ranges it measures cost, not maxRange for every beam.

#include "aoctomap/point_cloud.h"
#include "aoctomap/scenes/moving_obstacles.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace aoctomap
{
    /// Unit beam directions in the sensor's frame (x forward, z up).
    struct BeamPattern
    {
        std::vector<Eigen::Vector3d> directions;
    };

    /// A planar scanner: `beams` directions evenly over `fieldOfViewDeg` (centred on x, in the
    /// xy-plane), both ends included when the field is under 360 degrees. E.g. 720 beams over 270
    /// degrees. Throws InvalidArgument for beams < 1 or a field outside (0, 360].
    BeamPattern planarBeams(int beams, double fieldOfViewDeg);

    /// A spinning multi-ring scanner: for each elevation (degrees above the xy-plane), `azimuthSteps`
    /// directions evenly around z. Throws InvalidArgument for no ring, azimuthSteps < 1 or an
    /// elevation outside [-90, 90].
    BeamPattern ringBeams(const std::vector<double> &elevationsDeg, int azimuthSteps);

    /// The 32 ring elevations of a Velodyne HDL-32E as published: -30.67 to +10.67 degrees, evenly
    /// spaced (about 1.33 degrees apart).
    std::vector<double> hdl32Elevations();

    struct RangeSensorOptions
    {
        double maxRange = 30;
        /// How close to a beam a world point must lie to stop it, > 0.
        double hitRadius = 0.05;
        /// Standard deviation of the range noise in metres, >= 0 (0: exact ranges).
        double noiseSigma = 0;
        std::uint64_t seed = 1;
        /// Ranges below this return nothing (m, in [0, maxRange)): the blind zone of a real
        /// scanner, and a beam that starts inside an obstacle gives no hit at the sensor itself.
        double minRange = 0.1;
    };

    template <int D>
    class RangeSensor
    {
    public:
        /// Throws InvalidArgument for an empty pattern, a direction that is not unit length (or,
        /// in 2D, has a z component), or options out of range.
        RangeSensor(BeamPattern pattern, const RangeSensorOptions &options = {});

        /// The hits of one scan in the world frame, in beam order. `frame` numbers the scan for
        /// the noise. With `misses`, it is set to the beams that returned nothing within maxRange,
        /// as the point at maxRange along each, in beam order (what a scan update clears along;
        /// a beam cut short by minRange is not one). Throws InvalidArgument for a non-finite pose.
        PointCloud scan(const AdaptiveTree<D> &world, const Eigen::Vector3d &origin, const Eigen::Quaterniond &orientation,
                        std::uint64_t frame = 0, PointCloud *misses = nullptr) const;
        /// The same among moving obstacles at time t (seconds): a beam returns the nearer of the
        /// world's hit and the obstacles' surfaces (cast exactly).
        PointCloud scan(const AdaptiveTree<D> &world, const std::vector<MovingObstacle> &obstacles, double t,
                        const Eigen::Vector3d &origin, const Eigen::Quaterniond &orientation, std::uint64_t frame = 0,
                        PointCloud *misses = nullptr) const;

        /// The range of one beam in world coordinates (direction of unit length), without noise;
        /// negative when nothing lies within maxRange.
        double firstHit(const AdaptiveTree<D> &world, const Eigen::Matrix<double, D, 1> &origin,
                        const Eigen::Matrix<double, D, 1> &direction) const;

        const BeamPattern &pattern() const { return pattern_; }
        const RangeSensorOptions &options() const { return options_; }

    private:
        BeamPattern pattern_;
        RangeSensorOptions options_;
    };

    extern template class RangeSensor<2>;
    extern template class RangeSensor<3>;
}  // namespace aoctomap
