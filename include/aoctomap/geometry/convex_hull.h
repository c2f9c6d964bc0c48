#pragma once
// Convex hulls of small point sets (a tree leaf's points), exact on the input doubles.
// The implementation uses CGAL; this header does not, so that only one translation unit pays for
// CGAL's compile time and its -frounding-math flag.

#include "aoctomap/span.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace aoctomap
{
    /// Indices, ascending, of the points that are vertices of the convex hull: extreme points only,
    /// so a point in the relative interior of a hull edge or facet is not returned. Of a set of
    /// identical points only the lowest index is returned. Degenerate inputs are valid: empty gives
    /// empty, identical points give one index, collinear points give the two end points and (3D)
    /// coplanar points give the corners of their hull polygon. The predicates are exact, so the
    /// result does not depend on rounding. A non-finite coordinate throws InvalidArgument.
    std::vector<std::size_t> convexHullVertices(Span<const Eigen::Vector2d> points);
    std::vector<std::size_t> convexHullVertices(Span<const Eigen::Vector3d> points);

    /// A triangle mesh: vertices and index triples, counter-clockwise seen from outside
    /// (right-hand normals point out).
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<int, 3>> triangles;
    };

    /// Triangulated surface of a 3D convex hull: vertices are the extreme points in the order of
    /// convexHullVertices() (vertices[k] is points[convexHullVertices(points)[k]]), and every
    /// vertex is used by at least one triangle.
    using HullMesh = TriangleMesh;

    /// The hull surface of points. When the points do not span 3D (all coplanar, collinear or
    /// identical, or none) the hull has no volume: triangles is empty and vertices still holds the
    /// extreme points. A non-finite coordinate throws InvalidArgument.
    HullMesh convexHullMesh(Span<const Eigen::Vector3d> points);
}  // namespace aoctomap
