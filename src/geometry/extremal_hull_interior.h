#pragma once
// The interior of the hull of a few points (at most 2 D: the axis-extremal points of a set), for
// the downsampling's step 2 and for pruning before a hull. It is written here rather than asking
// CGAL for the hull: the supporting hyperplanes of 2 D points are found by trying every D of them
// (20 triples in 3D) with exact orientation predicates (exact_orientation.h), well under a
// microsecond where a general hull call costs several. Internal to aoctomap::cgal (it includes
// CGAL).

#include "oriented_plane.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace aoctomap::geometry_detail
{
    template <int D>
    CgalPoint<D> toCgal(const Eigen::Matrix<double, D, 1> &p)
    {
        if constexpr (D == 2)
            return {p.x(), p.y()};
        else
            return {p.x(), p.y(), p.z()};
    }

    /// The coordinates by name: CGAL's indexed access is a switch.
    template <int D>
    std::array<double, D> coordinatesOf(const CgalPoint<D> &p)
    {
        if constexpr (D == 2)
            return {p.x(), p.y()};
        else
            return {p.x(), p.y(), p.z()};
    }

    /// Positions in pts of the axis-extremal points: for each axis the point with the lowest and
    /// the one with the highest coordinate (the first on ties), without repeated coordinates.
    /// With repeatSeen, it is set when a later point equals the lowest or highest in x so far:
    /// a sign, found at the cost of two comparisons a point, that pts repeats points.
    template <int D>
    void axisExtremalPositions(const std::vector<CgalPoint<D>> &pts, std::vector<std::size_t> &positions,
                               bool *repeatSeen = nullptr)
    {
        positions.clear();
        if (pts.empty())
            return;
        const auto coordinates = coordinatesOf<D>;
        std::array<std::size_t, 2 * D> extreme{};
        std::array<double, 2 * D> value{};
        const std::array<double, D> first = coordinates(pts[0]);
        for (int axis = 0; axis < D; ++axis)
            value[2 * axis] = value[2 * axis + 1] = first[axis];
        bool repeat = false;
        for (std::size_t i = 1; i < pts.size(); ++i)
        {
            const std::array<double, D> c = coordinates(pts[i]);
            if (repeatSeen != nullptr && (c[0] == value[0] || c[0] == value[1]))
                repeat |= pts[i] == pts[extreme[c[0] == value[0] ? 0 : 1]];
            for (int axis = 0; axis < D; ++axis)
            {
                if (c[axis] < value[2 * axis])
                {
                    value[2 * axis] = c[axis];
                    extreme[2 * axis] = i;
                }
                if (c[axis] > value[2 * axis + 1])
                {
                    value[2 * axis + 1] = c[axis];
                    extreme[2 * axis + 1] = i;
                }
            }
        }
        if (repeatSeen != nullptr)
            *repeatSeen = repeat;
        for (std::size_t candidate : extreme)
        {
            bool repeated = false;
            for (std::size_t known : positions)
                repeated |= pts[known] == pts[candidate];
            if (!repeated)
                positions.push_back(candidate);
        }
    }

    /// An axis-aligned box grown point by point, for OrientedPlane::boundBy.
    template <int D>
    struct AxisBox
    {
        std::array<double, D> lo, hi;

        AxisBox()
        {
            lo.fill(std::numeric_limits<double>::infinity());
            hi.fill(-std::numeric_limits<double>::infinity());
        }

        void add(const CgalPoint<D> &p)
        {
            const std::array<double, D> c = coordinatesOf<D>(p);
            for (int axis = 0; axis < D; ++axis)
            {
                lo[axis] = std::min(lo[axis], c[axis]);
                hi[axis] = std::max(hi[axis], c[axis]);
            }
        }

        bool holds(const CgalPoint<D> &p) const
        {
            const std::array<double, D> c = coordinatesOf<D>(p);
            bool inside = true;
            for (int axis = 0; axis < D; ++axis)
                inside &= c[axis] >= lo[axis] && c[axis] <= hi[axis];
            return inside;
        }

        /// The rounded sides, as boundBy wants them.
        std::array<double, D> extent() const
        {
            std::array<double, D> side;
            for (int axis = 0; axis < D; ++axis)
                side[axis] = hi[axis] - lo[axis];
            return side;
        }
    };

    /// The interior of conv(E) for at most 2 D distinct points E, as the intersection of the
    /// open halfspaces of its supporting hyperplanes through D points of E. Facet hyperplanes
    /// are among them, so the intersection is exactly the interior; a hyperplane that holds
    /// every point of E does not support a full-dimensional hull and is skipped, which leaves
    /// no halfspace, and so no interior, when E is flat.
    template <int D>
    class ExtremalHullInterior
    {
        // D-subsets of at most 2 D points: 6 pairs in 2D, 20 triples in 3D.
        static constexpr int kMaxPlanes = D == 2 ? 6 : 20;

    public:
        explicit ExtremalHullInterior(const std::vector<CgalPoint<D>> &e)
        {
            const std::size_t n = e.size();
            for (const CgalPoint<D> &p : e)
                box_.add(p);
            const std::array<double, D> extent = box_.extent();
            // Points of E on each kept plane, as bits: a D-subset of a kept plane's points spans
            // that plane again (E has coplanar points on flat or axis-aligned leaves).
            std::array<unsigned, kMaxPlanes> onPlane{};
            // The plane through D points of E, tested against the other points of E.
            const auto tryPlane = [&](const std::array<CgalPoint<D>, D> &through, unsigned on) {
                for (int k = 0; k < count_; ++k)
                    if ((onPlane[k] & on) == on)
                        return;
                const OrientedPlane<D> plane(through);
                bool positive = false, negative = false;
                for (std::size_t k = 0; k < n; ++k)
                {
                    if ((on >> k) & 1u)
                        continue;
                    const CGAL::Orientation s = plane.side(e[k]);
                    positive |= s == CGAL::POSITIVE;
                    negative |= s == CGAL::NEGATIVE;
                    if (s == CGAL::ZERO)
                        on |= 1u << k;
                }
                if (positive != negative)
                {
                    onPlane[count_] = on;
                    planes_[count_] = plane;
                    planes_[count_].boundBy(extent);
                    inner_[count_++] = positive ? CGAL::POSITIVE : CGAL::NEGATIVE;
                }
            };
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = i + 1; j < n; ++j)
                {
                    if constexpr (D == 2)
                        tryPlane({e[i], e[j]}, (1u << i) | (1u << j));
                    else
                        for (std::size_t k = j + 1; k < n; ++k)
                            tryPlane({e[i], e[j], e[k]}, (1u << i) | (1u << j) | (1u << k));
                }
        }

        bool empty() const { return count_ == 0; }

        /// Strictly inside. A point outside the box of E is outside conv(E), and the planes'
        /// box bound holds for the points in it.
        bool contains(const CgalPoint<D> &p) const
        {
            if (!box_.holds(p))
                return false;
            for (int k = 0; k < count_; ++k)
                if (planes_[k].side(p) != inner_[k])
                    return false;
            return count_ > 0;
        }

    private:
        std::array<OrientedPlane<D>, kMaxPlanes> planes_;
        std::array<CGAL::Orientation, kMaxPlanes> inner_{};
        AxisBox<D> box_;
        int count_ = 0;
    };

}  // namespace aoctomap::geometry_detail
