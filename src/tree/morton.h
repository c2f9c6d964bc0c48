#pragma once
// Internal: Morton (Z-order) keys. Bit `axis` of each D-bit group is that axis's bit, so the
// top D bits below a node's prefix name its child (child digit bit a set = upper half on axis a).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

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

    /// The top `depth` bits of each coordinate of p's full-depth key, interleaved: the prefix that
    /// names p's cell at that depth, equal to keyOfPoint(p) >> (D * (Bits - depth)). The root cell
    /// is at origin, scaled by `scale` (= 2^Bits / edge); coordinates outside it are clamped to
    /// its border cells.
    template <int D, int Bits, typename Vector>
    inline std::uint64_t prefixOfPoint(const Vector &p, const Vector &origin, double scale, int depth)
    {
        constexpr double last = static_cast<double>((std::uint64_t{1} << Bits) - 1);
        std::array<std::uint32_t, D> q;
        for (int axis = 0; axis < D; ++axis)
        {
            const double c = (p[axis] - origin[axis]) * scale;
            // Clamped to [0, last], where the conversion's truncation is floor (std::floor itself
            // would be a library call per coordinate on a baseline x86-64 build).
            q[axis] = static_cast<std::uint32_t>(std::min(std::max(c, 0.0), last)) >> (Bits - depth);
        }
        return interleaveLow<D>(q, depth);
    }

    /// The full-depth key of p (see prefixOfPoint).
    template <int D, int Bits, typename Vector>
    inline std::uint64_t keyOfPoint(const Vector &p, const Vector &origin, double scale)
    {
        return prefixOfPoint<D, Bits>(p, origin, scale, Bits);
    }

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
