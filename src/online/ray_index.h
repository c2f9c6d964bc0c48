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

    /// atan2(y, x) to within kApproxAtan2Error radians (at +-pi either sign may come), about 4x
    /// faster than std::atan2: x P(x^2) on [0, 1], P of degree 6 fitted here for the least
    /// largest error (2.5e-7), and the octant's symmetries. For direction bounds, widened by
    /// the error so they stay conservative.
    inline double approxAtan2(double y, double x)
    {
        constexpr double kHalfPi = 1.57079632679489661923, kPi = 3.14159265358979323846;
        const double ax = std::abs(x), ay = std::abs(y);
        const double hi = std::max(ax, ay), lo = std::min(ax, ay);
        const double r = hi > 0 ? lo / hi : 0, r2 = r * r;
        double a = r * (0.9999961125447201 +
                        r2 * (-0.33317368832422856 +
                              r2 * (0.19807813842126037 +
                                    r2 * (-0.13233319412781902 +
                                          r2 * (0.0796231018651419 + r2 * (-0.03360365076903936 + r2 * 0.006811591067641311))))));
        if (ay > ax)
            a = kHalfPi - a;
        if (std::signbit(x))  // as std::atan2 takes -0: atan2(0, -0) is pi
            a = kPi - a;
        return std::copysign(a, y);
    }
    constexpr double kApproxAtan2Error = 1e-6;

    /// Bounds for the direction intervals, which need only be wide enough, at a few products
    /// each: std::asin, std::sin and std::cos took 8% of the clearing walk's instructions.
    /// asin x <= x + (pi/2 - 1) x^3 on [0, 1]: equal at both ends, and the difference is convex,
    /// then concave in between, so never negative.
    inline double asinAbove(double x)
    {
        return x + (1.57079632679489661923 - 1) * x * x * x;
    }
    /// cos x >= 1 - x^2/2 + x^4/24 - x^6/720 on [0, pi/2]: the series cut after a negative term
    /// (the remainder's cos xi x^8 / 8! is not negative there).
    inline double cosBelow(double x)
    {
        const double x2 = x * x;
        return 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30));
    }

    template <int D>
    class RayIndex
    {
    public:
        using Vector = Eigen::Matrix<double, D, 1>;

        /// The rays from origin to each hit, numbered in bin order (not the hits' order), longest
        /// first within a bin; hits at the origin make no ray. The rays are binned on the runner's
        /// threads; the index is the same for any thread count.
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
        /// Calls visit(ray) for each ray of at least `minLength` whose direction lies in the bins
        /// covering `d`, until visit returns true; returns whether one did. A bin's rays come
        /// longest first, so the shorter ones cost nothing, and a bin whose longest ray is
        /// shorter is skipped whole.
        template <typename Visit>
        bool anyRayIn(const Directions &d, double minLength, Visit &&visit) const
        {
            const BinRange r = binsOf(d, 0);
            const ScanArray<float> &longest = longest_.front();
            for (int e = r.e0; e <= r.e1; ++e)
                for (int k = 0; k < r.aCount; ++k)
                {
                    const std::size_t bin = static_cast<std::size_t>(e) * static_cast<std::size_t>(azBins_) +
                                            static_cast<std::size_t>((r.a0 + k) & (azBins_ - 1));
                    if (longest[bin] < minLength)
                        continue;
                    for (std::uint32_t i = binStart_[bin]; i < binStart_[bin + 1] && length_[i] >= minLength; ++i)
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
        /// Orders the rays begin .. end - 1 (one bin) by length, longest first, stably.
        void sortLongestFirst(std::uint32_t begin, std::uint32_t end);

        Vector origin_;
        int azBins_ = 1, elBins_ = 1;  // azBins_ a power of two; elBins_ = 1 in 2D
        // Elevation row e holds [elLo_ + e / elScale_, elLo_ + (e + 1) / elScale_): the rows of
        // the band the rays cover.
        double elLo_ = -1.57079632679489661923, elScale_ = 1 / 3.14159265358979323846;
        ScanArray<Vector> direction_;
        ScanArray<double> length_;
        ScanArray<std::uint32_t> binStart_;      // the rays of bin b: binStart_[b] .. binStart_[b + 1] - 1
        std::vector<ScanArray<float>> longest_;  // per level: longest ray per block of bins
    };

    extern template class RayIndex<2>;
    extern template class RayIndex<3>;
}  // namespace aoctomap::online_detail
