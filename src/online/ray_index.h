#pragma once
// RayIndex<D>: the rays of one scan binned by direction (azimuth in 2D; azimuth and elevation in
// 3D), with a pyramid of the longest ray per block of bins, so that "which rays could pass within
// a given angle of these directions, and how far do they reach" costs a few bins, not the scan.

#include "../tree/chunk_runner.h"
#include "aoctomap/detail/huge_page_allocator.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace aoctomap::online_detail
{
    /// The per-scan arrays: from the cached blocks of huge_page_allocator.h, so a scan's arrays
    /// reuse the last scan's memory. Through malloc, blocks of this size (a 28k-hit scan's rays
    /// are 0.7 MB) were mapped and unmapped as its thresholds moved, and in some runs their page
    /// faults tripled an update's time.
    template <typename T>
    using ScanArray = std::vector<T, detail::HugePageAllocator<T>>;

    /// An interval of directions: azimuth [azLo, azHi] (unwrapped, may pass +-pi) and, in 3D,
    /// elevation [elLo, elHi]; `all` stands for every direction.
    struct Directions
    {
        double azLo = 0, azHi = 0, elLo = 0, elHi = 0;
        bool all = false;
    };

    template <int D>
    class RayIndex
    {
    public:
        using Vector = Eigen::Matrix<double, D, 1>;

        /// The rays from origin to each hit, numbered in bin order (not the hits' order); hits at
        /// the origin make no ray. The rays are binned on the runner's threads; the index is the
        /// same for any thread count.
        RayIndex(const Vector &origin, const ScanArray<Vector> &hits, tree_detail::ChunkRunner &runner);

        const Vector &origin() const { return origin_; }
        std::size_t rayCount() const { return length_.size(); }
        const Vector &direction(std::uint32_t ray) const { return direction_[ray]; }
        double length(std::uint32_t ray) const { return length_[ray]; }

        /// Azimuth and elevation (0 in 2D) of a non-zero vector.
        static void angles(const Vector &v, double &azimuth, double &elevation);

        /// The directions within angle alpha (<= pi) of those of a box's points, seen from the
        /// origin; `all` when the box holds the origin or alpha reaches past a pole.
        Directions around(const Eigen::AlignedBox<double, D> &box, double alpha) const;
        /// The directions within alpha of one direction.
        Directions around(double azimuth, double elevation, double alpha) const;

        /// The longest ray whose direction lies in the bins covering `d` (0 when none).
        double longestIn(const Directions &d) const;
        /// Calls visit(ray) for each ray whose direction lies in the bins covering `d`, until visit
        /// returns true; returns whether one did.
        template <typename Visit>
        bool anyRayIn(const Directions &d, Visit &&visit) const
        {
            const BinRange r = binsOf(d, 0);
            for (int e = r.e0; e <= r.e1; ++e)
                for (int k = 0; k < r.aCount; ++k)
                {
                    const std::size_t bin = static_cast<std::size_t>(e) * static_cast<std::size_t>(azBins_) +
                                            static_cast<std::size_t>((r.a0 + k) & (azBins_ - 1));
                    for (std::uint32_t i = binStart_[bin]; i < binStart_[bin + 1]; ++i)
                        if (visit(i))
                            return true;
                }
            return false;
        }

    private:
        struct BinRange
        {
            int a0 = 0, aCount = 0, e0 = 0, e1 = 0;
        };
        /// The bins of pyramid level `level` (0: the finest) covering d.
        BinRange binsOf(const Directions &d, int level) const;
        std::size_t binOf(double azimuth, double elevation) const;

        Vector origin_;
        int azBins_ = 1, elBins_ = 1;  // powers of two; elBins_ = 1 in 2D
        ScanArray<Vector> direction_;
        ScanArray<double> length_;
        ScanArray<std::uint32_t> binStart_;      // the rays of bin b: binStart_[b] .. binStart_[b + 1] - 1
        std::vector<ScanArray<float>> longest_;  // per level: longest ray per block of bins
    };

    extern template class RayIndex<2>;
    extern template class RayIndex<3>;
}  // namespace aoctomap::online_detail
