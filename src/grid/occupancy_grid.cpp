#include "aoctomap/grid/occupancy_grid.h"

#include "aoctomap/error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <string>

namespace aoctomap
{
    namespace
    {
        /// A content stamp no other grid holds: a new owner, no changes yet.
        ContentStamp freshStamp()
        {
            static std::atomic<std::uint64_t> next{1};
            return {next.fetch_add(1, std::memory_order_relaxed), 0};
        }
    }  // namespace

    template <int D>
    OccupancyGrid<D>::OccupancyGrid()
      : stamp_(freshStamp())
    {
    }

    template <int D>
    OccupancyGrid<D>::OccupancyGrid(const OccupancyGrid &other)
      : dims_(other.dims_)
      , cellSize_(other.cellSize_)
      , origin_(other.origin_)
      , wordsPerRow_(other.wordsPerRow_)
      , words_(other.words_)
      , stamp_(freshStamp())
    {
    }

    template <int D>
    OccupancyGrid<D>::OccupancyGrid(OccupancyGrid &&other) noexcept
      : dims_(other.dims_)
      , cellSize_(other.cellSize_)
      , origin_(other.origin_)
      , wordsPerRow_(other.wordsPerRow_)
      , words_(std::move(other.words_))
      , stamp_(freshStamp())
    {
        other.stamp_ = freshStamp();
    }

    template <int D>
    OccupancyGrid<D> &OccupancyGrid<D>::operator=(const OccupancyGrid &other)
    {
        if (this != &other)
        {
            OccupancyGrid copy(other);
            *this = std::move(copy);
        }
        return *this;
    }

    template <int D>
    OccupancyGrid<D> &OccupancyGrid<D>::operator=(OccupancyGrid &&other) noexcept
    {
        dims_ = other.dims_;
        cellSize_ = other.cellSize_;
        origin_ = other.origin_;
        wordsPerRow_ = other.wordsPerRow_;
        words_ = std::move(other.words_);
        stamp_ = freshStamp();
        other.stamp_ = freshStamp();
        return *this;
    }

    template <int D>
    OccupancyGrid<D>::OccupancyGrid(const Cell &dims, double cellSize, const Vector &origin)
      : dims_(dims)
      , cellSize_(cellSize)
      , origin_(origin)
      , stamp_(freshStamp())
    {
        if (!(cellSize > 0) || !std::isfinite(cellSize))
            throw InvalidArgument("grid cell size " + std::to_string(cellSize) + " must be finite and > 0");
        if (!origin.allFinite())
            throw InvalidArgument("grid origin must be finite");
        // Bounded so that every linear and bit index fits comfortably in 64 bits.
        constexpr double maxCells = 1e11;
        double cells = 1;
        for (int axis = 0; axis < D; ++axis)
        {
            if (dims[axis] < 1)
                throw InvalidArgument("grid dimension " + std::to_string(axis) + " is " + std::to_string(dims[axis]) +
                                      ", expected >= 1");
            cells *= dims[axis];
        }
        if (cells > maxCells)
            throw InvalidArgument("grid of " + std::to_string(cells) + " cells exceeds the limit of 1e11");
        wordsPerRow_ = (static_cast<std::size_t>(dims[0]) + 63) / 64;
        std::size_t rows = 1;
        for (int axis = 1; axis < D; ++axis)
            rows *= static_cast<std::size_t>(dims[axis]);
        words_.assign(rows * wordsPerRow_, 0);
        // Padding past the last column reads as occupied.
        const unsigned tail = static_cast<unsigned>(dims[0] % 64);
        if (tail != 0)
        {
            const std::uint64_t padding = ~std::uint64_t{0} << tail;
            for (std::size_t row = 0; row < rows; ++row)
                words_[row * wordsPerRow_ + wordsPerRow_ - 1] = padding;
        }
    }

    template <int D>
    std::size_t OccupancyGrid<D>::cellCount() const
    {
        if (words_.empty())
            return 0;
        std::size_t count = 1;
        for (int axis = 0; axis < D; ++axis)
            count *= static_cast<std::size_t>(dims_[axis]);
        return count;
    }

    template <int D>
    std::size_t OccupancyGrid<D>::occupiedCount() const
    {
        std::size_t bits = 0;
        for (const std::uint64_t word : words_)
            bits += static_cast<std::size_t>(std::popcount(word));
        const std::size_t rows = wordsPerRow_ ? words_.size() / wordsPerRow_ : 0;
        const std::size_t paddingPerRow = wordsPerRow_ * 64 - static_cast<std::size_t>(dims_[0]);
        return bits - rows * (wordsPerRow_ ? paddingPerRow : 0);
    }

    template <int D>
    void OccupancyGrid<D>::setOccupied(const Cell &cell, bool value)
    {
        if (!inside(cell))
            return;
        ++stamp_.revision;
        const std::size_t bit = bitIndex(cell);
        const std::uint64_t mask = std::uint64_t{1} << (bit & 63);
        if (value)
            words_[bit >> 6] |= mask;
        else
            words_[bit >> 6] &= ~mask;
    }

    namespace
    {
        /// Bits lo..hi (inclusive, 0..63) of a word.
        std::uint64_t bitRange(int lo, int hi)
        {
            const std::uint64_t upTo = hi == 63 ? ~std::uint64_t{0} : (std::uint64_t{1} << (hi + 1)) - 1;
            return upTo & (~std::uint64_t{0} << lo);
        }

        /// Calls visit(word, mask) for the words of the columns a..b (inclusive, a <= b) of a row.
        template <typename Visit>
        void forEachWordOfColumns(int a, int b, Visit &&visit)
        {
            for (int word = a >> 6; word <= b >> 6; ++word)
                visit(static_cast<std::size_t>(word), bitRange(word == a >> 6 ? a & 63 : 0, word == b >> 6 ? b & 63 : 63));
        }
    }  // namespace

    template <int D>
    template <typename Visit>
    void OccupancyGrid<D>::forEachWordIn(Cell lo, Cell hi, Visit &&visit) const
    {
        for (int axis = 0; axis < D; ++axis)
        {
            lo[axis] = std::max(lo[axis], 0);
            hi[axis] = std::min(hi[axis], dims_[axis] - 1);
            if (lo[axis] > hi[axis])
                return;
        }
        Cell rowLo = lo, rowHi = hi;
        rowHi[0] = rowLo[0];
        forEachCellIn(rowLo, rowHi, [&](const Cell &row) {
            const std::size_t offset = rowOffset(row);
            forEachWordOfColumns(lo[0], hi[0], [&](std::size_t word, std::uint64_t mask) { visit(offset + word, mask); });
        });
    }

    template <int D>
    void OccupancyGrid<D>::fillBox(Cell lo, Cell hi, bool value)
    {
        ++stamp_.revision;
        forEachWordIn(lo, hi, [&](std::size_t word, std::uint64_t mask) {
            words_[word] = value ? words_[word] | mask : words_[word] & ~mask;
        });
    }

    template <int D>
    bool OccupancyGrid<D>::anyOccupiedIn(Cell lo, Cell hi) const
    {
        bool any = false;
        forEachWordIn(lo, hi, [&](std::size_t word, std::uint64_t mask) { any = any || (words_[word] & mask); });
        return any;
    }

    template <int D>
    void OccupancyGrid<D>::markCellsWithin(const Vector &p, double r)
    {
        Cell last;
        for (int axis = 0; axis < D; ++axis)
            last[axis] = dims_[axis] - 1;
        forEachCellWithin(origin_, cellSize_, p, r, Cell{}, last, [&](const Cell &cell) { setOccupied(cell); });
    }

    template <int D>
    void OccupancyGrid<D>::markCellsNearBox(const Vector &lo, const Vector &hi, double r)
    {
        ++stamp_.revision;
        // A row is one interval of words, written directly: this runs once per row of every grown
        // leaf box of a planning grid.
        forEachRowNearBox(lo, hi, r, [&](const Cell &row, int a, int b) {
            std::uint64_t *words = words_.data() + rowOffset(row);
            forEachWordOfColumns(a, b, [&](std::size_t word, std::uint64_t mask) { words[word] |= mask; });
        });
    }

    template <int D>
    typename OccupancyGrid<D>::Cell OccupancyGrid<D>::cellOf(const Vector &p) const
    {
        Cell cell;
        for (int axis = 0; axis < D; ++axis)
            cell[axis] = floorCell(p[axis], origin_[axis], cellSize_);
        return cell;
    }

    template <int D>
    bool OccupancyGrid<D>::operator==(const OccupancyGrid &other) const
    {
        return dims_ == other.dims_ && cellSize_ == other.cellSize_ && origin_ == other.origin_ && words_ == other.words_;
    }

    template <int D>
    OccupancyGrid<D> &OccupancyGrid<D>::operator|=(const OccupancyGrid &other)
    {
        if (dims_ != other.dims_ || cellSize_ != other.cellSize_ || origin_ != other.origin_)
            throw InvalidArgument("OccupancyGrid |=: the grids differ in dims, cell size or origin");
        ++stamp_.revision;
        for (std::size_t w = 0; w < words_.size(); ++w)
            words_[w] |= other.words_[w];
        return *this;
    }

    template class OccupancyGrid<2>;
    template class OccupancyGrid<3>;
}  // namespace aoctomap
