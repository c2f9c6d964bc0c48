#pragma once
// Writing triangle meshes (the downsampling's hull surfaces): ASCII PLY (.ply) or OFF (.off), by
// the file extension. ASCII because every mesh viewer reads it; coordinates print in the shortest
// form that reads back to the same double.

#include "aoctomap/geometry/convex_hull.h"

#include <string>

namespace aoctomap
{
    /// Throws Error naming the file when the extension is neither .ply nor .off, when a triangle
    /// refers to a missing vertex, or when the file cannot be written.
    void writeMesh(const std::string &path, const TriangleMesh &mesh);
    /// The file's text for format "ply" or "off".
    std::string formatMesh(const TriangleMesh &mesh, const std::string &format);
}  // namespace aoctomap
