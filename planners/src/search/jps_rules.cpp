#include "jps_rules.h"

#include "directions.h"
#include "grid_access.h"

#include <bit>
#include <vector>

namespace aoctomap::search_detail
{
    namespace
    {
        /// The rule of jps_rules.h compiled, per direction a and successor b, into masks over the
        /// window's bits: each test of the rule ("these cells are free") is one AND. The rule's
        /// loops and cost comparisons do not depend on the window, so they run once, here; a
        /// window then costs a few dozen masks instead of the loops (which, as the successor
        /// cache's misses, were a new 3D query's hot spot: its first pass took 1.4-2.3x the next).
        template <int D>
        class CompiledRule
        {
        public:
            using Dirs = Directions<D>;

            struct Successor
            {
                bool considered = false;  ///< b is a step (not the centre) that can lead anywhere but p
                bool natural = false;
                std::uint64_t step = 0;    ///< free for the step n -> m
                std::uint64_t direct = 0;  ///< free for the single step p -> m; 0 when m is not one step from p
                std::uint32_t detoursBegin = 0, detoursEnd = 0;  ///< into detours: free for a cheaper two-step path p -> m
            };

            static const CompiledRule &get()
            {
                static const CompiledRule rule;
                return rule;
            }

            const Successor &at(int code, int b) const { return successors_[code * Dirs::kCount + b]; }
            const std::uint64_t *detours() const { return detours_.data(); }

        private:
            CompiledRule()
            {
                const Dirs &dirs = Dirs::get();
                constexpr double eps = 1e-9;
                for (int code = 0; code < Dirs::kCount; ++code)
                {
                    if (code == Dirs::kCentre)
                        continue;
                    const std::array<int, D> &a = dirs.offset[code];
                    std::array<int, D> n, p;
                    for (int axis = 0; axis < D; ++axis)
                    {
                        n[axis] = 1 + (a[axis] > 0 ? 1 : 0);
                        p[axis] = n[axis] - a[axis];
                    }
                    for (int b = 0; b < Dirs::kCount; ++b)
                    {
                        Successor &s = successors_[code * Dirs::kCount + b];
                        s.detoursBegin = s.detoursEnd = static_cast<std::uint32_t>(detours_.size());
                        if (b == Dirs::kCentre)
                            continue;
                        s.step = stepMask(n, b);
                        s.natural = (dirs.natural[code] >> b) & 1u;
                        std::array<int, D> sum;
                        bool isStep = true, isZero = true;
                        for (int axis = 0; axis < D; ++axis)
                        {
                            sum[axis] = a[axis] + dirs.offset[b][axis];
                            isStep &= sum[axis] >= -1 && sum[axis] <= 1;
                            isZero &= sum[axis] == 0;
                        }
                        s.considered = s.natural || !isZero;
                        if (s.natural || isZero)
                            continue;
                        if (isStep)
                            s.direct = stepMask(p, Dirs::codeOf(sum));
                        const double original = dirs.cost[code] + dirs.cost[b];
                        for (int first = 0; first < Dirs::kCount; ++first)
                        {
                            if (first == Dirs::kCentre || first == code)
                                continue;
                            std::array<int, D> second, via = p;
                            bool secondIsStep = true, secondIsZero = true;
                            for (int axis = 0; axis < D; ++axis)
                            {
                                second[axis] = sum[axis] - dirs.offset[first][axis];
                                secondIsStep &= second[axis] >= -1 && second[axis] <= 1;
                                secondIsZero &= second[axis] == 0;
                                via[axis] += dirs.offset[first][axis];
                            }
                            if (!secondIsStep || secondIsZero)
                                continue;
                            const int secondCode = Dirs::codeOf(second);
                            const double cost = dirs.cost[first] + dirs.cost[secondCode];
                            if (cost < original - eps || (cost <= original + eps && dirs.support[first] > dirs.support[code]))
                                detours_.push_back(stepMask(p, first) | stepMask(via, secondCode));
                        }
                        s.detoursEnd = static_cast<std::uint32_t>(detours_.size());
                    }
                }
            }

            /// The window bits of the cells a step from `from` needs free (its box; window
            /// coordinates, bit w_0 + 4 w_1 + 16 w_2).
            static std::uint64_t stepMask(const std::array<int, D> &from, int code)
            {
                const Dirs &dirs = Dirs::get();
                std::uint64_t mask = 0;
                for (std::uint32_t cells = dirs.box[code]; cells != 0; cells &= cells - 1)
                {
                    const int cell = std::countr_zero(cells);
                    int index = 0, scale = 1;
                    for (int axis = 0; axis < D; ++axis)
                    {
                        index += (from[axis] + dirs.offset[cell][axis]) * scale;
                        scale *= 4;
                    }
                    mask |= std::uint64_t{1} << index;
                }
                return mask;
            }

            std::array<Successor, Dirs::kCount * Dirs::kCount> successors_{};
            std::vector<std::uint64_t> detours_;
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
    std::uint32_t jpsSuccessors(std::uint64_t window, int code)
    {
        const CompiledRule<D> &rule = CompiledRule<D>::get();
        const std::uint64_t *detours = rule.detours();
        std::uint32_t kept = 0;
        for (int b = 0; b < Directions<D>::kCount; ++b)
        {
            const auto &s = rule.at(code, b);
            if (!s.considered || (window & s.step) != 0)
                continue;
            if (s.natural)
            {
                kept |= 1u << b;
                continue;
            }
            if (s.direct != 0 && (window & s.direct) == 0)
                continue;  // the single step p -> m
            bool pruned = false;
            for (std::uint32_t k = s.detoursBegin; k < s.detoursEnd && !pruned; ++k)
                pruned = (window & detours[k]) == 0;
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
