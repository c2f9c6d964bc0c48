#pragma once
// Unit steps of a D-dimensional grid, named by a code: sum over axes of (d_i + 1) * 3^i, so the
// codes of the 3^D cells around a cell are 0 .. 3^D - 1 and the centre is (3^D - 1) / 2. A mask
// over codes (bit c for code c) describes a set of directions or a 3^D neighbourhood.

#include <array>
#include <cmath>
#include <cstdint>

namespace aoctomap::search_detail
{
    template <int D>
    struct Directions
    {
        static constexpr int kCount = D == 2 ? 9 : 27;
        static constexpr int kCentre = (kCount - 1) / 2;
        using Cell = std::array<int, D>;

        std::array<Cell, kCount> offset{};
        std::array<int, kCount> support{};
        std::array<double, kCount> cost{};
        /// Cells of the 3^D neighbourhood that must be free for the step (its box minus the centre).
        std::array<std::uint32_t, kCount> box{};
        /// The step itself and every step whose changed axes are a subset of its own, same signs:
        /// the natural successors of canonical (larger steps first) ordering.
        std::array<std::uint32_t, kCount> natural{};
        std::uint32_t all = 0;

        static int codeOf(const Cell &d)
        {
            int code = 0;
            int scale = 1;
            for (int axis = 0; axis < D; ++axis)
            {
                code += (d[axis] + 1) * scale;
                scale *= 3;
            }
            return code;
        }

        Directions()
        {
            for (int code = 0; code < kCount; ++code)
            {
                int rest = code;
                for (int axis = 0; axis < D; ++axis)
                {
                    offset[code][axis] = rest % 3 - 1;
                    rest /= 3;
                    support[code] += offset[code][axis] != 0;
                }
                cost[code] = std::sqrt(static_cast<double>(support[code]));
            }
            for (int code = 0; code < kCount; ++code)
            {
                if (code == kCentre)
                    continue;
                all |= 1u << code;
                for (int other = 0; other < kCount; ++other)
                {
                    if (other == kCentre)
                        continue;
                    bool inBox = true;
                    for (int axis = 0; axis < D; ++axis)
                        inBox &= offset[other][axis] == 0 || offset[other][axis] == offset[code][axis];
                    if (inBox)
                    {
                        box[code] |= 1u << other;
                        natural[code] |= 1u << other;
                    }
                }
            }
        }

        static const Directions &get()
        {
            static const Directions table;
            return table;
        }
    };
}  // namespace aoctomap::search_detail
