#pragma once
// Bit-level reads of an OccupancyGrid shared by the searches: 64 cells of a row from any x
// (cells outside the grid read as occupied), and the occupancy of the 3^D cells around a cell.

#include "aoctomap/grid/occupancy_grid.h"

#include "directions.h"

#include <bit>
#include <cstdint>

namespace aoctomap::search_detail
{
    /// The row of cells with coordinates other[1..] (other[0] ignored); null when outside the grid.
    template <int D>
    const std::uint64_t *rowOf(const OccupancyGrid<D> &grid, const std::array<int, D> &cell)
    {
        for (int axis = 1; axis < D; ++axis)
            if (cell[axis] < 0 || cell[axis] >= grid.dims()[axis])
                return nullptr;
        return grid.rowWords(cell);
    }

    /// Bit j = occupancy of cell x + j of the row, for j = 0..63. Outside the row reads as 1.
    inline std::uint64_t loadBits(const std::uint64_t *row, std::size_t wordsPerRow, long x)
    {
        if (row == nullptr)
            return ~std::uint64_t{0};
        const long word = x >= 0 ? x / 64 : -((63 - x) / 64);
        const unsigned shift = static_cast<unsigned>(x - word * 64);
        const auto at = [&](long w) -> std::uint64_t {
            return w >= 0 && static_cast<std::size_t>(w) < wordsPerRow ? row[w] : ~std::uint64_t{0};
        };
        const std::uint64_t low = at(word);
        if (shift == 0)
            return low;
        return (low >> shift) | (at(word + 1) << (64 - shift));
    }

    /// Occupancy of the 3^D cells around `cell`, bit c for direction code c (centre included).
    template <int D>
    std::uint32_t neighbourhood(const OccupancyGrid<D> &grid, const std::array<int, D> &cell)
    {
        std::uint32_t occupancy = 0;
        std::array<int, D> row = cell;
        const std::size_t wordsPerRow = grid.wordsPerRow();
        if constexpr (D == 2)
        {
            for (int dy = -1; dy <= 1; ++dy)
            {
                row[1] = cell[1] + dy;
                const std::uint64_t bits = loadBits(rowOf<D>(grid, row), wordsPerRow, cell[0] - 1) & 7u;
                occupancy |= static_cast<std::uint32_t>(bits) << (3 * (dy + 1));
            }
        }
        else
        {
            for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                {
                    row[1] = cell[1] + dy;
                    row[2] = cell[2] + dz;
                    const std::uint64_t bits = loadBits(rowOf<D>(grid, row), wordsPerRow, cell[0] - 1) & 7u;
                    occupancy |= static_cast<std::uint32_t>(bits) << (3 * (dy + 1) + 9 * (dz + 1));
                }
        }
        return occupancy;
    }

    /// Mask of the direction codes whose steps are allowed from a cell with that neighbourhood.
    template <int D>
    std::uint32_t allowedSteps(std::uint32_t occupancy)
    {
        const Directions<D> &dirs = Directions<D>::get();
        std::uint32_t allowed = 0;
        for (int code = 0; code < Directions<D>::kCount; ++code)
            if (code != Directions<D>::kCentre && (occupancy & dirs.box[code]) == 0)
                allowed |= 1u << code;
        return allowed;
    }
}  // namespace aoctomap::search_detail
