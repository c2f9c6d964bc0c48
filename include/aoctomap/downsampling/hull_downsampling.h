#pragma once
// Downsampling by local convex hulls: the paper's Algorithm 3, per leaf of an AdaptiveTree.
//
// For the points P of one leaf, with c the centre of the leaf's cell (its SplitBoundary):
//  1. E = the extremal points along each axis: for each axis the point of P with the lowest and
//     the one with the highest coordinate (the first in P's order on ties), 2 D points at most.
//  2. Drop the points of P that lie strictly inside conv(E), i.e. in its interior. When E spans
//     less than D dimensions (a flat or thin leaf), the interior is empty and nothing is dropped.
//  3. Split the rest into 2^D groups by the side of c they lie on along each axis (>= c[axis]
//     goes to the upper side).
//  4. Keep the vertices of each group's convex hull: its extreme points, so a point inside a hull
//     edge or facet goes, and of identical points only the first stays.
// Every kept point is an input point, every leaf keeps at least one point, and each bound of the
// leaf's NodeBoundary stays attained by a kept point (no such point is inside conv(E), and the
// face of a group's hull on that bound holds a vertex), so NodeBoundary and occupancy at the leaf
// size do not change. Predicates are exact (a floating-point filter, then CGAL's interval
// arithmetic, integers or CGAL's exact kernel), so the result does not depend on rounding, nor on
// the number of threads.
//
// The implementation uses CGAL; this header does not (see geometry/convex_hull.h).

#include "aoctomap/geometry/convex_hull.h"
#include "aoctomap/span.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoctomap
{
    struct HullDownsampleOptions
    {
        /// Worker threads (oneTBB); 0 uses every core. The output does not depend on it.
        int threads = 0;
        /// Also build the triangulated hull of each leaf's kept points (3D trees only), the
        /// paper's mesh reconstruction. A leaf whose kept points are coplanar (a wall patch) adds
        /// its hull polygon as a fan of triangles; one with fewer than three non-collinear points
        /// adds nothing, so every mesh vertex is in a triangle.
        bool meshes = false;
    };

    struct HullDownsampleResult
    {
        /// The input indices (AdaptiveTree::leafInputIndices) of the kept points: leaf after leaf in
        /// the order of AdaptiveTree::forEachLeaf, ascending within a leaf.
        std::vector<std::uint32_t> kept;
        /// With options.meshes: every leaf's hull surface in one mesh (vertices are kept points).
        TriangleMesh mesh;
    };

    /// Algorithm 3 on every leaf of the tree. InvalidArgument for threads < 0, or for meshes on a
    /// 2D tree.
    template <int D>
    HullDownsampleResult hullDownsample(const AdaptiveTree<D> &tree, const HullDownsampleOptions &options = {});

    /// Algorithm 3 on one leaf's points with its cell centre: the positions in points of the kept
    /// ones, ascending. Exposed for tests and for callers with their own grouping.
    template <int D>
    std::vector<std::size_t> leafHullPoints(Span<const Eigen::Matrix<double, D, 1>> points,
                                            const Eigen::Matrix<double, D, 1> &centre);

    extern template HullDownsampleResult hullDownsample<2>(const AdaptiveTree<2> &, const HullDownsampleOptions &);
    extern template HullDownsampleResult hullDownsample<3>(const AdaptiveTree<3> &, const HullDownsampleOptions &);
    extern template std::vector<std::size_t> leafHullPoints<2>(Span<const Eigen::Vector2d>, const Eigen::Vector2d &);
    extern template std::vector<std::size_t> leafHullPoints<3>(Span<const Eigen::Vector3d>, const Eigen::Vector3d &);
}  // namespace aoctomap
