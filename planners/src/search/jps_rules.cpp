#include "jps_rules.h"

#include "directions.h"
#include "grid_access.h"

namespace aoctomap::search_detail
{
    namespace
    {
        template <int D>
        struct Window
        {
            std::uint64_t bits;

            bool blocked(const std::array<int, D> &pos) const
            {
                int index = 0;
                int scale = 1;
                for (int axis = 0; axis < D; ++axis)
                {
                    index += pos[axis] * scale;
                    scale *= 4;
                }
                return (bits >> index) & 1u;
            }

            bool allowed(const std::array<int, D> &from, int code) const
            {
                const Directions<D> &dirs = Directions<D>::get();
                for (std::uint32_t cells = dirs.box[code]; cells != 0; cells &= cells - 1)
                {
                    const int cell = std::countr_zero(cells);
                    std::array<int, D> pos = from;
                    for (int axis = 0; axis < D; ++axis)
                        pos[axis] += dirs.offset[cell][axis];
                    if (blocked(pos))
                        return false;
                }
                return true;
            }
        };
    }  // namespace

    template <int D>
    std::uint64_t jpsWindow(const OccupancyGrid<D> &grid, const std::array<int, D> &n, int code)
    {
        const Directions<D> &dirs = Directions<D>::get();
        const std::array<int, D> &a = dirs.offset[code];
        std::array<int, D> lo;
        std::array<int, D> extent;
        for (int axis = 0; axis < D; ++axis)
        {
            lo[axis] = n[axis] - 1 - (a[axis] > 0 ? 1 : 0);
            extent[axis] = 3 + (a[axis] != 0 ? 1 : 0);
        }
        const std::uint64_t rowMask = (std::uint64_t{1} << extent[0]) - 1;
        const std::size_t wordsPerRow = grid.wordsPerRow();
        std::uint64_t window = 0;
        // The common case first: every row of the window inside the grid and its bits in one
        // word of each, so the rows are addressed by their strides (the window is read at every
        // node expanded, in 3D 16 rows for a corner step).
        bool inside = lo[0] >= 0 && (lo[0] & 63) + extent[0] <= 64;
        for (int axis = 1; axis < D; ++axis)
            inside &= lo[axis] >= 0 && lo[axis] + extent[axis] <= grid.dims()[axis];
        if (inside)
        {
            const std::uint64_t *words = grid.rowWords(lo) + (lo[0] >> 6);
            const unsigned shift = static_cast<unsigned>(lo[0] & 63);
            const std::size_t planeStride = D == 3 ? static_cast<std::size_t>(grid.dims()[1]) * wordsPerRow : 0;
            const int planes = D == 3 ? extent[D - 1] : 1;
            for (int w2 = 0; w2 < planes; ++w2)
                for (int w1 = 0; w1 < extent[1]; ++w1)
                    window |= ((words[w1 * wordsPerRow + w2 * planeStride] >> shift) & rowMask) << (4 * w1 + 16 * w2);
            return window;
        }
        std::array<int, D> row = n;
        const int depth = D == 3 ? extent[D - 1] : 1;
        for (int w2 = 0; w2 < depth; ++w2)
            for (int w1 = 0; w1 < extent[1]; ++w1)
            {
                row[1] = lo[1] + w1;
                if constexpr (D == 3)
                    row[2] = lo[2] + w2;
                const std::uint64_t bits = loadBits(rowOf<D>(grid, row), wordsPerRow, lo[0]) & rowMask;
                window |= bits << (4 * w1 + 16 * w2);
            }
        return window;
    }

    template <int D>
    std::uint32_t jpsSuccessors(std::uint64_t windowBits, int code)
    {
        const Directions<D> &dirs = Directions<D>::get();
        const Window<D> window{windowBits};
        const std::array<int, D> &a = dirs.offset[code];
        std::array<int, D> n;
        std::array<int, D> p;
        for (int axis = 0; axis < D; ++axis)
        {
            n[axis] = 1 + (a[axis] > 0 ? 1 : 0);
            p[axis] = n[axis] - a[axis];
        }
        constexpr double eps = 1e-9;
        std::uint32_t kept = 0;
        for (int b = 0; b < Directions<D>::kCount; ++b)
        {
            if (b == Directions<D>::kCentre || !window.allowed(n, b))
                continue;
            if (dirs.natural[code] & (1u << b))
            {
                kept |= 1u << b;
                continue;
            }
            std::array<int, D> sum;
            bool isStep = true;
            bool isZero = true;
            for (int axis = 0; axis < D; ++axis)
            {
                sum[axis] = a[axis] + dirs.offset[b][axis];
                isStep &= sum[axis] >= -1 && sum[axis] <= 1;
                isZero &= sum[axis] == 0;
            }
            if (isZero)
                continue;
            if (isStep && window.allowed(p, Directions<D>::codeOf(sum)))
                continue;
            const double original = dirs.cost[code] + dirs.cost[b];
            bool pruned = false;
            for (int first = 0; first < Directions<D>::kCount && !pruned; ++first)
            {
                if (first == Directions<D>::kCentre || first == code)
                    continue;
                std::array<int, D> second;
                bool secondIsStep = true;
                bool secondIsZero = true;
                for (int axis = 0; axis < D; ++axis)
                {
                    second[axis] = sum[axis] - dirs.offset[first][axis];
                    secondIsStep &= second[axis] >= -1 && second[axis] <= 1;
                    secondIsZero &= second[axis] == 0;
                }
                if (!secondIsStep || secondIsZero)
                    continue;
                const int secondCode = Directions<D>::codeOf(second);
                const double cost = dirs.cost[first] + dirs.cost[secondCode];
                const bool better = cost < original - eps || (cost <= original + eps && dirs.support[first] > dirs.support[code]);
                if (!better || !window.allowed(p, first))
                    continue;
                std::array<int, D> via = p;
                for (int axis = 0; axis < D; ++axis)
                    via[axis] += dirs.offset[first][axis];
                pruned = window.allowed(via, secondCode);
            }
            if (!pruned)
                kept |= 1u << b;
        }
        return kept;
    }

    template std::uint64_t jpsWindow<2>(const OccupancyGrid<2> &, const std::array<int, 2> &, int);
    template std::uint64_t jpsWindow<3>(const OccupancyGrid<3> &, const std::array<int, 3> &, int);
    template std::uint32_t jpsSuccessors<2>(std::uint64_t, int);
    template std::uint32_t jpsSuccessors<3>(std::uint64_t, int);
}  // namespace aoctomap::search_detail
