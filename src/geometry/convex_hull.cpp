// Convex hulls with CGAL's exact predicates. CGAL's hull functions return degenerate input in
// another shape (segment, triangle, polygon), and convex_hull_3's triangle-soup output for coplanar
// input has out-of-range indices. So the affine dimension is found first with exact predicates and
// lower-dimensional inputs go to CGAL's 2D hull in their own plane.
//
// The 3D hull is built here, beneath-beyond on CGAL's exact orientation predicate, rather than by
// CGAL::convex_hull_3: on the small sets a tree leaf holds, convex_hull_3 costs 13 us (triangle
// soup) to 25 us (Surface_mesh) for 12 points, which is most of a downsampling budget, and its
// triangle-soup output drops a true vertex of some nearly coplanar inputs (five points of a
// cuboid face, within 1e-17 of a plane). The incremental hull tests each new point against every
// current face, O(n h) for n points and h hull vertices, which is what small sets want. Points on
// a face's plane count as beneath it, so the surface may keep vertices that end inside a flat
// facet or on an edge; callers want extreme points only, so each vertex is checked (a few
// predicates per vertex).

#include "aoctomap/geometry/convex_hull.h"

#include "aoctomap/error.h"

#include "extremal_hull_interior.h"

#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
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

        /// The position of the first point after `first` that is not collinear with pts[0] and
        /// pts[1], and of the first after that not coplanar with the three; pts.size() where none.
        /// pts[0] != pts[1] (the points are distinct).
        std::array<std::size_t, 2> affineBasis(const std::vector<CgalPoint3> &pts)
        {
            const std::size_t n = pts.size();
            std::size_t third = 2;
            while (third < n && CGAL::collinear(pts[0], pts[1], pts[third]))
                ++third;
            std::size_t fourth = third + 1;
            while (fourth < n && CGAL::coplanar(pts[0], pts[1], pts[third], pts[fourth]))
                ++fourth;
            return {third, std::min(fourth, n)};
        }

        /// Beneath-beyond hull of distinct points whose positions 0, 1, third and fourth span a
        /// tetrahedron: triangles over positions in pts, counter-clockwise seen from outside.
        std::vector<Triangle> incrementalHull3(const std::vector<CgalPoint3> &pts, std::size_t third, std::size_t fourth)
        {
            const std::array<std::size_t, 4> simplex{0, 1, third, fourth};
            std::vector<Triangle> faces;
            for (int skipped = 0; skipped < 4; ++skipped)
            {
                Triangle face{};
                int k = 0;
                for (int v = 0; v < 4; ++v)
                    if (v != skipped)
                        face[k++] = simplex[v];
                // Outward: the opposite corner on the negative side.
                if (CGAL::orientation(pts[face[0]], pts[face[1]], pts[face[2]], pts[simplex[skipped]]) ==
                    CGAL::POSITIVE)
                    std::swap(face[1], face[2]);
                faces.push_back(face);
            }

            // Insertion order: the axis-extremal points first, so that the hull soon holds most of
            // the set and the remaining points are rejected early; points inside the hull of the
            // extremal points cannot be vertices and are never inserted.
            std::vector<std::size_t> extremal;
            geometry_detail::axisExtremalPositions<3>(pts, extremal);
            std::vector<CgalPoint3> extremalPoints;
            for (std::size_t position : extremal)
                extremalPoints.push_back(pts[position]);
            const geometry_detail::ExtremalHullInterior<3> interior(extremalPoints);
            std::vector<char> queued(pts.size(), 0);
            for (std::size_t position : simplex)
                queued[position] = 1;
            std::vector<std::size_t> order;
            order.reserve(pts.size());
            for (std::size_t position : extremal)
                if (!queued[position])
                {
                    queued[position] = 1;
                    order.push_back(position);
                }
            for (std::size_t position = 0; position < pts.size(); ++position)
                if (!queued[position] && !interior.contains(pts[position]))
                    order.push_back(position);

            std::vector<char> visible;
            std::vector<std::array<std::size_t, 2>> horizon;
            for (std::size_t q : order)
            {
                visible.assign(faces.size(), 0);
                bool any = false;
                for (std::size_t f = 0; f < faces.size(); ++f)
                {
                    const Triangle &t = faces[f];
                    visible[f] = CGAL::orientation(pts[t[0]], pts[t[1]], pts[t[2]], pts[q]) == CGAL::POSITIVE;
                    any |= visible[f] != 0;
                }
                if (!any)
                    continue;  // in the closed hull: not a vertex of it
                // The horizon: edges of visible faces whose opposite edge is on a face not visible.
                horizon.clear();
                for (std::size_t f = 0; f < faces.size(); ++f)
                {
                    if (!visible[f])
                        continue;
                    for (int e = 0; e < 3; ++e)
                    {
                        const std::size_t u = faces[f][e], v = faces[f][(e + 1) % 3];
                        bool inner = false;
                        for (std::size_t g = 0; g < faces.size() && !inner; ++g)
                            if (visible[g] && g != f)
                                for (int h = 0; h < 3 && !inner; ++h)
                                    inner = faces[g][h] == v && faces[g][(h + 1) % 3] == u;
                        if (!inner)
                            horizon.push_back({u, v});
                    }
                }
                std::size_t alive = 0;
                for (std::size_t f = 0; f < faces.size(); ++f)
                    if (!visible[f])
                        faces[alive++] = faces[f];
                faces.resize(alive);
                // A visible face u, v, w turned outward; u, v, q keeps its orientation.
                for (const auto &[u, v] : horizon)
                    faces.push_back({u, v, q});
            }
            return faces;
        }

        /// Hull of distinct points spanning 3D, with the affine basis of affineBasis(). Returns the
        /// positions in pts of the extreme points, ascending, and, if wanted, the triangles over
        /// exactly those points (as positions in pts).
        std::vector<std::size_t> extremePoints3(const std::vector<CgalPoint3> &pts, std::size_t third,
                                                std::size_t fourth, std::vector<Triangle> *mesh)
        {
            const std::vector<Triangle> faces = incrementalHull3(pts, third, fourth);
            std::vector<std::vector<std::size_t>> incident(pts.size());
            for (std::size_t t = 0; t < faces.size(); ++t)
                for (std::size_t v : faces[t])
                    incident[v].push_back(t);
            std::vector<std::size_t> extreme;
            for (std::size_t v = 0; v < pts.size(); ++v)
                if (!incident[v].empty() && isExtremeVertex(pts, faces, incident[v]))
                    extreme.push_back(v);
            if (mesh == nullptr)
                return extreme;

            std::size_t used = 0;
            for (const auto &list : incident)
                used += list.empty() ? 0 : 1;
            if (extreme.size() == used)
            {
                *mesh = faces;
                return extreme;
            }
            // Some surface vertices were not extreme: the hull of the extreme points alone has the
            // same surface and only extreme vertices (no three of them are collinear, so no
            // triangle is degenerate either).
            std::vector<CgalPoint3> extremePts;
            extremePts.reserve(extreme.size());
            for (std::size_t position : extreme)
                extremePts.push_back(pts[position]);
            const auto [t3, t4] = affineBasis(extremePts);
            std::vector<Triangle> triangles;
            extremePoints3(extremePts, t3, t4, &triangles);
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
            const auto [third, fourth] = affineBasis(pts);
            if (third == n)
                return toInputIndices({0, n - 1}, distinct);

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
            const std::vector<std::size_t> extreme =
                extremePoints3(pts, third, fourth, triangles != nullptr ? &mesh : nullptr);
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
