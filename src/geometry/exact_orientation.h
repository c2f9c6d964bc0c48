#pragma once
// Exact orientation predicates for the hulls, cheaper than CGAL's where inputs are degenerate.
//
// CGAL's filtered predicates (Epick) are exact, but when neither their floating-point filter nor
// interval arithmetic decides, which on scans is whenever points lie exactly on a plane or a line
// (depth-quantized sensors, grid-aligned surfaces), they fall back to multi-precision arithmetic
// (Mpzf): about 40% of the hull downsampling's time on room_scan1 and octomap_scan.dat. These
// predicates decide in steps, each exact where it answers:
//  1. a floating-point filter: the determinant of the differences in doubles against an error
//     bound (Shewchuk's stage A, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
//     Geometric Predicates", 1997, bounded through the largest difference per axis); a zero axis
//     or a repeated point gives zero;
//  2. when every coordinate difference is exact in double (Sterbenz: the points of one leaf are
//     close together) and all of them are integer multiples of one power of two spanning at
//     most 61 bits, the determinant in integers (128 bits in 2D, 192 in 3D);
//  3. CGAL's interval arithmetic;
//  4. otherwise CGAL's own predicate.
// Signs follow CGAL: orientation(p, q, r) is the sign of det[q - p, r - p], orientation(p, q, r,
// s) that of det[q - p, r - p, s - p].

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace aoctomap::geometry_detail
{
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

    template <int D>
    using CgalPoint = std::conditional_t<D == 2, Kernel::Point_2, Kernel::Point_3>;

    namespace exact_detail
    {
        __extension__ typedef __int128 Int128;
        __extension__ typedef unsigned __int128 UInt128;

        // The filters' error bounds. Shewchuk's stage-A bound is (3 + 16 eps) eps times the
        // permanent in 2D, (7 + 56 eps) eps in 3D; each term of the permanent is a product of one
        // difference per axis, so it is at most 2 (2D) or 6 (3D) times the product of the axes'
        // largest differences. The constants round those up with room for the rounding of the
        // bound itself, and kUnderflowSlack covers products that are subnormal.
        constexpr double kBound2 = 6.67e-16;  // 2 (3 + 16 eps) eps = 6.6613e-16
        constexpr double kBound3 = 4.67e-15;  // 6 (7 + 56 eps) eps = 4.6629e-15
        constexpr double kUnderflowSlack = 0x1p-800;
        constexpr double kLargestFiltered = 0x1p250;  // no product overflows

        /// a - b into difference; false when it was rounded (Knuth's two-sum error term).
        inline bool exactDifference(double a, double b, double &difference)
        {
            difference = a - b;
            const double bVirtual = a - difference;
            const double aVirtual = difference + bVirtual;
            return (a - aVirtual) + (bVirtual - b) == 0.0;
        }

        /// A finite double as magnitude * 2^exponent, magnitude an integer below 2^53.
        struct Decomposed
        {
            std::uint64_t magnitude;
            int exponent;
            bool negative;
        };

        inline Decomposed decompose(double v)
        {
            const auto bits = std::bit_cast<std::uint64_t>(v);
            const int biased = static_cast<int>((bits >> 52) & 0x7ff);
            std::uint64_t magnitude = bits & ((std::uint64_t{1} << 52) - 1);
            if (biased != 0)
                magnitude |= std::uint64_t{1} << 52;
            return {magnitude, biased == 0 ? -1074 : biased - 1075, (bits >> 63) != 0};
        }

        /// The differences as integers of one scale into out, when every one is a multiple of a
        /// power of two 2^e with |v| / 2^e < 2^61.
        template <int N>
        bool toIntegers(const double (&v)[N], std::int64_t (&out)[N])
        {
            Decomposed parts[N];
            int low = 1 << 20, high = -(1 << 20);
            for (int i = 0; i < N; ++i)
            {
                parts[i] = decompose(v[i]);
                if (parts[i].magnitude != 0)
                {
                    low = std::min(low, parts[i].exponent + std::countr_zero(parts[i].magnitude));
                    high = std::max(high, parts[i].exponent + 63 - std::countl_zero(parts[i].magnitude));
                }
            }
            if (high - low > 60)
                return false;
            for (int i = 0; i < N; ++i)
            {
                // Nonzero magnitudes shift by -52..60 (their low bits are zeros); zero stays zero.
                const int shift = parts[i].exponent - low;
                const std::uint64_t magnitude = parts[i].magnitude == 0 ? 0
                                                : shift >= 0            ? parts[i].magnitude << shift
                                                                        : parts[i].magnitude >> -shift;
                out[i] = parts[i].negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
            }
            return true;
        }

        template <typename T>
        CGAL::Orientation signOf(T v)
        {
            return v > T(0) ? CGAL::POSITIVE : v < T(0) ? CGAL::NEGATIVE : CGAL::ZERO;
        }

        /// A 192-bit two's-complement integer, enough for a 3x3 determinant of 62-bit entries.
        struct Int192
        {
            std::uint64_t low = 0, middle = 0, high = 0;

            /// minor * factor, where |minor| < 2^126 and |factor| < 2^62.
            static Int192 product(Int128 minor, std::int64_t factor)
            {
                const bool negative = (minor < 0) != (factor < 0);
                const UInt128 m = minor < 0 ? -static_cast<UInt128>(minor) : static_cast<UInt128>(minor);
                const std::uint64_t f = factor < 0 ? -static_cast<std::uint64_t>(factor) : static_cast<std::uint64_t>(factor);
                const UInt128 lowPart = static_cast<UInt128>(static_cast<std::uint64_t>(m)) * f;
                const UInt128 highPart = static_cast<UInt128>(static_cast<std::uint64_t>(m >> 64)) * f;
                Int192 r;
                r.low = static_cast<std::uint64_t>(lowPart);
                const UInt128 middle = (lowPart >> 64) + static_cast<std::uint64_t>(highPart);
                r.middle = static_cast<std::uint64_t>(middle);
                r.high = static_cast<std::uint64_t>(highPart >> 64) + static_cast<std::uint64_t>(middle >> 64);
                return negative ? r.negated() : r;
            }

            Int192 negated() const
            {
                Int192 r{~low, ~middle, ~high};
                return r + Int192{1, 0, 0};
            }

            Int192 operator+(const Int192 &o) const
            {
                Int192 r;
                const UInt128 l = static_cast<UInt128>(low) + o.low;
                r.low = static_cast<std::uint64_t>(l);
                const UInt128 m = static_cast<UInt128>(middle) + o.middle + static_cast<std::uint64_t>(l >> 64);
                r.middle = static_cast<std::uint64_t>(m);
                r.high = high + o.high + static_cast<std::uint64_t>(m >> 64);
                return r;
            }

            CGAL::Orientation sign() const
            {
                if (static_cast<std::int64_t>(high) < 0)
                    return CGAL::NEGATIVE;
                return (low | middle | high) != 0 ? CGAL::POSITIVE : CGAL::ZERO;
            }
        };

        /// The D + 1 points of an orientation test: p, then the others.
        template <int D>
        using Points = std::array<const CgalPoint<D> *, D + 1>;

        /// The rows of the determinant: the others' differences from p, rounded, row by row.
        template <int D>
        [[gnu::always_inline]] inline void differences(const Points<D> &pts, double (&d)[D * D])
        {
            // By name, not operator[]: CGAL's indexed access is a switch, and this is the hot path.
            const auto &p = *pts[0];
            for (int row = 0; row < D; ++row)
            {
                const auto &q = *pts[row + 1];
                d[row * D] = q.x() - p.x();
                d[row * D + 1] = q.y() - p.y();
                if constexpr (D == 3)
                    d[row * D + 2] = q.z() - p.z();
            }
        }

        /// The same differences, each exact or the result false.
        template <int D>
        bool exactDifferences(const Points<D> &pts, double (&d)[D * D])
        {
            bool exact = true;
            for (int row = 0; row < D; ++row)
                for (int axis = 0; axis < D; ++axis)
                    exact &= exactDifference((*pts[row + 1])[axis], (*pts[0])[axis], d[row * D + axis]);
            return exact;
        }

        /// The determinant of the rows d, in doubles (the formula the filter's bound is for).
        template <int D>
        [[gnu::always_inline]] inline double determinant(const double (&d)[D * D])
        {
            if constexpr (D == 2)
                return d[0] * d[3] - d[1] * d[2];
            else
                return d[0] * (d[4] * d[8] - d[5] * d[7]) + d[1] * (d[5] * d[6] - d[3] * d[8]) +
                       d[2] * (d[3] * d[7] - d[4] * d[6]);
        }

        /// The sign of the determinant of rounded differences when the filter decides. A zero
        /// axis (all points on a line or plane x = c, y = c or z = c) decides too.
        template <int D>
        [[gnu::always_inline]] inline bool filteredSign(const double (&d)[D * D], CGAL::Orientation &sign)
        {
            // Per axis the largest difference; the bound is the constant times their product.
            double product, widest;
            if constexpr (D == 2)
            {
                const double mx = std::max(std::abs(d[0]), std::abs(d[2])), my = std::max(std::abs(d[1]), std::abs(d[3]));
                product = kBound2 * mx * my;
                widest = std::max(mx, my);
                if (mx == 0.0 || my == 0.0)
                {
                    sign = CGAL::ZERO;
                    return true;
                }
            }
            else
            {
                const double mx = std::max({std::abs(d[0]), std::abs(d[3]), std::abs(d[6])});
                const double my = std::max({std::abs(d[1]), std::abs(d[4]), std::abs(d[7])});
                const double mz = std::max({std::abs(d[2]), std::abs(d[5]), std::abs(d[8])});
                product = kBound3 * mx * my * mz;
                widest = std::max({mx, my, mz});
                if (mx == 0.0 || my == 0.0 || mz == 0.0)
                {
                    sign = CGAL::ZERO;
                    return true;
                }
            }
            const double det = determinant<D>(d);
            if (!(widest <= kLargestFiltered && std::abs(det) > product + kUnderflowSlack))
                return false;
            sign = signOf(det);
            return true;
        }

        /// The sign of the determinant of exact differences, when they fit the integers.
        template <int D>
        bool integerSign(const double (&d)[D * D], CGAL::Orientation &sign)
        {
            std::int64_t n[D * D];
            if (!toIntegers(d, n))
                return false;
            const auto minor = [&](int a, int b, int c, int e) {
                return static_cast<Int128>(n[a]) * n[b] - static_cast<Int128>(n[c]) * n[e];
            };
            if constexpr (D == 2)
                sign = signOf(minor(0, 3, 1, 2));
            else
                sign = (Int192::product(minor(4, 8, 5, 7), n[0]) + Int192::product(minor(5, 6, 3, 8), n[1]) +
                        Int192::product(minor(3, 7, 4, 6), n[2]))
                           .sign();
            return true;
        }

        /// CGAL's orientation of the points in interval arithmetic, uncertain where it cannot tell.
        template <int D>
        CGAL::Uncertain<CGAL::Orientation> intervalOrientation(const Points<D> &pts)
        {
            const CGAL::Protect_FPU_rounding<true> upward;
            using I = CGAL::Interval_nt<false>;
            const auto &p = *pts[0], &q = *pts[1], &r = *pts[2];
            if constexpr (D == 2)
                return CGAL::orientationC2(I(p.x()), I(p.y()), I(q.x()), I(q.y()), I(r.x()), I(r.y()));
            else
            {
                const auto &s = *pts[3];
                return CGAL::orientationC3(I(p.x()), I(p.y()), I(p.z()), I(q.x()), I(q.y()), I(q.z()), I(r.x()), I(r.y()),
                                           I(r.z()), I(s.x()), I(s.y()), I(s.z()));
            }
        }

        /// Steps 1 (repeated points) to 4, out of line: the filter decides most calls.
        template <int D>
        [[gnu::noinline]] CGAL::Orientation exactOrientation(const Points<D> &pts)
        {
            for (int a = 0; a < D + 1; ++a)
                for (int b = a + 1; b < D + 1; ++b)
                    if (*pts[a] == *pts[b])
                        return CGAL::ZERO;  // a repeated point, as in a plane tested against its own points
            // Integers before intervals: what reaches here is mostly exactly degenerate (points on
            // a plane), which intervals cannot decide, and switching the rounding mode costs more
            // than the integer determinant.
            double d[D * D];
            CGAL::Orientation sign;
            if (exactDifferences<D>(pts, d) && integerSign<D>(d, sign))
                return sign;
            const CGAL::Uncertain<CGAL::Orientation> bounded = intervalOrientation<D>(pts);
            if (CGAL::is_certain(bounded))
                return CGAL::get_certain(bounded);
            if constexpr (D == 2)
                return CGAL::orientation(*pts[0], *pts[1], *pts[2]);
            else
                return CGAL::orientation(*pts[0], *pts[1], *pts[2], *pts[3]);
        }

        /// The filter inline, the rest out of line.
        template <int D>
        [[gnu::always_inline]] inline CGAL::Orientation orientationOf(const Points<D> &pts)
        {
            double d[D * D];
            differences<D>(pts, d);
            CGAL::Orientation sign;
            if (filteredSign<D>(d, sign))
                return sign;
            return exactOrientation<D>(pts);
        }
    }  // namespace exact_detail

    inline CGAL::Orientation orientation(const Kernel::Point_2 &p, const Kernel::Point_2 &q, const Kernel::Point_2 &r)
    {
        return exact_detail::orientationOf<2>({&p, &q, &r});
    }

    inline CGAL::Orientation orientation(const Kernel::Point_3 &p, const Kernel::Point_3 &q, const Kernel::Point_3 &r,
                                         const Kernel::Point_3 &s)
    {
        return exact_detail::orientationOf<3>({&p, &q, &r, &s});
    }

    inline bool coplanar(const Kernel::Point_3 &p, const Kernel::Point_3 &q, const Kernel::Point_3 &r, const Kernel::Point_3 &s)
    {
        return orientation(p, q, r, s) == CGAL::ZERO;
    }

    /// Whether three points are on one line: the cross product of q - p and r - p is zero, each
    /// of its components (a 2D orientation of a projection) decided as orientation() decides.
    inline bool collinear(const Kernel::Point_3 &p, const Kernel::Point_3 &q, const Kernel::Point_3 &r)
    {
        const auto project = [](const Kernel::Point_3 &a, int first, int second) {
            return Kernel::Point_2(a[first], a[second]);
        };
        for (const auto &[first, second] : {std::pair{0, 1}, std::pair{1, 2}, std::pair{2, 0}})
            if (orientation(project(p, first, second), project(q, first, second), project(r, first, second)) != CGAL::ZERO)
                return false;
        return true;
    }

    inline bool collinear(const Kernel::Point_2 &p, const Kernel::Point_2 &q, const Kernel::Point_2 &r)
    {
        return orientation(p, q, r) == CGAL::ZERO;
    }
}  // namespace aoctomap::geometry_detail
