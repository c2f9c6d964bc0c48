// The derived JPS successor rule (src/search/jps_rules.h) against what is known about it.

#include "search/directions.h"
#include "search/jps_rules.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdlib>
#include <random>

using namespace aoctomap;
using namespace aoctomap::search_detail;

namespace
{
    bool windowBlocked2(std::uint64_t window, int x, int y)
    {
        return (window >> (x + 4 * y)) & 1u;
    }
}  // namespace

TEST(JpsRules, TwoDimensionalRuleIsTheClassicNoCornerCuttingRule)
{
    // Every window that can occur (the step p -> n allowed) for every direction: diagonal steps
    // keep exactly their allowed natural successors; straight steps also keep the turns (0, s)
    // and (dx, s) where the cell beside the parent is blocked.
    const Directions<2> &dirs = Directions<2>::get();
    int checked = 0;
    for (int code = 0; code < 9; ++code)
    {
        if (code == Directions<2>::kCentre)
            continue;
        const auto a = dirs.offset[code];
        const int nx = 1 + (a[0] > 0);
        const int ny = 1 + (a[1] > 0);
        const int px = nx - a[0];
        const int py = ny - a[1];
        const int extentX = 3 + (a[0] != 0);
        const int extentY = 3 + (a[1] != 0);
        for (std::uint64_t window = 0; window < (1u << 16); ++window)
        {
            bool outside = false;
            for (int y = 0; y < 4; ++y)
                for (int x = 0; x < 4; ++x)
                    if ((x >= extentX || y >= extentY) && windowBlocked2(window, x, y))
                        outside = true;
            if (outside)
                continue;
            const auto blocked = [&](int x, int y) {
                return windowBlocked2(window, x, y);
            };
            // The step p -> n must have been allowed.
            if (blocked(px, py) || blocked(nx, ny) || blocked(px + a[0], py) || blocked(px, py + a[1]))
                continue;
            std::uint32_t expected = 0;
            for (int b = 0; b < 9; ++b)
            {
                if (b == Directions<2>::kCentre)
                    continue;
                const auto d = dirs.offset[b];
                const bool allowed = !blocked(nx + d[0], ny + d[1]) && !blocked(nx + d[0], ny) && !blocked(nx, ny + d[1]);
                if (!allowed)
                    continue;
                if (dirs.natural[code] & (1u << b))
                    expected |= 1u << b;
                else if (dirs.support[code] == 1)
                {
                    // Turning sideways by s: kept when the cell beside the parent, p + s, is blocked.
                    const int side = a[0] != 0 ? 1 : 0;
                    const int s = d[side];
                    const bool forwardOrZero = (side == 1 ? d[0] == 0 || d[0] == a[0] : d[1] == 0 || d[1] == a[1]);
                    if (s != 0 && forwardOrZero)
                    {
                        const bool besideParentBlocked = side == 1 ? blocked(px, py + s) : blocked(px + s, py);
                        if (besideParentBlocked)
                            expected |= 1u << b;
                    }
                }
            }
            ASSERT_EQ(jpsSuccessors<2>(window, code), expected) << "code " << code << " window " << window;
            ++checked;
        }
    }
    // 4 straight directions with 2^(12 - 2) windows each and 4 diagonal ones with 2^(16 - 4).
    EXPECT_EQ(checked, 4 * 1024 + 4 * 4096);
}

namespace
{
    /// The rule of jps_rules.h read literally, cell by cell: step b from n is kept when it is
    /// allowed and either natural or not beaten by a path from p that skips n (one allowed step,
    /// or two allowed steps that are cheaper, or as cheap with the first changing more axes).
    template <int D>
    std::uint32_t ruleCellByCell(std::uint64_t window, int code)
    {
        using Dirs = Directions<D>;
        const Dirs &dirs = Dirs::get();
        using Cell = std::array<int, D>;
        const auto blocked = [&](const Cell &c) {
            int index = 0, scale = 1;
            for (int axis = 0; axis < D; ++axis)
            {
                index += c[axis] * scale;
                scale *= 4;
            }
            return ((window >> index) & 1u) != 0;
        };
        const auto allowed = [&](const Cell &from, int step) {
            for (int cell = 0; cell < Dirs::kCount; ++cell)
                if ((dirs.box[step] >> cell) & 1u)
                {
                    Cell c = from;
                    for (int axis = 0; axis < D; ++axis)
                        c[axis] += dirs.offset[cell][axis];
                    if (blocked(c))
                        return false;
                }
            return true;
        };
        const Cell &a = dirs.offset[code];
        Cell n, p;
        for (int axis = 0; axis < D; ++axis)
        {
            n[axis] = 1 + (a[axis] > 0);
            p[axis] = n[axis] - a[axis];
        }
        std::uint32_t kept = 0;
        for (int b = 0; b < Dirs::kCount; ++b)
        {
            if (b == Dirs::kCentre || !allowed(n, b))
                continue;
            if ((dirs.natural[code] >> b) & 1u)
            {
                kept |= 1u << b;
                continue;
            }
            Cell sum;
            bool oneStep = true, zero = true;
            for (int axis = 0; axis < D; ++axis)
            {
                sum[axis] = a[axis] + dirs.offset[b][axis];
                oneStep &= std::abs(sum[axis]) <= 1;
                zero &= sum[axis] == 0;
            }
            if (zero || (oneStep && allowed(p, Dirs::codeOf(sum))))
                continue;
            bool beaten = false;
            for (int first = 0; first < Dirs::kCount && !beaten; ++first)
            {
                if (first == Dirs::kCentre || first == code)
                    continue;
                Cell second, via = p;
                bool step = true, none = true;
                for (int axis = 0; axis < D; ++axis)
                {
                    second[axis] = sum[axis] - dirs.offset[first][axis];
                    step &= std::abs(second[axis]) <= 1;
                    none &= second[axis] == 0;
                    via[axis] += dirs.offset[first][axis];
                }
                if (!step || none)
                    continue;
                const int secondCode = Dirs::codeOf(second);
                const double cost = dirs.cost[first] + dirs.cost[secondCode], direct = dirs.cost[code] + dirs.cost[b];
                const bool better = cost < direct - 1e-9 || (cost <= direct + 1e-9 && dirs.support[first] > dirs.support[code]);
                beaten = better && allowed(p, first) && allowed(via, secondCode);
            }
            if (!beaten)
                kept |= 1u << b;
        }
        return kept;
    }
}  // namespace

TEST(JpsRules, MasksAgreeWithTheRuleReadCellByCell)
{
    // 2D: every window of every direction. 3D: random windows at three densities, every direction.
    for (int code = 0; code < 9; ++code)
    {
        if (code == Directions<2>::kCentre)
            continue;
        for (std::uint64_t window = 0; window < (1u << 16); ++window)
            ASSERT_EQ(jpsSuccessors<2>(window, code), ruleCellByCell<2>(window, code)) << code << " " << window;
    }
    std::mt19937_64 rng(11);
    for (const double density : {0.1, 0.3, 0.6})
    {
        std::bernoulli_distribution occupied(density);
        for (int trial = 0; trial < 4000; ++trial)
        {
            std::uint64_t window = 0;
            for (int bit = 0; bit < 64; ++bit)
                window |= std::uint64_t{occupied(rng)} << bit;
            for (int code = 0; code < 27; ++code)
            {
                if (code == Directions<3>::kCentre)
                    continue;
                ASSERT_EQ(jpsSuccessors<3>(window, code), ruleCellByCell<3>(window, code)) << code << " " << window;
            }
        }
    }
}

TEST(JpsRules, OpenSpaceKeepsOnlyNaturalSuccessors3D)
{
    const Directions<3> &dirs = Directions<3>::get();
    for (int code = 0; code < 27; ++code)
        if (code != Directions<3>::kCentre)
        {
            EXPECT_EQ(jpsSuccessors<3>(0, code), dirs.natural[code]);
            EXPECT_EQ(std::popcount(dirs.natural[code]), (1 << dirs.support[code]) - 1);
        }
}

TEST(JpsRules, BlockedBesideParentForcesTurns3D)
{
    // Straight step +x from p = (1,1,1) to n = (2,1,1) in the window; block the cell beside the
    // parent at +y: the turns +y and +x+y (and their z-tilted variants) become successors.
    const Directions<3> &dirs = Directions<3>::get();
    const int code = Directions<3>::codeOf({1, 0, 0});
    const auto bit = [](int x, int y, int z) {
        return std::uint64_t{1} << (x + 4 * y + 16 * z);
    };
    const std::uint32_t kept = jpsSuccessors<3>(bit(1, 2, 1), code);
    EXPECT_TRUE(kept & (1u << Directions<3>::codeOf({0, 1, 0})));
    EXPECT_TRUE(kept & (1u << Directions<3>::codeOf({1, 1, 0})));
    EXPECT_FALSE(kept & (1u << Directions<3>::codeOf({0, -1, 0})));
    EXPECT_TRUE(kept & dirs.natural[code]);
}

namespace
{
    /// jpsWindow read cell by cell: bit w_0 + 4 w_1 (+ 16 w_2) is the cell lo + w, cells outside
    /// the grid blocked.
    template <int D>
    std::uint64_t windowCellByCell(const OccupancyGrid<D> &grid, const std::array<int, D> &n, int code)
    {
        const std::array<int, D> &a = Directions<D>::get().offset[code];
        std::array<int, D> lo, extent;
        for (int axis = 0; axis < D; ++axis)
        {
            lo[axis] = n[axis] - 1 - (a[axis] > 0 ? 1 : 0);
            extent[axis] = 3 + (a[axis] != 0 ? 1 : 0);
        }
        std::uint64_t window = 0;
        const int depth = D == 3 ? extent[2] : 1;
        for (int w2 = 0; w2 < depth; ++w2)
            for (int w1 = 0; w1 < extent[1]; ++w1)
                for (int w0 = 0; w0 < extent[0]; ++w0)
                {
                    std::array<int, D> cell = lo;
                    cell[0] += w0;
                    cell[1] += w1;
                    if constexpr (D == 3)
                        cell[2] += w2;
                    if (grid.occupied(cell))
                        window |= std::uint64_t{1} << (w0 + 4 * w1 + 16 * w2);
                }
        return window;
    }

    template <int D>
    void checkEveryWindow(const std::array<int, D> &dims, unsigned seed)
    {
        OccupancyGrid<D> grid(dims, 1.0, OccupancyGrid<D>::Vector::Zero());
        std::mt19937 rng(seed);
        std::bernoulli_distribution occupied(0.3);
        std::size_t count = 0;
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            if (occupied(rng))
                grid.setOccupied(grid.cellAt(i));
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const std::array<int, D> n = grid.cellAt(i);
            for (int code = 0; code < Directions<D>::kCount; ++code)
                if (code != Directions<D>::kCentre)
                {
                    ASSERT_EQ(jpsWindow<D>(grid, n, code), windowCellByCell<D>(grid, n, code))
                        << "cell index " << i << ", direction " << code;
                    ++count;
                }
        }
        EXPECT_EQ(count, grid.cellCount() * (Directions<D>::kCount - 1));
    }
}  // namespace

TEST(JpsRules, WindowMatchesCellByCellReads)
{
    // Rows of 130 cells put windows across word boundaries and into the padding of the last
    // word; the small other axes put many of them across the grid's border.
    checkEveryWindow<2>({130, 9}, 3);
    checkEveryWindow<3>({130, 5, 4}, 4);
    checkEveryWindow<3>({64, 3, 3}, 5);
}
