#pragma once
// Moving obstacles for the simulated sensors: vertical cylinders and axis-aligned boxes (discs and
// rectangles in 2D) that travel on seeded tracks, straight back and forth between two ends or
// around a circle, at constant speed. Their geometry is exact: RangeSensor ray-casts them
// analytically, and distance() gives the true clearance of a robot to them.
//
// A 2D obstacle reads x and y (a cylinder is a disc, a box a rectangle). Tracks ignore the static
// world: an obstacle may pass through a wall, as a simulator lets it.

#include "aoctomap/point_cloud.h"

#include <cstdint>
#include <vector>

namespace aoctomap
{
    struct MovingObstacle
    {
        enum class Shape
        {
            Box,
            Cylinder
        };
        enum class Track
        {
            Straight,  ///< back and forth between `from` and `to`
            Circle     ///< around `from` (the centre) with radius `radius`
        };
        Shape shape = Shape::Cylinder;
        /// Box: half extents. Cylinder: x is the radius, z the half height.
        Point3 halfSize = Point3(0.3, 0.3, 0.8);
        Track track = Track::Straight;
        Point3 from = Point3::Zero(), to = Point3::Zero();
        double radius = 0;  ///< of a circular track
        double speed = 1;   ///< m/s along the track
        double phase = 0;   ///< straight: metres along the track at t = 0; circle: the start angle

        /// The centre at time t (seconds).
        Point3 centreAt(double t) const;
        /// Distance from p to the solid at time t (0 inside); `dims` 2 measures in the xy-plane.
        double distance(const Point3 &p, double t, int dims) const;
        /// Range along the unit direction d from o to the surface at time t (0 when o is inside),
        /// or -1 when the ray misses; `dims` 2 casts in the xy-plane.
        double rayHit(const Point3 &o, const Point3 &d, double t, int dims) const;
    };

    struct MovingObstacleOptions
    {
        int count = 5;
        double minSpeed = 0.5, maxSpeed = 1.5;
        /// Radius (or half width) range, m; heights are 1.6 m (half height 0.8).
        double minSize = 0.25, maxSize = 0.6;
        std::uint64_t seed = 1;
    };

    /// Seeded obstacles whose tracks lie inside `area` (z: the centres stand at area.min.z + their
    /// half height): half straight, half circular. Throws InvalidArgument for options out of range
    /// or an area too small for a track.
    std::vector<MovingObstacle> randomObstacles(const Box3 &area, const MovingObstacleOptions &options);
}  // namespace aoctomap
