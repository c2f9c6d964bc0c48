#pragma once
// Per-cell search records sized to the grid and reused across queries. A record belongs to the
// current query only when its generation matches, so starting a query costs O(1), not O(cells).
// The open list is a binary heap in a vector that keeps its capacity; stale entries (a cell whose
// g improved after it was pushed) are skipped when popped.

#include "aoctomap/detail/huge_page_allocator.h"
#include "aoctomap/error.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace aoctomap::search_detail
{
    /// Nothing beyond g, parent and state (A*, Lazy Theta*).
    struct NoPayload
    {
    };

    /// Payload is what a search keeps per cell beyond g, parent and state. It lives in the same
    /// record, so a node costs one cache miss however much the search tracks: JPS touches cells
    /// far apart on large grids, and three separate arrays made three misses per relaxation.
    template <typename Payload>
    struct BasicNodeRecord
    {
        double g = 0.0;
        std::uint32_t parent = 0;
        /// 2 * generation + 1 once expanded, 2 * generation while open.
        std::uint32_t state = 0;
        [[no_unique_address]] Payload payload{};
    };
    using NodeRecord = BasicNodeRecord<NoPayload>;

    struct OpenEntry
    {
        OpenEntry(double fValue, double gValue, std::uint32_t cell)
          : fKey(static_cast<std::int64_t>(std::nearbyint(fValue * kFScale))), g(gValue), index(cell)
        {
        }

        /// f in units of 2^-32. Sums of 1, sqrt(2) and sqrt(3) along different paths to the same
        /// f differ in the last bits; ordered on raw doubles, that noise would decide the ties
        /// instead of the larger-g rule, and on open 3D ground A* would then expand whole plateaus
        /// of equal f. The quantum is far below any difference between distinct path costs.
        static constexpr double kFScale = 4294967296.0;
        std::int64_t fKey;
        double g;
        std::uint32_t index;
    };

    template <typename Payload>
    class BasicSearchWorkspace
    {
    public:
        using Record = BasicNodeRecord<Payload>;

        /// Prepares for a query on a grid of `cells` cells.
        void begin(std::size_t cells)
        {
            if (cells >= std::numeric_limits<std::uint32_t>::max())
                throw InvalidArgument("grid of " + std::to_string(cells) + " cells is too large to search (limit 2^32 - 1)");
            if (nodes_.size() != cells)
            {
                nodes_.assign(cells, Record{});
                generation_ = 0;
            }
            if (++generation_ >= (1u << 31))
            {
                std::fill(nodes_.begin(), nodes_.end(), Record{});
                generation_ = 1;
            }
            open_.clear();
        }

        bool seen(std::uint32_t index) const { return (nodes_[index].state >> 1) == generation_; }
        bool closed(std::uint32_t index) const { return nodes_[index].state == 2 * generation_ + 1; }
        Record &node(std::uint32_t index) { return nodes_[index]; }

        void open(std::uint32_t index, double g, std::uint32_t parent, double h)
        {
            Record &record = nodes_[index];
            record.g = g;
            record.parent = parent;
            record.state = 2 * generation_;
            push(OpenEntry{g + h, g, index});
        }
        void close(std::uint32_t index) { nodes_[index].state = 2 * generation_ + 1; }

        /// Replaces out with the cells of the parent chain from start to goal (both included).
        template <typename Grid, typename Cell>
        void parentChain(const Grid &grid, std::uint32_t start, std::uint32_t goal, std::vector<Cell> &out) const
        {
            out.clear();
            for (std::uint32_t index = goal;; index = nodes_[index].parent)
            {
                out.push_back(grid.cellAt(index));
                if (index == start)
                    break;
            }
            std::reverse(out.begin(), out.end());
        }
        void reopen(std::uint32_t index) { nodes_[index].state = 2 * generation_; }

        void push(const OpenEntry &entry)
        {
            open_.push_back(entry);
            std::push_heap(open_.begin(), open_.end(), Worse{});
        }
        bool empty() const { return open_.empty(); }
        OpenEntry pop()
        {
            std::pop_heap(open_.begin(), open_.end(), Worse{});
            const OpenEntry top = open_.back();
            open_.pop_back();
            return top;
        }

    private:
        /// Smallest f first; among equal f the larger g (deeper node) first, which reaches the
        /// goal with fewer expansions on open ground.
        /// (A function object rather than a function, so the heap operations inline it.)
        struct Worse
        {
            bool operator()(const OpenEntry &a, const OpenEntry &b) const
            {
                if (a.fKey != b.fKey)
                    return a.fKey > b.fKey;
                return a.g < b.g;
            }
        };

        std::vector<Record, detail::HugePageAllocator<Record>> nodes_;
        std::vector<OpenEntry> open_;
        std::uint32_t generation_ = 0;
    };

    /// The workspace of A* and Lazy Theta* (a class, so the public headers can declare it).
    class SearchWorkspace : public BasicSearchWorkspace<NoPayload>
    {
    };
}  // namespace aoctomap::search_detail
