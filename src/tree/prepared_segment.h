#pragma once
// PreparedSegment: a segment set up once for many box and point tests, for the tree's segment
// queries.

#include <algorithm>
#include <cmath>

namespace aoctomap::tree_detail
{
    /// A segment prepared for many box and point tests: the planners check every path step
    /// this way, so the divisions of the slab test and of the projection are done once.
    template <typename Vector>
    struct PreparedSegment
    {
        PreparedSegment(const Vector &from, const Vector &to)
          : a(from)
          , d(to - from)
        {
            length2 = d.squaredNorm();
            inverseLength2 = length2 > 0 ? 1.0 / length2 : 0.0;
            for (int axis = 0; axis < a.size(); ++axis)
                inverse[axis] = d[axis] != 0 ? 1.0 / d[axis] : 0.0;
            // The distance formulas round by a few ulps of the coordinates, not of the distance:
            // at r = 0 a point the exact test counts may come out a hair away from the segment.
            const double scale = std::max(a.cwiseAbs().maxCoeff(), to.cwiseAbs().maxCoeff());
            slack = scale * 1e-12 + 1e-300;
        }

        /// Whether the segment meets the closed box [lo, hi] (slab test), with products by the
        /// inverse direction for the quotients. A slab bound may differ from the quotient in
        /// its last bit, so callers give boxes a margin (they grow them anyway).
        bool meetsBox(const Vector &lo, const Vector &hi) const
        {
            double t0 = 0, t1 = 1;
            for (int axis = 0; axis < a.size(); ++axis)
            {
                if (d[axis] == 0)
                {
                    if (a[axis] < lo[axis] || a[axis] > hi[axis])
                        return false;
                    continue;
                }
                const double ta = (lo[axis] - a[axis]) * inverse[axis], tb = (hi[axis] - a[axis]) * inverse[axis];
                t0 = std::max(t0, std::min(ta, tb));
                t1 = std::min(t1, std::max(ta, tb));
                if (t0 > t1)
                    return false;
            }
            return true;
        }

        /// How much to grow a box before meetsBox so that rounding in the slab test never prunes
        /// a point at distance exactly r: a hair more than r, relative to the coordinates too.
        Vector growthFor(double r) const { return Vector::Constant(r * (1 + 1e-12) + slack); }

        /// Squared distance from p to the segment.
        double distanceSquared(const Vector &p) const
        {
            // A quotient, not a product by 1 / |d|^2: a point at distance exactly r must count.
            const double t = length2 > 0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
            return (a + t * d - p).squaredNorm();
        }

        /// Whether p lies within r (r2 = r * r) of the segment, exactly as distanceSquared(p) <= r2
        /// decides. The product by 1 / |d|^2 answers all but the points within a relative 1e-9
        /// of the radius, which take the quotient: the division was most of a point's test.
        bool within(const Vector &p, double r2) const
        {
            const double fast = approximateDistanceSquared(p);
            if (r2 > 0 && std::abs(fast - r2) > 1e-9 * r2)
                return fast < r2;
            return distanceSquared(p) <= r2;
        }

        /// The squared distance from p to the segment by the product: within a relative 1e-9 of
        /// distanceSquared, for bounds that keep a margin.
        double approximateDistanceSquared(const Vector &p) const
        {
            const double t = std::clamp((p - a).dot(d) * inverseLength2, 0.0, 1.0);
            return (a + t * d - p).squaredNorm();
        }

        Vector a, d, inverse;
        double length2, inverseLength2;
        /// An absolute bound (in metres) on the rounding of either distance formula, far above
        /// it: 1e-12 of the largest coordinate.
        double slack;
    };
}  // namespace aoctomap::tree_detail
