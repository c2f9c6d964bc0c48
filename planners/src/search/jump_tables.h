#pragma once
// Precomputed jumps for 2D JPS on a static grid (JPS+, Harabor & Grastien 2014): for every free
// cell and each of the 8 directions, where the jump from there ends. A search then jumps in O(1)
// instead of scanning, and finds exactly the jump points the scanning search finds.
//
// An entry v of direction d at cell c:
// - v > 0: the jump ends at the jump point c + v d (straight: a cell with a forced neighbour;
//   diagonal: the first cell whose straight sub-jumps find a jump point);
// - v <= 0: no jump point; -v legal steps can be taken before a wall.
// The goal is not in the tables: JumpTables::jump() checks whether it lies on the way.
//
// 16 bytes a cell (8 int16 side by side, so one expansion reads one cache line) and about 2 ms
// to build on a 512 x 512 grid: worth it only when many queries share one grid. Distances are
// int16, so the tables take grids of at most 32767 cells a side.

#include "aoctomap/detail/huge_page_allocator.h"
#include "aoctomap/grid/occupancy_grid.h"

#include <array>
#include <cstdint>
#include <vector>

namespace aoctomap::search_detail
{
    class JumpTables
    {
    public:
        using Cell = std::array<int, 2>;
        static constexpr int kMaxSide = 32767;

        /// Whether tables can be built for a grid of these dimensions.
        static bool fits(const Cell &dims) { return dims[0] <= kMaxSide && dims[1] <= kMaxSide; }

        /// Builds the tables of grid (which must fit()).
        void build(const OccupancyGrid<2> &grid);

        /// The jump from free cell n in direction `code` (Directions<2> code, not the centre),
        /// ending early at goal when the scanning jump would find it. On true n is the end and
        /// steps the number of unit steps taken; on false nothing was found.
        bool jump(Cell &n, int code, const Cell &goal, int &steps) const;

        /// Starts loading the entries of the cell with this linear index, which a search is
        /// about to open: they are read when it is expanded.
        void prefetch(std::size_t index) const { __builtin_prefetch(entries_.data() + index * 8); }

    private:
        static int slot(int code) { return code < 4 ? code : code - 1; }
        std::int16_t at(const Cell &c, int code) const
        {
            return entries_[(static_cast<std::size_t>(c[1]) * width_ + static_cast<std::size_t>(c[0])) * 8 +
                            static_cast<std::size_t>(slot(code))];
        }
        /// Cells reachable along code from c before a wall or the jump point.
        int reach(const Cell &c, int code) const
        {
            const int v = at(c, code);
            return v > 0 ? v : -v;
        }

        std::vector<std::int16_t, detail::HugePageAllocator<std::int16_t>> entries_;
        std::size_t width_ = 0;
    };
}  // namespace aoctomap::search_detail
