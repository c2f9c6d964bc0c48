#pragma once
// A picture of a triangle mesh (the downsampling's hull surfaces): an orthographic view from a
// direction, with a depth buffer, each triangle flat-shaded by its angle to the light and tinted
// by height. Both sides are lit: the fans of flat hulls have no outside.

#include "aoctomap/geometry/convex_hull.h"
#include "aoctomap/render/image.h"

namespace aoctomap
{
    struct MeshViewOptions
    {
        /// The image is maxSide pixels along its longer axis.
        int maxSide = 1200;
        /// The viewer's direction from the scene: azimuth about +z from +x, and elevation above the
        /// x-y plane, degrees.
        double azimuthDegrees = -60;
        double elevationDegrees = 35;
    };

    /// InvalidArgument for an empty mesh or a triangle with a missing vertex.
    Image renderMeshView(const TriangleMesh &mesh, const MeshViewOptions &options = {});
}  // namespace aoctomap
