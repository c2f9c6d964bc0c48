#pragma once
// A hyperplane through D points, prepared for many side tests: orientation(h[0], .., h[D-1], q)
// for a stream of points q, exactly as exact_orientation.h decides it, at the cost of a dot
// product where the filter decides.
//
// The determinant det[h1 - h0, .., q - h0] is evaluated as (q - h0) . n with n the cofactors of
// the other rows (the cross product of h1 - h0 and h2 - h0 in 3D), computed once. Each term is a
// rounded difference times a rounded 2 x 2 minor (3D) or difference (2D) of rounded differences:
// the form of Shewchuk's stage-A filter, with the expansion along the last row instead of a
// column, so his bounds hold with his permanent, (|q - h0|) . m, m the matching sums of absolute
// products ((7 + 56 eps) eps in 3D, (3 + 16 eps) eps in 2D; the constants below round up). A
// result the filter cannot tell (near the plane, subnormal or overflowing products, which give
// NaN or infinity and fail the comparison) goes to orientation().
//
// A plane whose points and queries all lie in one box (a hull's faces and the hull's points) can
// take that box's bound once (boundBy): rounding is monotone, so each |q - h0| coordinate is at
// most the rounded side of the box, and the permanent at the box's sides bounds every query's.
// A query far from the plane is then decided by a dot product and one comparison; the per-query
// bound still decides the rest.

#include "exact_orientation.h"

#include <array>
#include <cmath>
#include <limits>

namespace aoctomap::geometry_detail
{
    template <int D>
    class OrientedPlane
    {
    public:
        /// A placeholder to assign to, left uninitialised: arrays of planes are made per leaf,
        /// and zeroing each plane cost more than building the ones used.
        OrientedPlane() = default;

        explicit OrientedPlane(const std::array<CgalPoint<D>, D> &through)
          : through_(through)
          , boxBound_(std::numeric_limits<double>::infinity())
        {
            const CgalPoint<D> &o = through[0];
            if constexpr (D == 2)
            {
                const double bx = through[1].x() - o.x(), by = through[1].y() - o.y();
                // det[b, q] = b.x q.y - b.y q.x
                normal_ = {-by, bx};
                weight_ = {std::abs(by), std::abs(bx)};
            }
            else
            {
                const double bx = through[1].x() - o.x(), by = through[1].y() - o.y(), bz = through[1].z() - o.z();
                const double cx = through[2].x() - o.x(), cy = through[2].y() - o.y(), cz = through[2].z() - o.z();
                // det[b, c, q] = q . (b x c)
                const double yz = by * cz, zy = bz * cy, zx = bz * cx, xz = bx * cz, xy = bx * cy, yx = by * cx;
                normal_ = {yz - zy, zx - xz, xy - yx};
                weight_ = {std::abs(yz) + std::abs(zy), std::abs(zx) + std::abs(xz), std::abs(xy) + std::abs(yx)};
            }
        }

        /// Promises that the plane's points and every q asked about lie in an axis-aligned box
        /// whose sides are extent, each the rounded difference of the box's bounds on that axis
        /// (see the top of the file).
        void boundBy(const std::array<double, D> &extent) { boxBound_ = filterBound(extent); }

        /// orientation(through..., q), exact; height is det in doubles (its sign may be wrong
        /// where the filter did not decide), for ranking points by distance.
        CGAL::Orientation side(const CgalPoint<D> &q, double &height) const
        {
            const std::array<double, D> v = offset(q);
            height = dot(v);
            // Infinite until boundBy, and NaN fails both: then the per-query bound decides.
            if (height > boxBound_)
                return CGAL::POSITIVE;
            if (height < -boxBound_)
                return CGAL::NEGATIVE;
            std::array<double, D> magnitude;
            for (int axis = 0; axis < D; ++axis)
                magnitude[axis] = std::abs(v[axis]);
            const double bound = filterBound(magnitude);
            if (height > bound)
                return CGAL::POSITIVE;
            if (height < -bound)
                return CGAL::NEGATIVE;
            return exactSide(q);
        }

        /// The determinant in doubles alone: a distance to the plane times a fixed factor, up to
        /// rounding.
        double height(const CgalPoint<D> &q) const { return dot(offset(q)); }

        CGAL::Orientation side(const CgalPoint<D> &q) const
        {
            double height;
            return side(q, height);
        }

    private:
        static constexpr double kBound = D == 2 ? 3.34e-16 : 7.78e-16;  // 3.3307e-16, 7.7716e-16

        /// The filter's bound for offsets of at most these magnitudes: kBound times the
        /// permanent. One formula for the box and for a query, so that rounding, monotone in each
        /// term, keeps the box's bound above every query's.
        double filterBound(const std::array<double, D> &magnitude) const
        {
            double permanent = 0;
            for (int axis = 0; axis < D; ++axis)
                permanent += magnitude[axis] * weight_[axis];
            return kBound * permanent + exact_detail::kUnderflowSlack;
        }

        /// q - through[0], the row the determinant is expanded along.
        std::array<double, D> offset(const CgalPoint<D> &q) const
        {
            const CgalPoint<D> &o = through_[0];
            if constexpr (D == 2)
                return {q.x() - o.x(), q.y() - o.y()};
            else
                return {q.x() - o.x(), q.y() - o.y(), q.z() - o.z()};
        }

        /// The determinant in the order the filter's bound is for: ((v0 n0 + v1 n1) + v2 n2).
        double dot(const std::array<double, D> &v) const
        {
            double sum = v[0] * normal_[0];
            for (int axis = 1; axis < D; ++axis)
                sum += v[axis] * normal_[axis];
            return sum;
        }

        [[gnu::noinline]] CGAL::Orientation exactSide(const CgalPoint<D> &q) const
        {
            // Mostly a copy of a point the plane goes through (scans repeat points).
            for (const CgalPoint<D> &p : through_)
                if (p == q)
                    return CGAL::ZERO;
            if constexpr (D == 2)
                return orientation(through_[0], through_[1], q);
            else
                return orientation(through_[0], through_[1], through_[2], q);
        }

        std::array<CgalPoint<D>, D> through_;
        std::array<double, D> normal_, weight_;
        double boxBound_;
    };
}  // namespace aoctomap::geometry_detail
