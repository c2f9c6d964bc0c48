#pragma once
// Seeded 3D scenes of non-convex shapes made of surface points: the paper's second scenario
// ("arches, helices, cylinders, and cuboids"). Every shape stands on the floor (z = 0) at a
// seeded position and yaw inside the box [0, width] x [0, depth] x [0, height]; footprints keep
// at least a metre between shapes, so the scene has free corridors between them as well as
// holes and overhangs inside them (under an arch, inside a pipe, between a helix's turns).
//
// Points are stratified samples of the surfaces: each surface is cut into patches of about
// spacing x spacing in its own parameters and one point is drawn inside each patch, so the
// density is about 1 / spacing^2 and every point lies exactly on its surface (up to rounding).
// The same options give the same cloud: random numbers come from integer hashing, never from
// the implementation-defined standard distributions.

#include "aoctomap/point_cloud.h"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace aoctomap
{
    struct ShapesSceneOptions
    {
        std::uint64_t seed = 0;
        /// The box [0, width] x [0, depth] x [0, height], metres.
        double width = 40;
        double depth = 40;
        double height = 10;
        /// Surface sampling distance, metres.
        double spacing = 0.05;
        int arches = 3;
        int helices = 3;
        int cylinders = 4;
        int cuboids = 5;
        /// Also sample the floor plane z = 0 over the whole box.
        bool floor = false;
    };

    /// One placed shape. Its own frame has the origin at `base` (on the floor) and is turned by
    /// `yaw` about +z; the dimensions below are in that frame.
    struct Shape
    {
        enum class Kind
        {
            /// Half of a torus standing upright: the centre line is the half circle of `radius`
            /// in the local x-z plane (z >= 0), the tube has `tubeRadius`; open at the floor.
            Arch,
            /// A tube of `tubeRadius` along the helix (radius cos t, radius sin t,
            /// tubeRadius + pitch t / 2 pi), 0 <= t <= 2 pi turns; open at both ends.
            Helix,
            /// Vertical cylinder of `radius` from z = 0 to z = `height`: the side wall, plus the top
            /// disc unless `hollow` (then it is an open pipe).
            Cylinder,
            /// Box of edges size.x() x size.y() x size.z() centred on the base, from the floor up:
            /// the four sides and the top (the bottom face rests on the floor and is not sampled).
            Cuboid
        };

        Kind kind = Kind::Cuboid;
        Point3 base = Point3::Zero();
        double yaw = 0;
        double radius = 0;
        double tubeRadius = 0;
        double pitch = 0;
        double turns = 0;
        double height = 0;
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        bool hollow = false;
        /// Radius of the vertical cylinder around `base` that holds the shape; footprints of
        /// different shapes are at least a metre apart.
        double footprintRadius = 0;
        /// The points [firstPoint, firstPoint + pointCount) of the scene's cloud lie on this shape.
        std::size_t firstPoint = 0;
        std::size_t pointCount = 0;
    };

    std::string_view shapeKindName(Shape::Kind kind);

    struct ShapesScene
    {
        PointCloud cloud;
        std::vector<Shape> shapes;
        /// The floor's points (if any) come last: [cloud.size() - floorPoints, cloud.size()).
        std::size_t floorPoints = 0;
    };

    /// Places the shapes and samples their surfaces. Throws InvalidArgument for options out of
    /// range, or when the box is too small to place the shapes without overlap.
    ShapesScene buildShapesScene(const ShapesSceneOptions &options);

    /// The cloud of buildShapesScene().
    PointCloud generateShapesScene(const ShapesSceneOptions &options);

    /// Distance from p to the sampled surface of `shape` (world coordinates). For an arch or a
    /// helix it is |d - tubeRadius|, d the distance to the tube's centre line, which is the exact
    /// distance to the tube wherever the nearest centre-line point is not an end point.
    double surfaceDistance(const Shape &shape, const Point3 &p);
}  // namespace aoctomap
