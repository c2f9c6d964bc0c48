// Convex hulls with exact orientation predicates (exact_orientation.h) on CGAL's points, built
// here rather than by CGAL's hull functions, which cost too much on the small sets a tree leaf
// holds: 13 us (convex_hull_3, triangle soup) to 25 us (Surface_mesh) for 12 points, most of a
// downsampling budget, and convex_hull_3's triangle-soup output drops a true vertex of some
// nearly coplanar inputs (five points of a cuboid face, within 1e-17 of a plane). So:
// - points are made distinct and sorted lexicographically, and the affine dimension is found with
//   exact predicates; collinear sets give their two ends;
// - 2D sets, and 3D sets in a plane (projected by dropping a coordinate, an affine bijection of
//   the plane, so extreme points stay extreme), go through Andrew's monotone chain, popping on
//   every turn that is not strictly left, so points inside hull edges are not vertices;
// - 3D sets go through beneath-beyond: the axis-extremal points first (so most others fall inside
//   early; points inside the hull of the extremal points are never inserted), each new point
//   tested against every face, O(n h). Points on a face's plane count as beneath it, so the
//   surface may keep vertices that end inside a flat facet or on an edge; each vertex is then
//   checked for three distinct planes among its triangles.

#include "aoctomap/geometry/convex_hull.h"

#include "aoctomap/error.h"

#include "hull_kernels.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace aoctomap::geometry_detail
{
    namespace
    {
        using P2 = Kernel::Point_2;
        using P3 = Kernel::Point_3;

        /// order = the positions of pts in lexicographic order of the points (CGAL's operator<),
        /// each set of equal points reduced to its first position.
        template <typename P>
        void distinctOrder(const std::vector<P> &pts, std::vector<std::size_t> &order)
        {
            order.resize(pts.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                if (pts[a] < pts[b])
                    return true;
                if (pts[b] < pts[a])
                    return false;
                return a < b;
            });
            order.erase(std::unique(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pts[a] == pts[b]; }),
                        order.end());
        }

        /// Andrew's monotone chain over the positions `order` of distinct points sorted
        /// lexicographically: appends the extreme points, counter-clockwise.
        void monotoneChain(const std::vector<P2> &pts, const std::vector<std::size_t> &order, std::vector<std::size_t> &chain,
                           std::vector<std::size_t> &out)
        {
            const std::size_t n = order.size();
            if (n <= 2)
            {
                out.insert(out.end(), order.begin(), order.end());
                return;
            }
            chain.clear();
            const auto turnsLeft = [&](std::size_t next) {
                return orientation(pts[chain[chain.size() - 2]], pts[chain.back()], pts[next]) == CGAL::LEFT_TURN;
            };
            for (std::size_t k = 0; k < n; ++k)
            {
                while (chain.size() >= 2 && !turnsLeft(order[k]))
                    chain.pop_back();
                chain.push_back(order[k]);
            }
            const std::size_t lower = chain.size();
            for (std::size_t k = n - 1; k-- > 0;)
            {
                while (chain.size() > lower && !turnsLeft(order[k]))
                    chain.pop_back();
                chain.push_back(order[k]);
            }
            chain.pop_back();  // the first point, reached again
            out.insert(out.end(), chain.begin(), chain.end());
        }

        /// For distinct points with d[0] != d[1]: the first position not collinear with d[0] and
        /// d[1], and the first after it not coplanar with the three; d.size() where none.
        std::array<std::size_t, 2> affineBasis(const std::vector<P3> &d)
        {
            const std::size_t n = d.size();
            std::size_t third = 2;
            while (third < n && collinear(d[0], d[1], d[third]))
                ++third;
            std::size_t fourth = third + 1;
            while (fourth < n && coplanar(d[0], d[1], d[third], d[fourth]))
                ++fourth;
            return {third, std::min(fourth, n)};
        }

        /// Extreme points of distinct coplanar (not collinear) points, as positions in d.
        void planarExtremes(const std::vector<P3> &d, std::size_t third, HullScratch &s, std::vector<std::size_t> &out)
        {
            const auto project = [](const P3 &p, int dropped) {
                return dropped == 0 ? P2(p.y(), p.z()) : dropped == 1 ? P2(p.x(), p.z()) : P2(p.x(), p.y());
            };
            // A coordinate whose dropping keeps the three basis points non-collinear.
            int dropped = 0;
            while (collinear(project(d[0], dropped), project(d[1], dropped), project(d[third], dropped)))
                ++dropped;
            s.projected.clear();
            for (const P3 &p : d)
                s.projected.push_back(project(p, dropped));
            distinctOrder(s.projected, s.projectedOrder);
            monotoneChain(s.projected, s.projectedOrder, s.chain, out);
        }

        /// Beneath-beyond over distinct points whose positions 0, 1, third and fourth span a
        /// tetrahedron; the surface is left in s.faces, counter-clockwise seen from outside.
        void incrementalHull3(const std::vector<P3> &d, std::size_t third, std::size_t fourth, HullScratch &s)
        {
            const std::array<std::size_t, 4> simplex{0, 1, third, fourth};
            s.faces.clear();
            for (int skipped = 0; skipped < 4; ++skipped)
            {
                Triangle face{};
                int k = 0;
                for (int v = 0; v < 4; ++v)
                    if (v != skipped)
                        face[k++] = simplex[v];
                // Outward: the opposite corner on the negative side.
                if (orientation(d[face[0]], d[face[1]], d[face[2]], d[simplex[skipped]]) == CGAL::POSITIVE)
                    std::swap(face[1], face[2]);
                s.faces.push_back(face);
            }

            axisExtremalPositions<3>(d, s.extremal);
            s.extremalPoints.clear();
            for (std::size_t position : s.extremal)
                s.extremalPoints.push_back(d[position]);
            // The pruning costs about 60 orientation tests; below kPruneFrom points inserting the
            // interior points costs less (they see no face, so the hull is the same).
            constexpr std::size_t kPruneFrom = 32;
            static const std::vector<P3> noPruning;
            const ExtremalHullInterior<3> interior(d.size() >= kPruneFrom ? s.extremalPoints : noPruning);
            s.queued.assign(d.size(), 0);
            for (std::size_t position : simplex)
                s.queued[position] = 1;
            s.insertion.clear();
            for (std::size_t position : s.extremal)
                if (!s.queued[position])
                {
                    s.queued[position] = 1;
                    s.insertion.push_back(position);
                }
            for (std::size_t position = 0; position < d.size(); ++position)
                if (!s.queued[position] && !interior.contains(d[position]))
                    s.insertion.push_back(position);

            for (std::size_t q : s.insertion)
            {
                s.visible.assign(s.faces.size(), 0);
                s.visibleFaces.clear();
                for (std::size_t f = 0; f < s.faces.size(); ++f)
                {
                    const Triangle &t = s.faces[f];
                    if (orientation(d[t[0]], d[t[1]], d[t[2]], d[q]) == CGAL::POSITIVE)
                    {
                        s.visible[f] = 1;
                        s.visibleFaces.push_back(f);
                    }
                }
                if (s.visibleFaces.empty())
                    continue;  // in the closed hull: not a vertex of it
                // The horizon: edges of visible faces whose opposite edge is on a face not visible.
                s.horizon.clear();
                for (std::size_t f : s.visibleFaces)
                    for (int e = 0; e < 3; ++e)
                    {
                        const std::size_t u = s.faces[f][e], v = s.faces[f][(e + 1) % 3];
                        bool inner = false;
                        for (std::size_t k = 0; k < s.visibleFaces.size() && !inner; ++k)
                        {
                            const Triangle &g = s.faces[s.visibleFaces[k]];
                            inner = (g[0] == v && g[1] == u) || (g[1] == v && g[2] == u) || (g[2] == v && g[0] == u);
                        }
                        if (!inner)
                            s.horizon.push_back({u, v});
                    }
                std::size_t alive = 0;
                for (std::size_t f = 0; f < s.faces.size(); ++f)
                    if (!s.visible[f])
                        s.faces[alive++] = s.faces[f];
                s.faces.resize(alive);
                // A visible face u, v, w turned outward; u, v, q keeps its orientation.
                for (const auto &[u, v] : s.horizon)
                    s.faces.push_back({u, v, q});
            }
        }

        /// True when the non-degenerate triangles around a surface vertex lie in at least three
        /// distinct planes. A point inside a hull facet sees one plane, a point inside a hull edge
        /// two.
        bool isExtremeVertex(const std::vector<P3> &d, const std::vector<Triangle> &faces, const std::size_t *incident,
                             std::size_t count)
        {
            std::array<const Triangle *, 3> planes{};
            std::size_t planeCount = 0;
            for (std::size_t i = 0; i < count; ++i)
            {
                const Triangle &tri = faces[incident[i]];
                const P3 &a = d[tri[0]], &b = d[tri[1]], &c = d[tri[2]];
                if (collinear(a, b, c))
                    continue;
                bool known = false;
                for (std::size_t k = 0; k < planeCount && !known; ++k)
                {
                    const Triangle &ref = *planes[k];
                    const P3 &r0 = d[ref[0]], &r1 = d[ref[1]], &r2 = d[ref[2]];
                    known = coplanar(r0, r1, r2, a) && coplanar(r0, r1, r2, b) && coplanar(r0, r1, r2, c);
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

        /// The extreme vertices of the surface in s.faces, ascending positions in d, into out;
        /// returns whether every surface vertex is extreme.
        bool extremeSurfaceVertices(const std::vector<P3> &d, HullScratch &s, std::vector<std::size_t> &out)
        {
            // Triangles around each vertex, in compressed rows.
            s.incidentStart.assign(d.size() + 1, 0);
            for (const Triangle &t : s.faces)
                for (std::size_t v : t)
                    ++s.incidentStart[v + 1];
            for (std::size_t v = 0; v < d.size(); ++v)
                s.incidentStart[v + 1] += s.incidentStart[v];
            s.incident.resize(s.incidentStart.back());
            s.chain.assign(s.incidentStart.begin(), s.incidentStart.end() - 1);  // fill cursors
            for (std::size_t f = 0; f < s.faces.size(); ++f)
                for (std::size_t v : s.faces[f])
                    s.incident[s.chain[v]++] = f;
            bool all = true;
            for (std::size_t v = 0; v < d.size(); ++v)
            {
                const std::size_t count = s.incidentStart[v + 1] - s.incidentStart[v];
                if (count == 0)
                    continue;
                if (isExtremeVertex(d, s.faces, s.incident.data() + s.incidentStart[v], count))
                    out.push_back(v);
                else
                    all = false;
            }
            return all;
        }

        /// extremePositions / hullSurface for 3D: extreme positions in pts, ascending, into out,
        /// and the surface over them when triangles is given.
        void hull3(const std::vector<P3> &pts, HullScratch &s, std::vector<std::size_t> &out, std::vector<Triangle> *triangles,
                   bool fanFlat = false)
        {
            out.clear();
            if (triangles != nullptr)
                triangles->clear();
            distinctOrder(pts, s.order);
            const std::size_t m = s.order.size();
            s.distinct.clear();
            for (std::size_t position : s.order)
                s.distinct.push_back(pts[position]);
            s.local.clear();
            std::array<std::size_t, 2> basis{m, m};
            if (m >= 3)
                basis = affineBasis(s.distinct);
            const auto [third, fourth] = basis;
            if (m <= 2)
                for (std::size_t k = 0; k < m; ++k)
                    s.local.push_back(k);
            else if (third == m)
                s.local = {0, m - 1};
            else if (fourth == m)
            {
                planarExtremes(s.distinct, third, s, s.local);  // counter-clockwise in the projection
                if (triangles != nullptr && fanFlat)
                    for (std::size_t k = 1; k + 1 < s.local.size(); ++k)
                        triangles->push_back({s.order[s.local[0]], s.order[s.local[k]], s.order[s.local[k + 1]]});
            }
            else
            {
                incrementalHull3(s.distinct, third, fourth, s);
                const bool allExtreme = extremeSurfaceVertices(s.distinct, s, s.local);
                if (triangles != nullptr && allExtreme)
                    for (const Triangle &t : s.faces)
                        triangles->push_back({s.order[t[0]], s.order[t[1]], s.order[t[2]]});
                else if (triangles != nullptr)
                {
                    // Some surface vertices were not extreme: the hull of the extreme points alone
                    // has the same surface and only extreme vertices (no three of them are
                    // collinear, so no triangle is degenerate either). Rare, so fresh buffers.
                    std::vector<P3> extremePts;
                    for (std::size_t position : s.local)
                        extremePts.push_back(s.distinct[position]);
                    HullScratch inner;
                    std::vector<std::size_t> innerOut;
                    std::vector<Triangle> innerTriangles;
                    hull3(extremePts, inner, innerOut, &innerTriangles);
                    for (const Triangle &t : innerTriangles)
                        triangles->push_back({s.order[s.local[t[0]]], s.order[s.local[t[1]]], s.order[s.local[t[2]]]});
                }
            }
            for (std::size_t position : s.local)
                out.push_back(s.order[position]);
            std::sort(out.begin(), out.end());
        }
    }  // namespace

    void extremePositions(const std::vector<P2> &pts, HullScratch &scratch, std::vector<std::size_t> &out)
    {
        out.clear();
        distinctOrder(pts, scratch.order);
        monotoneChain(pts, scratch.order, scratch.chain, out);
        std::sort(out.begin(), out.end());
    }

    void extremePositions(const std::vector<P3> &pts, HullScratch &scratch, std::vector<std::size_t> &out)
    {
        hull3(pts, scratch, out, nullptr);
    }

    void hullSurface(const std::vector<P3> &pts, HullScratch &scratch, std::vector<std::size_t> &extreme,
                     std::vector<std::array<int, 3>> &triangles, bool fanFlat)
    {
        hull3(pts, scratch, extreme, &scratch.surface, fanFlat);
        const auto rank = [&](std::size_t position) {
            return static_cast<int>(std::lower_bound(extreme.begin(), extreme.end(), position) - extreme.begin());
        };
        triangles.clear();
        for (const Triangle &t : scratch.surface)
            triangles.push_back({rank(t[0]), rank(t[1]), rank(t[2])});
    }
}  // namespace aoctomap::geometry_detail

namespace aoctomap
{
    namespace
    {
        template <int D>
        std::vector<geometry_detail::CgalPoint<D>> finiteCgalPoints(Span<const Eigen::Matrix<double, D, 1>> points,
                                                                    const char *function)
        {
            std::vector<geometry_detail::CgalPoint<D>> pts;
            pts.reserve(points.size());
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                if (!points[i].allFinite())
                    throw InvalidArgument(std::string(function) + ": point " + std::to_string(i) +
                                          " has a non-finite coordinate");
                pts.push_back(geometry_detail::toCgal<D>(points[i]));
            }
            return pts;
        }
    }  // namespace

    std::vector<std::size_t> convexHullVertices(Span<const Eigen::Vector2d> points)
    {
        geometry_detail::HullScratch scratch;
        std::vector<std::size_t> out;
        geometry_detail::extremePositions(finiteCgalPoints<2>(points, "convexHullVertices"), scratch, out);
        return out;
    }

    std::vector<std::size_t> convexHullVertices(Span<const Eigen::Vector3d> points)
    {
        geometry_detail::HullScratch scratch;
        std::vector<std::size_t> out;
        geometry_detail::extremePositions(finiteCgalPoints<3>(points, "convexHullVertices"), scratch, out);
        return out;
    }

    HullMesh convexHullMesh(Span<const Eigen::Vector3d> points)
    {
        geometry_detail::HullScratch scratch;
        std::vector<std::size_t> extreme;
        HullMesh mesh;
        geometry_detail::hullSurface(finiteCgalPoints<3>(points, "convexHullMesh"), scratch, extreme, mesh.triangles);
        mesh.vertices.reserve(extreme.size());
        for (std::size_t index : extreme)
            mesh.vertices.push_back(points[index]);
        return mesh;
    }
}  // namespace aoctomap
