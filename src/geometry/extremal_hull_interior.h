#pragma once
// The interior of the hull of a few points (at most 2 D: the axis-extremal points of a set), for
// the downsampling's step 2 and for pruning before a hull. It is written here rather than asking
// CGAL for the hull: the supporting hyperplanes of 2 D points are found by trying every D of them
// (20 triples in 3D) with exact orientation predicates (exact_orientation.h), well under a
// microsecond where a general hull call costs several. Internal to aoctomap::cgal (it includes
// CGAL).

#include "exact_orientation.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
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

    /// The side of the hyperplane through h that p lies on.
    inline CGAL::Orientation side(const std::array<Kernel::Point_2, 2> &h, const Kernel::Point_2 &p)
    {
        return orientation(h[0], h[1], p);
    }
    inline CGAL::Orientation side(const std::array<Kernel::Point_3, 3> &h, const Kernel::Point_3 &p)
    {
        return orientation(h[0], h[1], h[2], p);
    }

    /// Positions in pts of the axis-extremal points: for each axis the point with the lowest and
    /// the one with the highest coordinate (the first on ties), without repeated coordinates.
    template <int D>
    void axisExtremalPositions(const std::vector<CgalPoint<D>> &pts, std::vector<std::size_t> &positions)
    {
        positions.clear();
        if (pts.empty())
            return;
        for (int axis = 0; axis < D; ++axis)
        {
            std::size_t low = 0, high = 0;
            for (std::size_t i = 1; i < pts.size(); ++i)
            {
                if (pts[i][axis] < pts[low][axis])
                    low = i;
                if (pts[i][axis] > pts[high][axis])
                    high = i;
            }
            for (std::size_t candidate : {low, high})
            {
                bool repeated = false;
                for (std::size_t known : positions)
                    repeated |= pts[known] == pts[candidate];
                if (!repeated)
                    positions.push_back(candidate);
            }
        }
    }

    /// The interior of conv(E) for at most 2 D distinct points E, as the intersection of the
    /// open halfspaces of its supporting hyperplanes through D points of E. Facet hyperplanes
    /// are among them, so the intersection is exactly the interior; a hyperplane that holds
    /// every point of E does not support a full-dimensional hull and is skipped, which leaves
    /// no halfspace, and so no interior, when E is flat.
    template <int D>
    class ExtremalHullInterior
    {
    public:
        explicit ExtremalHullInterior(const std::vector<CgalPoint<D>> &e)
        {
            const std::size_t n = e.size();
            // The plane through D points of E, tested against the other points of E.
            const auto tryPlane = [&](const std::array<CgalPoint<D>, D> &plane, const std::array<std::size_t, D> &on) {
                bool positive = false, negative = false;
                for (std::size_t k = 0; k < n; ++k)
                {
                    if (std::find(on.begin(), on.end(), k) != on.end())
                        continue;
                    const CGAL::Orientation s = side(plane, e[k]);
                    positive |= s == CGAL::POSITIVE;
                    negative |= s == CGAL::NEGATIVE;
                }
                if (positive != negative)
                {
                    planes_[count_] = plane;
                    inner_[count_] = positive ? CGAL::POSITIVE : CGAL::NEGATIVE;
                    ++count_;
                }
            };
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = i + 1; j < n; ++j)
                {
                    if constexpr (D == 2)
                        tryPlane({e[i], e[j]}, {i, j});
                    else
                        for (std::size_t k = j + 1; k < n; ++k)
                            tryPlane({e[i], e[j], e[k]}, {i, j, k});
                }
        }

        bool empty() const { return count_ == 0; }

        bool contains(const CgalPoint<D> &p) const
        {
            for (int k = 0; k < count_; ++k)
                if (side(planes_[k], p) != inner_[k])
                    return false;
            return count_ > 0;
        }

    private:
        // D-subsets of at most 2 D points: 6 pairs in 2D, 20 triples in 3D.
        static constexpr int kMaxPlanes = D == 2 ? 6 : 20;
        std::array<std::array<CgalPoint<D>, D>, kMaxPlanes> planes_;
        std::array<CGAL::Orientation, kMaxPlanes> inner_{};
        int count_ = 0;
    };

}  // namespace aoctomap::geometry_detail
