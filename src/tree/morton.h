#pragma once
// Internal: Morton (Z-order) keys. Bit `axis` of each D-bit group is that axis's bit, so the
// top D bits below a node's prefix name its child (child digit bit a set = upper half on axis a).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace aoctomap::tree_detail
{
    /// kSpread<D>[b]: the 8 bits of b moved to bits 0, D, 2D, ... (one byte of one coordinate's
    /// share of a key). A table look-up per byte costs a fraction of the usual chain of dependent
    /// shift-and-mask steps, and key computation is the build's dearest per-point work.
    template <int D>
    inline constexpr std::array<std::uint32_t, 256> kSpread = [] {
        std::array<std::uint32_t, 256> table{};
        for (std::uint32_t b = 0; b < 256; ++b)
            for (int bit = 0; bit < 8; ++bit)
                table[b] |= ((b >> bit) & 1u) << (D * bit);
        return table;
    }();

    /// Interleaves the low `bits` bits of each q[axis] (the rest must be 0): bit `axis` of each
    /// D-bit group of the result is that axis's bit.
    template <int D>
    std::uint64_t interleaveLow(const std::array<std::uint32_t, D> &q, int bits)
    {
        std::uint64_t key = 0;
        for (int byte = 0; 8 * byte < bits; ++byte)
        {
            std::uint64_t group = 0;
            for (int axis = 0; axis < D; ++axis)
                group |= std::uint64_t{kSpread<D>[(q[axis] >> (8 * byte)) & 0xffu]} << axis;
            key |= group << (8 * D * byte);
        }
        return key;
    }

    template <int D>
    std::uint64_t interleave(const std::array<std::uint32_t, D> &q)
    {
        return interleaveLow<D>(q, D == 2 ? 31 : 21);
    }

    /// Cell coordinates of points at one depth: floor((p - origin) * 2^depth / edge) per axis,
    /// clamped to the border cells, so points outside the root cell land in its border cells.
    /// The scale is `fullScale` (= 2^Bits / edge) times 2^(depth - Bits), exact in binary, so a
    /// cell's coordinates are the top `depth` bits of the full-depth ones: every depth agrees.
    template <int D, typename Vector>
    class CellQuantizer
    {
    public:
        CellQuantizer(const Vector &origin, double fullScale, int bits, int depth)
          : origin_(origin)
          , scale_(std::ldexp(fullScale, depth - bits))
          , last_(std::ldexp(1.0, depth) - 1)
          , depth_(depth)
        {
        }

        std::array<std::uint32_t, D> cell(const Vector &p) const
        {
            std::array<std::uint32_t, D> q;
            int axis = 0;
#if defined(__SSE2__)
            // Two axes per instruction, and max/min without branches: this is the build's
            // per-point arithmetic, and the scalar form compiled to compare-and-branch chains.
            // max_pd(NaN, 0) is 0, so even a NaN lands in a cell instead of an undefined cast.
            const __m128d zero = _mm_setzero_pd(), last = _mm_set1_pd(last_), scale = _mm_set1_pd(scale_);
            for (; axis + 2 <= D; axis += 2)
            {
                const __m128d c =
                    _mm_mul_pd(_mm_sub_pd(_mm_set_pd(p[axis + 1], p[axis]), _mm_set_pd(origin_[axis + 1], origin_[axis])), scale);
                const __m128i k = _mm_cvttpd_epi32(_mm_min_pd(_mm_max_pd(c, zero), last));
                q[axis] = static_cast<std::uint32_t>(_mm_cvtsi128_si32(k));
                q[axis + 1] = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(k, 1)));
            }
#endif
            for (; axis < D; ++axis)
            {
                // Written so NaN gives 0 and the compiler may use max/min instructions.
                double c = (p[axis] - origin_[axis]) * scale_;
                c = c > 0.0 ? c : 0.0;
                c = c < last_ ? c : last_;
                // Truncation is floor on [0, last] (std::floor would be a library call on a
                // baseline x86-64 build); last < 2^31 fits the signed conversion.
                q[axis] = static_cast<std::uint32_t>(static_cast<std::int32_t>(c));
            }
            return q;
        }

        /// The cell's coordinates interleaved: the prefix naming p's cell, equal to the top
        /// D * depth bits of p's full-depth key.
        std::uint64_t prefix(const Vector &p) const
        {
            return interleaveLow<D>(cell(p), depth_);
        }

    private:
        Vector origin_;
        double scale_, last_;
        int depth_;
    };

    /// The cell coordinates at `depth` of a key whose prefix of D * depth bits names the cell.
    template <int D>
    std::array<std::uint32_t, D> cellOfPrefix(std::uint64_t prefix, int depth)
    {
        std::array<std::uint32_t, D> cell{};
        for (int level = 0; level < depth; ++level)
            for (int axis = 0; axis < D; ++axis)
                cell[axis] |= static_cast<std::uint32_t>((prefix >> (level * D + axis)) & 1u) << level;
        return cell;
    }
}  // namespace aoctomap::tree_detail
