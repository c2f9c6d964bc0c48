#pragma once
// Per-cell search records sized to the grid and reused across queries. A record belongs to the
// current query only when its generation matches, so starting a query costs O(1), not O(cells).
// The open list is a binary heap in a vector that keeps its capacity; stale entries (a cell whose
// g improved after it was pushed) are skipped when popped. (hashed_workspace.h keeps the same
// records in a hash table instead, for searches that touch few cells of a large grid.)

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
          : fKey(static_cast<std::int64_t>(roundToInteger(fValue * kFScale)))
          , g(gValue)
          , index(cell)
        {
        }

        /// f in units of 2^-32. Sums of 1, sqrt(2) and sqrt(3) along different paths to the same
        /// f differ in the last bits; ordered on raw doubles, that noise would decide the ties
        /// instead of the larger-g rule, and on open 3D ground A* would then expand whole plateaus
        /// of equal f. The quantum is far below any difference between distinct path costs.
        static constexpr double kFScale = 4294967296.0;
        /// std::nearbyint in the default rounding mode (to nearest, ties to even), without its
        /// library call: x86-64 before SSE4.1 has no rounding instruction, and the call was a tenth
        /// of a 3D relaxation. Adding and subtracting 1.5 * 2^52 drops the fraction; exact for
        /// |x| < 2^51 (f below 2^19 cells), beyond that still monotone, which is all an order needs.
        static double roundToInteger(double x)
        {
            constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52
            return (x + kShift) - kShift;
        }
        std::int64_t fKey;
        double g;
        std::uint32_t index;
    };

    /// The open list: a binary heap in a vector that keeps its capacity.
    class OpenList
    {
    public:
        void clear() { open_.clear(); }
        bool empty() const { return open_.empty(); }
        void push(const OpenEntry &entry)
        {
            // std::push_heap's sift-up, with the new entry kept in registers: push_heap reads it
            // back from the slot just written, a load the stores before it cannot forward (a
            // stall of about a tenth of a 3D relaxation). Same moves, same heap.
            std::size_t hole = open_.size();
            open_.push_back(entry);
            while (hole > 0)
            {
                const std::size_t parent = (hole - 1) / 2;
                if (!Worse{}(open_[parent], entry))
                    break;
                open_[hole] = open_[parent];
                hole = parent;
            }
            open_[hole] = entry;
        }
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
        std::vector<OpenEntry> open_;
    };

    /// What both workspaces share: the open list and the record states, 2 * generation while
    /// open, 2 * generation + 1 once expanded; any other value is a record of an earlier query.
    class SearchState : public OpenList
    {
    public:
        template <typename Record>
        bool seen(const Record &record) const
        {
            return (record.state >> 1) == generation_;
        }
        template <typename Record>
        bool closed(const Record &record) const
        {
            return record.state == 2 * generation_ + 1;
        }
        /// Opens the record of cell `index` at cost g from parent, and pushes it with f = g + h.
        template <typename Record>
        void open(Record &record, std::uint32_t index, double g, std::uint32_t parent, double h)
        {
            record.g = g;
            record.parent = parent;
            record.state = 2 * generation_;
            push(OpenEntry{g + h, g, index});
        }
        template <typename Record>
        void close(Record &record) const
        {
            record.state = 2 * generation_ + 1;
        }
        template <typename Record>
        void reopen(Record &record) const
        {
            record.state = 2 * generation_;
        }

    protected:
        /// Starts the next query; true when the counter wrapped and every record must be reset.
        bool nextGeneration()
        {
            if (++generation_ < (1u << 31))
                return false;
            generation_ = 1;
            return true;
        }
        std::uint32_t generation_ = 0;
    };

    /// The cells of the parent chain from start to goal (both included), in that order.
    template <typename Workspace, typename Grid, typename Cell>
    void chainParents(Workspace &ws, const Grid &grid, std::uint32_t start, std::uint32_t goal, std::vector<Cell> &out)
    {
        out.clear();
        for (std::uint32_t index = goal;; index = ws.node(index).parent)
        {
            out.push_back(grid.cellAt(index));
            if (index == start)
                break;
        }
        std::reverse(out.begin(), out.end());
    }

    /// Records in one array indexed by cell: a lookup is one load, the memory is the grid's size.
    template <typename Payload>
    class BasicSearchWorkspace : public SearchState
    {
    public:
        using Record = BasicNodeRecord<Payload>;
        using SearchState::close;
        using SearchState::closed;
        using SearchState::open;
        using SearchState::reopen;
        using SearchState::seen;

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
            if (nextGeneration())
                std::fill(nodes_.begin(), nodes_.end(), Record{});
            clear();
        }

        bool seen(std::uint32_t index) const { return seen(nodes_[index]); }
        bool closed(std::uint32_t index) const { return closed(nodes_[index]); }
        Record &node(std::uint32_t index) { return nodes_[index]; }
        void prefetch(std::uint32_t index) const { __builtin_prefetch(&nodes_[index]); }

        void open(std::uint32_t index, double g, std::uint32_t parent, double h) { open(nodes_[index], index, g, parent, h); }
        void close(std::uint32_t index) { close(nodes_[index]); }
        void reopen(std::uint32_t index) { reopen(nodes_[index]); }

        /// Replaces out with the cells of the parent chain from start to goal (both included).
        template <typename Grid, typename Cell>
        void parentChain(const Grid &grid, std::uint32_t start, std::uint32_t goal, std::vector<Cell> &out)
        {
            chainParents(*this, grid, start, goal, out);
        }

    private:
        std::vector<Record, detail::HugePageAllocator<Record>> nodes_;
    };

    /// The workspace of A* and Lazy Theta* (a class, so the public headers can declare it).
    class SearchWorkspace : public BasicSearchWorkspace<NoPayload>
    {
    };
}  // namespace aoctomap::search_detail
