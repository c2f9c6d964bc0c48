// Convex hulls with CGAL's exact predicates. CGAL's hull functions return degenerate input in
// another shape (segment, triangle, polygon), and convex_hull_3's triangle-soup output for coplanar
// input has out-of-range indices. So the affine dimension is found first with exact predicates and
// lower-dimensional inputs go to a 2D hull in their own plane. CGAL does not promise that
// convex_hull_3 keeps no point of a hull facet's or edge's interior as a vertex, and callers rely
// on extreme points only, so the 3D triangulation is checked vertex by vertex (a few predicates per
// vertex, cheap next to the hull itself).

#include "aoctomap/geometry/convex_hull.h"

#include "aoctomap/error.h"

#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <string>
#include <utility>

namespace aoctomap
{
    namespace
    {
        using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
        using CgalPoint2 = Kernel::Point_2;
        using CgalPoint3 = Kernel::Point_3;
        using Triangle = std::array<std::size_t, 3>;

        template <int D>
        using Vector = Eigen::Matrix<double, D, 1>;

        template <int D>
        void requireFinite(std::span<const Vector<D>> points, const char *function)
        {
            for (std::size_t i = 0; i < points.size(); ++i)
                if (!points[i].allFinite())
                    throw InvalidArgument(std::string(function) + ": point " + std::to_string(i) +
                                          " has a non-finite coordinate");
        }

        template <int D>
        bool lexicographicLess(const Vector<D> &a, const Vector<D> &b)
        {
            for (int axis = 0; axis < D; ++axis)
                if (a[axis] != b[axis])
                    return a[axis] < b[axis];
            return false;
        }

        /// The lowest input index of every distinct point, in lexicographic order of the
        /// coordinates. Working on distinct points spares CGAL zero-length edges, and the
        /// lexicographic order is monotone along any line, which gives the end points of collinear
        /// input for free.
        template <int D>
        std::vector<std::size_t> distinctPoints(std::span<const Vector<D>> points)
        {
            std::vector<std::size_t> order(points.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::sort(order.begin(), order.end(),
                      [&](std::size_t a, std::size_t b)
                      {
                          if (lexicographicLess<D>(points[a], points[b]))
                              return true;
                          if (lexicographicLess<D>(points[b], points[a]))
                              return false;
                          return a < b;
                      });
            // Equal points are adjacent with the lowest index first, and unique() keeps the first.
            order.erase(std::unique(order.begin(), order.end(),
                                    [&](std::size_t a, std::size_t b) { return points[a] == points[b]; }),
                        order.end());
            return order;
        }

        std::vector<std::size_t> allPositions(std::size_t n)
        {
            std::vector<std::size_t> positions(n);
            std::iota(positions.begin(), positions.end(), std::size_t{0});
            return positions;
        }

        /// Positions in pts of the extreme points of distinct 2D points.
        std::vector<std::size_t> extremePoints2(std::vector<CgalPoint2> &pts)
        {
            std::vector<std::size_t> positions = allPositions(pts.size());
            if (pts.size() <= 2)
                return positions;
            // convex_hull_2 returns extreme points only (collinear boundary points are dropped),
            // and through the adapter it returns them as positions rather than copies.
            using Traits =
                CGAL::Convex_hull_traits_adapter_2<Kernel, CGAL::Pointer_property_map<CgalPoint2>::type>;
            std::vector<std::size_t> hull;
            CGAL::convex_hull_2(positions.begin(), positions.end(), std::back_inserter(hull),
                                Traits(CGAL::make_property_map(pts)));
            return hull;
        }

        /// Input indices, ascending, of the positions into distinct.
        std::vector<std::size_t> toInputIndices(const std::vector<std::size_t> &positions,
                                                const std::vector<std::size_t> &distinct)
        {
            std::vector<std::size_t> indices;
            indices.reserve(positions.size());
            for (std::size_t position : positions)
                indices.push_back(distinct[position]);
            std::sort(indices.begin(), indices.end());
            return indices;
        }

        /// True when vertex v of a triangulated hull surface is an extreme point: the
        /// non-degenerate triangles around it lie in at least three distinct planes. A point inside
        /// a hull facet sees one plane, a point inside a hull edge two.
        bool isExtremeVertex(const std::vector<CgalPoint3> &vertices, const std::vector<Triangle> &triangles,
                             const std::vector<std::size_t> &incident)
        {
            std::array<const Triangle *, 3> planes{};
            std::size_t planeCount = 0;
            for (std::size_t t : incident)
            {
                const Triangle &tri = triangles[t];
                const CgalPoint3 &a = vertices[tri[0]];
                const CgalPoint3 &b = vertices[tri[1]];
                const CgalPoint3 &c = vertices[tri[2]];
                if (CGAL::collinear(a, b, c))
                    continue;
                bool known = false;
                for (std::size_t k = 0; k < planeCount && !known; ++k)
                {
                    const Triangle &ref = *planes[k];
                    const CgalPoint3 &r0 = vertices[ref[0]];
                    const CgalPoint3 &r1 = vertices[ref[1]];
                    const CgalPoint3 &r2 = vertices[ref[2]];
                    known = CGAL::coplanar(r0, r1, r2, a) && CGAL::coplanar(r0, r1, r2, b) &&
                            CGAL::coplanar(r0, r1, r2, c);
                }
                if (!known)
                {
                    planes[planeCount++] = &tri;
                    if (planeCount == 3)
                        return true;
                }
            }
            return false;
        }

        /// Makes consistently oriented hull triangles counter-clockwise seen from outside. CGAL's
        /// triangle-soup output is consistent but, for a bare tetrahedron, inward.
        void orientOutward(const std::vector<CgalPoint3> &vertices, std::vector<Triangle> &triangles)
        {
            const Triangle &first = triangles.front();
            for (const CgalPoint3 &p : vertices)
            {
                const CGAL::Orientation side =
                    CGAL::orientation(vertices[first[0]], vertices[first[1]], vertices[first[2]], p);
                if (side == CGAL::COPLANAR)
                    continue;
                // Every other hull point is on the inner side, where orientation() is negative.
                if (side == CGAL::POSITIVE)
                    for (Triangle &tri : triangles)
                        std::swap(tri[1], tri[2]);
                return;
            }
        }

        /// Hull of distinct points spanning 3D. Returns the positions in pts of the extreme points
        /// and, if wanted, the triangles over exactly those points (as positions in pts).
        std::vector<std::size_t> extremePoints3(const std::vector<CgalPoint3> &pts, std::vector<Triangle> *mesh)
        {
            std::vector<CgalPoint3> hullPoints;
            std::vector<Triangle> hullTriangles;
            CGAL::convex_hull_3(pts.begin(), pts.end(), hullPoints, hullTriangles);

            std::vector<std::vector<std::size_t>> incident(hullPoints.size());
            for (std::size_t t = 0; t < hullTriangles.size(); ++t)
                for (std::size_t v : hullTriangles[t])
                    incident[v].push_back(t);

            // pts is sorted lexicographically (distinctPoints), and CGAL's lexicographic order on
            // points is the same, so a hull vertex maps back by binary search.
            std::vector<std::size_t> positionOf(hullPoints.size());
            std::vector<std::size_t> extreme;
            for (std::size_t v = 0; v < hullPoints.size(); ++v)
            {
                positionOf[v] = static_cast<std::size_t>(
                    std::lower_bound(pts.begin(), pts.end(), hullPoints[v]) - pts.begin());
                if (isExtremeVertex(hullPoints, hullTriangles, incident[v]))
                    extreme.push_back(positionOf[v]);
            }
            if (mesh == nullptr)
                return extreme;

            if (extreme.size() == hullPoints.size())
            {
                orientOutward(hullPoints, hullTriangles);
                mesh->clear();
                for (const Triangle &tri : hullTriangles)
                    mesh->push_back({positionOf[tri[0]], positionOf[tri[1]], positionOf[tri[2]]});
                return extreme;
            }
            // Some triangulation vertices were not extreme: the hull of the extreme points alone has
            // the same surface and only extreme vertices (no three of them are collinear, so no
            // triangle is degenerate either).
            std::sort(extreme.begin(), extreme.end());
            std::vector<CgalPoint3> extremePts;
            extremePts.reserve(extreme.size());
            for (std::size_t position : extreme)
                extremePts.push_back(pts[position]);
            std::vector<Triangle> triangles;
            extremePoints3(extremePts, &triangles);
            mesh->clear();
            for (const Triangle &tri : triangles)
                mesh->push_back({extreme[tri[0]], extreme[tri[1]], extreme[tri[2]]});
            return extreme;
        }

        /// The hull of points: input indices of the extreme points, ascending, and, when the points
        /// span 3D and triangles is given, the surface over those indices' ranks.
        std::vector<std::size_t> hull3(std::span<const Eigen::Vector3d> points, std::vector<std::array<int, 3>> *triangles,
                                       const char *function)
        {
            requireFinite<3>(points, function);
            const std::vector<std::size_t> distinct = distinctPoints<3>(points);
            const std::size_t n = distinct.size();
            if (n <= 2)
                return toInputIndices(allPositions(n), distinct);

            std::vector<CgalPoint3> pts;
            pts.reserve(n);
            for (std::size_t index : distinct)
                pts.emplace_back(points[index].x(), points[index].y(), points[index].z());

            // Affine dimension with exact predicates: pts[0] != pts[1] as the points are distinct.
            std::size_t third = 2;
            while (third < n && CGAL::collinear(pts[0], pts[1], pts[third]))
                ++third;
            if (third == n)
                return toInputIndices({0, n - 1}, distinct);
            std::size_t fourth = third + 1;
            while (fourth < n && CGAL::coplanar(pts[0], pts[1], pts[third], pts[fourth]))
                ++fourth;

            if (fourth == n)
            {
                // Planar: dropping a coordinate whose projection keeps the three non-collinear
                // points non-collinear is an affine bijection of the plane, so it keeps exactly the
                // extreme points, and the projected coordinates are exact copies.
                const auto project = [](const CgalPoint3 &p, int dropped)
                {
                    return dropped == 0 ? CgalPoint2(p.y(), p.z())
                         : dropped == 1 ? CgalPoint2(p.x(), p.z())
                                        : CgalPoint2(p.x(), p.y());
                };
                int dropped = 0;
                while (CGAL::collinear(project(pts[0], dropped), project(pts[1], dropped),
                                       project(pts[third], dropped)))
                    ++dropped;
                std::vector<CgalPoint2> planar;
                planar.reserve(n);
                for (const CgalPoint3 &p : pts)
                    planar.push_back(project(p, dropped));
                return toInputIndices(extremePoints2(planar), distinct);
            }

            std::vector<Triangle> mesh;
            const std::vector<std::size_t> extreme = extremePoints3(pts, triangles != nullptr ? &mesh : nullptr);
            std::vector<std::size_t> indices = toInputIndices(extreme, distinct);
            if (triangles != nullptr)
            {
                // Triangles refer to the rank of a vertex's input index among the hull vertices.
                triangles->clear();
                triangles->reserve(mesh.size());
                const auto rank = [&](std::size_t position)
                {
                    return static_cast<int>(std::lower_bound(indices.begin(), indices.end(), distinct[position]) -
                                            indices.begin());
                };
                for (const Triangle &tri : mesh)
                    triangles->push_back({rank(tri[0]), rank(tri[1]), rank(tri[2])});
            }
            return indices;
        }
    }  // namespace

    std::vector<std::size_t> convexHullVertices(std::span<const Eigen::Vector2d> points)
    {
        requireFinite<2>(points, "convexHullVertices");
        const std::vector<std::size_t> distinct = distinctPoints<2>(points);
        std::vector<CgalPoint2> pts;
        pts.reserve(distinct.size());
        for (std::size_t index : distinct)
            pts.emplace_back(points[index].x(), points[index].y());
        return toInputIndices(extremePoints2(pts), distinct);
    }

    std::vector<std::size_t> convexHullVertices(std::span<const Eigen::Vector3d> points)
    {
        return hull3(points, nullptr, "convexHullVertices");
    }

    HullMesh convexHullMesh(std::span<const Eigen::Vector3d> points)
    {
        HullMesh mesh;
        const std::vector<std::size_t> indices = hull3(points, &mesh.triangles, "convexHullMesh");
        mesh.vertices.reserve(indices.size());
        for (std::size_t index : indices)
            mesh.vertices.push_back(points[index]);
        return mesh;
    }
}  // namespace aoctomap
