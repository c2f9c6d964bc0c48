#pragma once
// Internal: Morton (Z-order) keys. Bit `axis` of each D-bit group is that axis's bit, so the
// top D bits below a node's prefix name its child (child digit bit a set = upper half on axis a).

#include <array>
#include <cmath>
#include <cstdint>

namespace aoctomap::tree_detail
{
    /// Spreads the low 32 bits of v to the even bits of the result.
    inline std::uint64_t spread2(std::uint64_t v)
    {
        v &= 0xffffffffull;
        v = (v | (v << 16)) & 0x0000ffff0000ffffull;
        v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
        v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
        v = (v | (v << 2)) & 0x3333333333333333ull;
        v = (v | (v << 1)) & 0x5555555555555555ull;
        return v;
    }

    /// Spreads the low 21 bits of v to every third bit of the result.
    inline std::uint64_t spread3(std::uint64_t v)
    {
        v &= 0x1fffffull;
        v = (v | (v << 32)) & 0x1f00000000ffffull;
        v = (v | (v << 16)) & 0x1f0000ff0000ffull;
        v = (v | (v << 8)) & 0x100f00f00f00f00full;
        v = (v | (v << 4)) & 0x10c30c30c30c30c3ull;
        v = (v | (v << 2)) & 0x1249249249249249ull;
        return v;
    }

    template <int D>
    std::uint64_t interleave(const std::array<std::uint32_t, D> &q)
    {
        if constexpr (D == 2)
            return spread2(q[0]) | (spread2(q[1]) << 1);
        else
            return spread3(q[0]) | (spread3(q[1]) << 1) | (spread3(q[2]) << 2);
    }

    /// The full-depth key of p in a root cell at origin scaled by `scale` (= 2^bits / edge);
    /// coordinates outside the cell are clamped to its border cells.
    template <int D, int Bits, typename Vector>
    inline std::uint64_t keyOfPoint(const Vector &p, const Vector &origin, double scale)
    {
        constexpr double last = static_cast<double>((std::uint64_t{1} << Bits) - 1);
        std::array<std::uint32_t, D> q;
        for (int axis = 0; axis < D; ++axis)
        {
            const double c = (p[axis] - origin[axis]) * scale;
            q[axis] = static_cast<std::uint32_t>(c <= 0 ? 0.0 : c >= last ? last : std::floor(c));
        }
        return interleave<D>(q);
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
