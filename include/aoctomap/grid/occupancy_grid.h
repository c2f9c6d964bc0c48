#pragma once
// OccupancyGrid<D>: the uniform grid map the planners search (the paper's Data Structure 1).
// One bit per cell, row-major with x fastest. Every row of x starts on a 64-bit word and the
// padding bits past the last column read as occupied, so a searcher can scan a row 64 cells per
// word and stop at the map edge without a bounds check.

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoctomap
{
    /// Names a grid's contents: two stamps are equal only if the grids' contents are equal (the
    /// same grid object, unchanged in between). For caches derived from a grid (a searcher's
    /// transposed copies) that must not compare the whole grid on every query.
    struct ContentStamp
    {
        /// Unique per grid object: drawn afresh when a grid is made, copied or moved.
        std::uint64_t owner = 0;
        /// Counts the grid's changes.
        std::uint64_t revision = 0;
        bool operator==(const ContentStamp &o) const { return owner == o.owner && revision == o.revision; }
        bool operator!=(const ContentStamp &o) const { return !(*this == o); }
    };

    /// The uniform grid map the planners search (the paper's Data Structure 1): one bit per cell,
    /// row-major with x fastest.
    template <int D>
    class OccupancyGrid
    {
        static_assert(D == 2 || D == 3, "OccupancyGrid is defined for 2 and 3 dimensions");

    public:
        using Cell = std::array<int, D>;
        using Vector = Eigen::Matrix<double, D, 1>;

        /// An empty grid (no cells).
        OccupancyGrid();
        /// All cells free. dims >= 1 on every axis and cellSize > 0 and finite, else InvalidArgument.
        OccupancyGrid(const Cell &dims, double cellSize, const Vector &origin);
        /// Copies and moves give both grids fresh content stamps, so a stamp never outlives the
        /// contents it named.
        OccupancyGrid(const OccupancyGrid &other);
        OccupancyGrid(OccupancyGrid &&other) noexcept;
        OccupancyGrid &operator=(const OccupancyGrid &other);
        OccupancyGrid &operator=(OccupancyGrid &&other) noexcept;

        const Cell &dims() const { return dims_; }
        double cellSize() const { return cellSize_; }
        /// World position of the corner of cell (0, ..., 0).
        const Vector &origin() const { return origin_; }
        std::size_t cellCount() const;
        std::size_t occupiedCount() const;

        bool inside(const Cell &cell) const
        {
            for (int axis = 0; axis < D; ++axis)
                if (cell[axis] < 0 || cell[axis] >= dims_[axis])
                    return false;
            return true;
        }

        /// Cells outside the grid read as occupied.
        bool occupied(const Cell &cell) const
        {
            if (!inside(cell))
                return true;
            const std::size_t bit = bitIndex(cell);
            return (words_[bit >> 6] >> (bit & 63)) & 1u;
        }
        bool free(const Cell &cell) const { return !occupied(cell); }
        /// Cells outside the grid are ignored.
        void setOccupied(const Cell &cell, bool value = true);
        /// Marks every cell of the inclusive box [lo, hi], clipped to the grid (a word at a time
        /// along x).
        void fillBox(Cell lo, Cell hi, bool value = true);
        /// Whether some cell of the inclusive box [lo, hi], clipped to the grid, is occupied.
        bool anyOccupiedIn(Cell lo, Cell hi) const;

        /// The cell holding p (floor of (p - origin) / cellSize); may lie outside the grid.
        Cell cellOf(const Vector &p) const;
        // cellMin, cellCentre and cellAt are defined here so that the searches inline them: called
        // per expansion and per connection candidate, the calls were 4% of a short 3D query.
        Vector cellMin(const Cell &cell) const
        {
            Vector p;
            for (int axis = 0; axis < D; ++axis)
                p[axis] = origin_[axis] + cell[axis] * cellSize_;
            return p;
        }
        Vector cellCentre(const Cell &cell) const { return cellMin(cell) + Vector::Constant(cellSize_ / 2); }

        /// Word-level access for row scans. A row is fixed by the cell's coordinates other than x.
        std::size_t wordsPerRow() const { return wordsPerRow_; }
        const std::uint64_t *rowWords(const Cell &cellInRow) const { return words_.data() + rowOffset(cellInRow); }
        /// Sets the 64 cells x = 64 word .. 64 word + 63 of the row through cellInRow at once (bit
        /// i: cell 64 word + i occupied), for bulk writers such as a transposed copy. Bits past
        /// the row's last cell stay set: padding reads as occupied. A change of the contents.
        void setRowWord(const Cell &cellInRow, std::size_t word, std::uint64_t bits)
        {
            if (word + 1 == wordsPerRow_ && dims_[0] % 64 != 0)
                bits |= ~std::uint64_t{0} << (dims_[0] % 64);
            words_[rowOffset(cellInRow) + word] = bits;
            ++stamp_.revision;
        }
        const std::vector<std::uint64_t> &words() const { return words_; }
        /// Changes whenever the contents may have changed (see ContentStamp).
        const ContentStamp &contentStamp() const { return stamp_; }

        /// Linear index of a cell, x fastest (for per-cell arrays of searchers): 0 .. cellCount()-1.
        std::size_t linearIndex(const Cell &cell) const
        {
            std::size_t index = static_cast<std::size_t>(cell[D - 1]);
            for (int axis = D - 2; axis >= 0; --axis)
                index = index * static_cast<std::size_t>(dims_[axis]) + static_cast<std::size_t>(cell[axis]);
            return index;
        }
        /// The cell of a linear index (linearIndex's inverse).
        Cell cellAt(std::size_t linear) const
        {
            Cell cell;
            for (int axis = 0; axis + 1 < D; ++axis)
            {
                cell[axis] = static_cast<int>(linear % static_cast<std::size_t>(dims_[axis]));
                linear /= static_cast<std::size_t>(dims_[axis]);
            }
            cell[D - 1] = static_cast<int>(linear);  // below dims_[D - 1] for an index in the grid
            return cell;
        }

        bool operator==(const OccupancyGrid &other) const;
        /// Occupies every cell occupied in other, a word at a time. InvalidArgument unless both
        /// grids have the same dims, cell size and origin.
        OccupancyGrid &operator|=(const OccupancyGrid &other);

        /// Calls visit(cell) for every cell of the inclusive box [lo, hi] (inside the grid or not),
        /// x fastest.
        template <typename Visit>
        static void forEachCellIn(const Cell &lo, const Cell &hi, Visit &&visit)
        {
            for (int axis = 0; axis < D; ++axis)
                if (lo[axis] > hi[axis])
                    return;
            Cell cell = lo;
            while (true)
            {
                visit(cell);
                int axis = 0;
                for (; axis < D; ++axis)
                {
                    if (++cell[axis] <= hi[axis])
                        break;
                    cell[axis] = lo[axis];
                }
                if (axis == D)
                    return;
            }
        }

        /// Marks every cell whose box lies within distance r of p; with r = 0 the cell holding p.
        void markCellsWithin(const Vector &p, double r);
        /// Marks every cell whose box lies within distance r (Euclidean, r >= 0) of the closed box
        /// [lo, hi]; with r = 0 the cells holding a point of it. A row of x at a time: each row
        /// within reach gets the one interval of cells within the distance left, so the cost is
        /// the rows the grown box spans, not its cells.
        void markCellsNearBox(const Vector &lo, const Vector &hi, double r);
        /// Calls visit(row, a, b) for the cells markCellsNearBox(lo, hi, r) marks, one interval
        /// [a, b] of x per row (row: any cell of it), clipped to the grid: for writers that keep
        /// more than a bit per cell (PartitionedGrid's counts under updates).
        template <typename Visit>
        void forEachRowNearBox(const Vector &lo, const Vector &hi, double r, Visit &&visit) const
        {
            Cell first, last;
            for (int axis = 0; axis < D; ++axis)
            {
                first[axis] = std::max(0, floorCell(lo[axis] - r, origin_[axis], cellSize_));
                last[axis] = std::min(dims_[axis] - 1, floorCell(hi[axis] + r, origin_[axis], cellSize_));
                if (first[axis] > last[axis])
                    return;
            }
            // The gap between a cell's extent on an axis and the box's.
            const auto gap = [&](int axis, int index) {
                const double low = origin_[axis] + index * cellSize_;
                return std::max({low - hi[axis], lo[axis] - (low + cellSize_), 0.0});
            };
            // Rows of the box itself span its whole x extent grown by r; only the rows beside it
            // need the distance left.
            Cell rowFirst = first, rowLast = last;
            rowLast[0] = rowFirst[0];
            forEachCellIn(rowFirst, rowLast, [&](const Cell &row) {
                double squared = 0;
                for (int axis = 1; axis < D; ++axis)
                {
                    const double g = gap(axis, row[axis]);
                    squared += g * g;
                }
                if (squared == 0)
                    return visit(row, first[0], last[0]);
                if (squared > r * r)
                    return;
                const double w = std::sqrt(r * r - squared);
                const int a = std::max(first[0], floorCell(lo[0] - w, origin_[0], cellSize_));
                const int b = std::min(last[0], floorCell(hi[0] + w, origin_[0], cellSize_));
                if (a <= b)
                    visit(row, a, b);
            });
        }

        /// Calls visit(cell) for every cell of the unbounded grid (corner of cell 0 at origin, edge
        /// s) whose box lies within distance r of p and whose coordinates lie in [clipLo, clipHi]
        /// (the cells a caller can use: with a radius far beyond the grid, the work stays bounded by
        /// the clip box); with r = 0 only the cell holding p, if inside the clip box.
        template <typename Visit>
        static void forEachCellWithin(const Vector &origin, double s, const Vector &p, double r, const Cell &clipLo,
                                      const Cell &clipHi, Visit &&visit)
        {
            Cell lo, hi;
            for (int axis = 0; axis < D; ++axis)
            {
                lo[axis] = std::max(clipLo[axis], floorCell(p[axis] - r, origin[axis], s));
                hi[axis] = std::min(clipHi[axis], floorCell(p[axis] + r, origin[axis], s));
                if (lo[axis] > hi[axis])
                    return;
            }
            if (r == 0)
            {
                visit(lo);
                return;
            }
            forEachCellIn(lo, hi, [&](const Cell &cell) {
                double squared = 0;
                for (int axis = 0; axis < D; ++axis)
                {
                    const double low = origin[axis] + cell[axis] * s;
                    const double gap = std::max({low - p[axis], p[axis] - (low + s), 0.0});
                    squared += gap * gap;
                }
                if (squared <= r * r)
                    visit(cell);
            });
        }

    private:
        /// Calls visit(index into words_, mask) for the words covering the inclusive box [lo, hi]
        /// clipped to the grid, a row at a time (fillBox and anyOccupiedIn).
        template <typename Visit>
        void forEachWordIn(Cell lo, Cell hi, Visit &&visit) const;
        static int floorCell(double x, double origin, double s)
        {
            return static_cast<int>(std::clamp(std::floor((x - origin) / s), -2e9, 2e9));
        }
        std::size_t rowOffset(const Cell &cell) const
        {
            std::size_t row = 0;
            for (int axis = D - 1; axis >= 1; --axis)
                row = row * static_cast<std::size_t>(dims_[axis]) + static_cast<std::size_t>(cell[axis]);
            return row * wordsPerRow_;
        }
        std::size_t bitIndex(const Cell &cell) const { return rowOffset(cell) * 64 + static_cast<std::size_t>(cell[0]); }

        Cell dims_{};
        double cellSize_ = 1.0;
        Vector origin_ = Vector::Zero();
        std::size_t wordsPerRow_ = 0;
        std::vector<std::uint64_t> words_;
        ContentStamp stamp_;
    };

    extern template class OccupancyGrid<2>;
    extern template class OccupancyGrid<3>;
}  // namespace aoctomap
