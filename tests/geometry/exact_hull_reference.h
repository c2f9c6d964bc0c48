#pragma once
// Exact brute-force convex-hull geometry on small-integer coordinates (exact in doubles), the
// independent reference of the hull tests: by Carathéodory a point is not a hull vertex iff it
// lies in the closed triangle (2D) or tetrahedron (3D) of three or four other points, degenerate
// simplices (segments, triangles) included.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace aoctomap::test::exact
{
    // Products of three coordinate differences overflow 64 bits once coordinates pass 2^20.
    __extension__ typedef __int128 Wide;

    using V2 = Eigen::Vector2d;
    using V3 = Eigen::Vector3d;

    struct I2
    {
        Wide x, y;
    };
    struct I3
    {
        Wide x, y, z;
    };

    inline I2 exact(const V2 &p)
    {
        return {static_cast<Wide>(p.x()), static_cast<Wide>(p.y())};
    }
    inline I3 exact(const V3 &p)
    {
        return {static_cast<Wide>(p.x()), static_cast<Wide>(p.y()), static_cast<Wide>(p.z())};
    }

    inline I2 operator-(const I2 &a, const I2 &b)
    {
        return {a.x - b.x, a.y - b.y};
    }
    inline I3 operator-(const I3 &a, const I3 &b)
    {
        return {a.x - b.x, a.y - b.y, a.z - b.z};
    }
    inline bool operator==(const I2 &a, const I2 &b)
    {
        return a.x == b.x && a.y == b.y;
    }
    inline bool operator==(const I3 &a, const I3 &b)
    {
        return a.x == b.x && a.y == b.y && a.z == b.z;
    }
    inline Wide dot(const I2 &a, const I2 &b)
    {
        return a.x * b.x + a.y * b.y;
    }
    inline Wide dot(const I3 &a, const I3 &b)
    {
        return a.x * b.x + a.y * b.y + a.z * b.z;
    }
    inline Wide cross(const I2 &a, const I2 &b)
    {
        return a.x * b.y - a.y * b.x;
    }
    inline I3 cross(const I3 &a, const I3 &b)
    {
        return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    }
    inline bool isZero(const I3 &a)
    {
        return a.x == 0 && a.y == 0 && a.z == 0;
    }
    inline int sign(Wide v)
    {
        return (v > 0) - (v < 0);
    }

    /// Sign of det[b - a, c - a, d - a]: positive when d is on the side the right-hand normal of
    /// the triangle abc points to.
    inline int orientation(const I3 &a, const I3 &b, const I3 &c, const I3 &d)
    {
        return sign(dot(cross(b - a, c - a), d - a));
    }

    // Closed simplices in 2D.
    inline bool inSegment(const I2 &p, const I2 &a, const I2 &b)
    {
        return cross(b - a, p - a) == 0 && dot(p - a, p - b) <= 0;
    }
    inline bool inTriangle(const I2 &p, const I2 &a, const I2 &b, const I2 &c)
    {
        const int o = sign(cross(b - a, c - a));
        if (o == 0)
            return inSegment(p, a, b) || inSegment(p, b, c) || inSegment(p, a, c);
        return sign(cross(b - a, p - a)) * o >= 0 && sign(cross(c - b, p - b)) * o >= 0 && sign(cross(a - c, p - c)) * o >= 0;
    }

    // Closed simplices in 3D; a degenerate simplex is the union of its facets (Carathéodory in the
    // lower-dimensional span).
    inline bool inSegment(const I3 &p, const I3 &a, const I3 &b)
    {
        return isZero(cross(b - a, p - a)) && dot(p - a, p - b) <= 0;
    }
    inline bool inTriangle(const I3 &p, const I3 &a, const I3 &b, const I3 &c)
    {
        const I3 n = cross(b - a, c - a);
        if (isZero(n))
            return inSegment(p, a, b) || inSegment(p, b, c) || inSegment(p, a, c);
        if (dot(n, p - a) != 0)
            return false;
        return dot(cross(b - a, p - a), n) >= 0 && dot(cross(c - b, p - b), n) >= 0 && dot(cross(a - c, p - c), n) >= 0;
    }
    inline bool inTetrahedron(const I3 &p, const I3 &a, const I3 &b, const I3 &c, const I3 &d)
    {
        const int o = orientation(a, b, c, d);
        if (o == 0)
            return inTriangle(p, a, b, c) || inTriangle(p, a, b, d) || inTriangle(p, a, c, d) || inTriangle(p, b, c, d);
        return orientation(p, b, c, d) * o >= 0 && orientation(a, p, c, d) * o >= 0 && orientation(a, b, p, d) * o >= 0 &&
               orientation(a, b, c, p) * o >= 0;
    }

    /// Hull vertices by definition: the lowest index of its coordinates, and not in the closed
    /// simplex of any 3 (2D) or 4 (3D) points with other coordinates, repeats allowed so that
    /// segments and triangles are tried too.
    inline std::vector<std::size_t> bruteForceVertices(const std::vector<V2> &points)
    {
        std::vector<I2> p;
        for (const V2 &q : points)
            p.push_back(exact(q));
        std::vector<std::size_t> result;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            bool vertex = true;
            std::vector<std::size_t> others;
            for (std::size_t j = 0; j < p.size() && vertex; ++j)
            {
                if (p[j] == p[i])
                    vertex = j >= i;
                else
                    others.push_back(j);
            }
            const std::size_t m = others.size();
            for (std::size_t a = 0; a < m && vertex; ++a)
                for (std::size_t b = a; b < m && vertex; ++b)
                    for (std::size_t c = b; c < m && vertex; ++c)
                        vertex = !inTriangle(p[i], p[others[a]], p[others[b]], p[others[c]]);
            if (vertex)
                result.push_back(i);
        }
        return result;
    }

    inline std::vector<std::size_t> bruteForceVertices(const std::vector<V3> &points)
    {
        std::vector<I3> p;
        for (const V3 &q : points)
            p.push_back(exact(q));
        std::vector<std::size_t> result;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            bool vertex = true;
            std::vector<std::size_t> others;
            for (std::size_t j = 0; j < p.size() && vertex; ++j)
            {
                if (p[j] == p[i])
                    vertex = j >= i;
                else
                    others.push_back(j);
            }
            const std::size_t m = others.size();
            for (std::size_t a = 0; a < m && vertex; ++a)
                for (std::size_t b = a; b < m && vertex; ++b)
                    for (std::size_t c = b; c < m && vertex; ++c)
                        for (std::size_t d = c; d < m && vertex; ++d)
                            vertex = !inTetrahedron(p[i], p[others[a]], p[others[b]], p[others[c]], p[others[d]]);
            if (vertex)
                result.push_back(i);
        }
        return result;
    }

    /// True when the points span 3D (some four are not coplanar).
    inline bool spans3d(const std::vector<V3> &points)
    {
        std::vector<I3> p;
        for (const V3 &q : points)
            p.push_back(exact(q));
        for (std::size_t a = 0; a < p.size(); ++a)
            for (std::size_t b = a + 1; b < p.size(); ++b)
                for (std::size_t c = b + 1; c < p.size(); ++c)
                {
                    if (isZero(cross(p[b] - p[a], p[c] - p[a])))
                        continue;
                    for (std::size_t d = c + 1; d < p.size(); ++d)
                        if (orientation(p[a], p[b], p[c], p[d]) != 0)
                            return true;
                }
        return false;
    }

}  // namespace aoctomap::test::exact
