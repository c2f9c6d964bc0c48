// Convex hulls with exact orientation predicates (exact_orientation.h) on CGAL's points, built
// here rather than by CGAL's hull functions, which cost too much on the small sets a tree leaf
// holds: 13 us (convex_hull_3, triangle soup) to 25 us (Surface_mesh) for 12 points, most of a
// downsampling budget, and convex_hull_3's triangle-soup output drops a true vertex of some
// nearly coplanar inputs (five points of a cuboid face, within 1e-17 of a plane). So:
// - the affine dimension is found from a simplex of far apart points (chosen in doubles, accepted
//   by exact predicates); collinear sets give their two ends;
// - 2D sets, and 3D sets in a plane (projected by dropping a coordinate, an affine bijection of
//   the plane, so extreme points stay extreme), are made distinct and sorted lexicographically
//   for Andrew's monotone chain, popping on every turn that is not strictly left, so points
//   inside hull edges are not vertices;
// - 3D sets go through quickhull with outside lists (quickHull3), each face's side test a
//   prepared plane (oriented_plane.h). Points on a face's plane count as beneath it, so the
//   surface may keep vertices that end inside a flat facet or on an edge; each vertex is then
//   checked for three distinct planes among its triangles.
// Of equal points the first is the one kept: every choice (extremes, farthest points) takes the
// first on ties, and a copy of a hull vertex lies on the faces through it, so it sees none.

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

        /// Extreme points of coplanar points, not all collinear, as positions in pts: a, b and c
        /// are positions of three points that are not collinear.
        void planarExtremes(const std::vector<P3> &pts, std::size_t a, std::size_t b, std::size_t c, HullScratch &s,
                            std::vector<std::size_t> &out)
        {
            const auto project = [](const P3 &p, int dropped) {
                return dropped == 0 ? P2(p.y(), p.z()) : dropped == 1 ? P2(p.x(), p.z()) : P2(p.x(), p.y());
            };
            // A coordinate whose dropping keeps the three basis points non-collinear.
            int dropped = 0;
            while (collinear(project(pts[a], dropped), project(pts[b], dropped), project(pts[c], dropped)))
                ++dropped;
            s.projected.clear();
            for (const P3 &p : pts)
                s.projected.push_back(project(p, dropped));
            distinctOrder(s.projected, s.projectedOrder);  // an affine bijection: equal images are equal points
            monotoneChain(s.projected, s.projectedOrder, s.chain, out);
        }

        /// The affine hull of a set, by four positions: simplex[k] for k < dimension + 1 span it.
        struct AffineBasis
        {
            int dimension = -1;  // -1 for no points
            std::array<std::size_t, 4> simplex{};
        };

        /// The position of the point of largest `distance` (in doubles, the first on ties) when
        /// `spans` accepts it, else of the first point `spans` accepts (rounding misled the
        /// choice), else pts.size().
        template <typename Distance, typename Spans>
        std::size_t farthestSpanning(const std::vector<P3> &pts, Distance distance, Spans spans)
        {
            std::size_t farthest = 0;
            double largest = -1;
            for (std::size_t i = 0; i < pts.size(); ++i)
            {
                const double d = distance(pts[i]);
                if (d > largest)
                {
                    largest = d;
                    farthest = i;
                }
            }
            if (spans(pts[farthest]))
                return farthest;
            std::size_t i = 0;
            while (i < pts.size() && !spans(pts[i]))
                ++i;
            return i;
        }

        /// Two axis-extremal points along the widest axis, then the farthest points from their
        /// line and from the plane of the three (in doubles, so far apart points start the hull;
        /// an exact test accepts them, and an exact scan takes over where rounding misled the
        /// choice). Each chosen point is the first of its equal points.
        AffineBasis affineBasis(const std::vector<P3> &pts, HullScratch &s)
        {
            AffineBasis basis;
            if (pts.empty())
                return basis;
            basis.dimension = 0;
            basis.simplex[0] = 0;
            axisExtremalPositions<3>(pts, s.extremal);
            if (s.extremal.size() < 2)
                return basis;  // all points equal
            double widest = -1;
            for (std::size_t k = 0; k + 1 < s.extremal.size(); ++k)
                for (std::size_t l = k + 1; l < s.extremal.size(); ++l)
                {
                    const P3 &p = pts[s.extremal[k]], &q = pts[s.extremal[l]];
                    const double d2 = CGAL::squared_distance(p, q);
                    if (d2 > widest)
                    {
                        widest = d2;
                        basis.simplex[0] = std::min(s.extremal[k], s.extremal[l]);
                        basis.simplex[1] = std::max(s.extremal[k], s.extremal[l]);
                    }
                }
            basis.dimension = 1;
            const P3 &a = pts[basis.simplex[0]], &b = pts[basis.simplex[1]];
            const Kernel::Vector_3 ab = b - a;
            const std::size_t third = farthestSpanning(
                pts, [&](const P3 &p) { return CGAL::cross_product(ab, p - a).squared_length(); },
                [&](const P3 &p) { return !collinear(a, b, p); });
            if (third == pts.size())
                return basis;
            basis.dimension = 2;
            basis.simplex[2] = third;
            const OrientedPlane<3> plane({a, b, pts[third]});
            const std::size_t fourth = farthestSpanning(
                pts, [&](const P3 &p) { return std::abs(plane.height(p)); },
                [&](const P3 &p) { return plane.side(p) != CGAL::ZERO; });
            if (fourth == pts.size())
                return basis;
            basis.dimension = 3;
            basis.simplex[3] = fourth;
            return basis;
        }

        constexpr std::size_t kNoPoint = static_cast<std::size_t>(-1);

        /// Quickhull over points whose positions simplex span a tetrahedron: each point outside
        /// the hull so far is listed on one face it sees (strictly), the farthest point of a
        /// face's list is added, and only the points listed on the faces it removes are tested
        /// again, against the new faces: a point above a removed face is either inside the new
        /// hull or above a new face. Points seeing no face are dropped for good, and so are equal
        /// points (they lie on the faces through their first copy). The faces a new point sees
        /// form a disk around the face it came from, found by walking face neighbours, so an
        /// insertion costs what it changes, not the size of the hull. box holds every point of
        /// d, so each face's plane takes its bound. The surface is left in s.faces and
        /// s.facePlanes, counter-clockwise seen from outside.
        void quickHull3(const std::vector<P3> &d, const std::array<std::size_t, 4> &simplex, const AxisBox<3> &box,
                        HullScratch &s)
        {
            const std::array<double, 3> extent = box.extent();
            s.faces.clear();
            s.facePlanes.clear();
            s.faceNeighbours.clear();
            s.faceHead.clear();
            s.faceFarthest.clear();
            s.faceHeight.clear();
            s.visible.clear();
            const auto addFace = [&](const Triangle &t) {
                s.faces.push_back(t);
                s.facePlanes.emplace_back(std::array<P3, 3>{d[t[0]], d[t[1]], d[t[2]]});
                s.facePlanes.back().boundBy(extent);
                s.faceNeighbours.push_back({kNoPoint, kNoPoint, kNoPoint});
                s.faceHead.push_back(kNoPoint);
                s.faceFarthest.push_back(kNoPoint);
                s.faceHeight.push_back(0);
                s.visible.push_back(0);
            };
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
                addFace(face);
            }
            // Edge e of a face runs from corner e to corner e + 1; its neighbour has it reversed.
            const auto edgeOf = [&](std::size_t f, std::size_t u, std::size_t v) {
                for (int e = 0; e < 3; ++e)
                    if (s.faces[f][e] == u && s.faces[f][(e + 1) % 3] == v)
                        return e;
                return -1;
            };
            for (std::size_t f = 0; f < 4; ++f)
                for (int e = 0; e < 3; ++e)
                    for (std::size_t g = 0; g < 4; ++g)
                        if (g != f && edgeOf(g, s.faces[f][(e + 1) % 3], s.faces[f][e]) >= 0)
                            s.faceNeighbours[f][e] = g;

            s.next.assign(d.size(), kNoPoint);
            s.vertexFace.resize(d.size());
            // Lists the point on the first face of [first, end) it sees; one that sees none is dropped.
            const auto assign = [&](std::size_t p, std::size_t first) {
                for (std::size_t f = first; f < s.faces.size(); ++f)
                {
                    double height;
                    if (s.facePlanes[f].side(d[p], height) != CGAL::POSITIVE)
                        continue;
                    s.next[p] = s.faceHead[f];
                    s.faceHead[f] = p;
                    if (s.faceFarthest[f] == kNoPoint || height > s.faceHeight[f] ||
                        (height == s.faceHeight[f] && p < s.faceFarthest[f]))
                    {
                        s.faceFarthest[f] = p;
                        s.faceHeight[f] = height;
                    }
                    return;
                }
            };
            for (std::size_t p = 0; p < d.size(); ++p)
                if (std::find(simplex.begin(), simplex.end(), p) == simplex.end())
                    assign(p, 0);

            // s.visible: 1 for a removed face, 2 for one tested this round and not seen.
            for (std::size_t f = 0; f < s.faces.size(); ++f)
            {
                if (s.visible[f] == 1 || s.faceHead[f] == kNoPoint)
                    continue;
                const std::size_t q = s.faceFarthest[f];
                // The faces q sees: a walk from f over neighbours that q sees.
                s.visibleFaces.assign(1, f);
                s.visible[f] = 1;
                s.tested.clear();
                for (std::size_t k = 0; k < s.visibleFaces.size(); ++k)
                    for (std::size_t g : s.faceNeighbours[s.visibleFaces[k]])
                    {
                        if (s.visible[g] != 0)
                            continue;
                        if (s.facePlanes[g].side(d[q]) == CGAL::POSITIVE)
                        {
                            s.visible[g] = 1;
                            s.visibleFaces.push_back(g);
                        }
                        else
                        {
                            s.visible[g] = 2;
                            s.tested.push_back(g);
                        }
                    }
                for (std::size_t g : s.tested)
                    s.visible[g] = 0;
                // The horizon: edges of visible faces whose neighbour stays. A new face u, v, q
                // over each (u, v keeps its direction, so the face is outward), glued to the
                // face that stays and to the new faces at v and at u.
                const std::size_t firstNew = s.faces.size();
                for (std::size_t g : s.visibleFaces)
                    for (int e = 0; e < 3; ++e)
                    {
                        const std::size_t outside = s.faceNeighbours[g][e];
                        if (s.visible[outside] == 1)
                            continue;
                        const std::size_t u = s.faces[g][e], v = s.faces[g][(e + 1) % 3];
                        const std::size_t created = s.faces.size();
                        addFace({u, v, q});
                        s.faceNeighbours[created][0] = outside;
                        s.faceNeighbours[outside][edgeOf(outside, v, u)] = created;
                        s.vertexFace[u] = created;  // the new face whose horizon edge starts at u
                    }
                for (std::size_t created = firstNew; created < s.faces.size(); ++created)
                {
                    const std::size_t v = s.faces[created][1];
                    s.faceNeighbours[created][1] = s.vertexFace[v];  // edge v -> q
                    s.faceNeighbours[s.vertexFace[v]][2] = created;  // its edge q -> v
                }
                for (std::size_t g : s.visibleFaces)
                    for (std::size_t p = s.faceHead[g]; p != kNoPoint;)
                    {
                        const std::size_t following = s.next[p];
                        if (p != q)
                            assign(p, firstNew);
                        p = following;
                    }
            }
            std::size_t alive = 0;
            for (std::size_t f = 0; f < s.faces.size(); ++f)
                if (s.visible[f] != 1)
                {
                    s.faces[alive] = s.faces[f];
                    s.facePlanes[alive++] = s.facePlanes[f];
                }
            s.faces.resize(alive);
            s.facePlanes.resize(alive);
        }

        /// True when the triangles around a surface vertex lie in at least three distinct
        /// planes. A point inside a hull facet sees one plane, a point inside a hull edge two.
        /// Hull triangles are never degenerate: each was made from an edge and a point strictly
        /// above a face through that edge.
        bool isExtremeVertex(const std::vector<P3> &d, const HullScratch &s, const std::size_t *incident, std::size_t count)
        {
            std::array<std::size_t, 3> planes{};
            std::size_t planeCount = 0;
            for (std::size_t i = 0; i < count; ++i)
            {
                const Triangle &tri = s.faces[incident[i]];
                bool known = false;
                for (std::size_t k = 0; k < planeCount && !known; ++k)
                {
                    // The corners the two triangles share are on the plane already.
                    const Triangle &through = s.faces[planes[k]];
                    const OrientedPlane<3> &plane = s.facePlanes[planes[k]];
                    known = true;
                    for (std::size_t corner : tri)
                        if (known && std::find(through.begin(), through.end(), corner) == through.end())
                            known = plane.side(d[corner]) == CGAL::ZERO;
                }
                if (!known)
                {
                    planes[planeCount++] = incident[i];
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
                if (isExtremeVertex(d, s, s.incident.data() + s.incidentStart[v], count))
                    out.push_back(v);
                else
                    all = false;
            }
            return all;
        }

        /// The positions of the two ends of distinct collinear points `on` (at least two),
        /// ascending, by the axis they spread most on: along it their order is their order on
        /// the line, and the coordinates compare exactly.
        std::array<std::size_t, 2> lineEnds(const std::vector<P3> &pts, Span<const std::size_t> on)
        {
            int axis = 0;
            double widest = -1;
            for (int a = 0; a < 3; ++a)
            {
                double lo = pts[on[0]][a], hi = lo;
                for (const std::size_t k : on)
                {
                    lo = std::min(lo, pts[k][a]);
                    hi = std::max(hi, pts[k][a]);
                }
                if (hi - lo > widest)
                {
                    widest = hi - lo;
                    axis = a;
                }
            }
            std::size_t low = on[0], high = on[0];
            for (const std::size_t k : on)
            {
                if (pts[k][axis] < pts[low][axis])
                    low = k;
                if (pts[k][axis] > pts[high][axis])
                    high = k;
            }
            return {std::min(low, high), std::max(low, high)};
        }

        /// Extreme points of at most four points, ascending, into out, without the general
        /// path's basis search. Distinct points are all extreme except the inner ones of
        /// collinear sets; four that are not coplanar have no three collinear; four coplanar
        /// ones go through the monotone chain. Most groups of sparse scans' leaves are this
        /// small, many of them on a plane of a depth-quantized sensor.
        void smallExtremes(const std::vector<P3> &pts, HullScratch &s, std::vector<std::size_t> &out)
        {
            std::array<std::size_t, 4> first{};
            std::size_t m = 0;
            for (std::size_t i = 0; i < pts.size(); ++i)
            {
                bool repeated = false;
                for (std::size_t k = 0; k < m && !repeated; ++k)
                    repeated = pts[first[k]] == pts[i];
                if (!repeated)
                    first[m++] = i;
            }
            out.clear();
            if (m == 4 && orientation(pts[first[0]], pts[first[1]], pts[first[2]], pts[first[3]]) == CGAL::ZERO)
            {
                // A triangle among them: 0, 1 and 2 or 3, unless all lie on the line 0-1.
                const std::size_t third = !collinear(pts[first[0]], pts[first[1]], pts[first[2]])   ? first[2]
                                          : !collinear(pts[first[0]], pts[first[1]], pts[first[3]]) ? first[3]
                                                                                                    : pts.size();
                if (third == pts.size())
                {
                    const auto ends = lineEnds(pts, Span<const std::size_t>(first.data(), 4));
                    out.assign(ends.begin(), ends.end());
                    return;
                }
                planarExtremes(pts, first[0], first[1], third, s, out);
                std::sort(out.begin(), out.end());
                return;
            }
            if (m == 3 && collinear(pts[first[0]], pts[first[1]], pts[first[2]]))
            {
                const auto ends = lineEnds(pts, Span<const std::size_t>(first.data(), 3));
                out.assign(ends.begin(), ends.end());
                return;
            }
            out.assign(first.begin(), first.begin() + m);
        }

        /// extremePositions / hullSurface for 3D: extreme positions in pts, ascending, into out,
        /// and the surface over them when triangles is given.
        void hull3(const std::vector<P3> &pts, HullScratch &s, std::vector<std::size_t> &out, std::vector<Triangle> *triangles,
                   bool fanFlat = false)
        {
            out.clear();
            if (triangles != nullptr)
                triangles->clear();
            else if (pts.size() <= 4)
            {
                smallExtremes(pts, s, out);
                return;
            }
            const AffineBasis basis = affineBasis(pts, s);
            const auto &simplex = basis.simplex;
            if (basis.dimension <= 0)  // no point, or one point (and its copies)
                out.insert(out.end(), simplex.begin(), simplex.begin() + (basis.dimension + 1));
            else if (basis.dimension == 1)
            {
                // The ends among the axis extremes, compared exactly (the simplex's first edge
                // came from rounded distances).
                const auto ends = lineEnds(pts, Span<const std::size_t>(s.extremal));
                out.assign(ends.begin(), ends.end());
            }
            else if (basis.dimension == 2)
            {
                planarExtremes(pts, simplex[0], simplex[1], simplex[2], s, out);  // counter-clockwise
                if (triangles != nullptr && fanFlat)
                    for (std::size_t k = 1; k + 1 < out.size(); ++k)
                        triangles->push_back({out[0], out[k], out[k + 1]});
            }
            else
            {
                // The axis extremes (from affineBasis) span the points' box.
                AxisBox<3> box;
                for (std::size_t position : s.extremal)
                    box.add(pts[position]);
                quickHull3(pts, simplex, box, s);
                const bool allExtreme = extremeSurfaceVertices(pts, s, out);
                if (triangles != nullptr && allExtreme)
                    triangles->insert(triangles->end(), s.faces.begin(), s.faces.end());
                else if (triangles != nullptr)
                {
                    // Some surface vertices were not extreme: the hull of the extreme points alone
                    // has the same surface and only extreme vertices (no three of them are
                    // collinear, so no triangle is degenerate either). Rare, so fresh buffers.
                    std::vector<P3> extremePts;
                    for (std::size_t position : out)
                        extremePts.push_back(pts[position]);
                    HullScratch inner;
                    std::vector<std::size_t> innerOut;
                    std::vector<Triangle> innerTriangles;
                    hull3(extremePts, inner, innerOut, &innerTriangles);
                    for (const Triangle &t : innerTriangles)
                        triangles->push_back({out[t[0]], out[t[1]], out[t[2]]});
                }
            }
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
