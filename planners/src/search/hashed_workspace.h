#pragma once
// The per-cell search records of search_workspace.h in an open-addressing hash table keyed by
// cell index, for searches that touch few cells of a large grid (JPS). A dense array has a record
// for every cell: 2.1 GB for a Warframe map, where JPS touches a few thousand cells, each a cache
// and TLB miss far from the last. Here the records of one query sit together, in a table that
// grows with the cells touched (load at most one half). Each query starts on the first
// kInitialSlots slots again: the memory is kept, but a small query after a large one does not
// spread its records over the large one's table (a p95 Warframe query grows it to tens of MB,
// where every lookup of the following queries was a cache miss). A slot belongs to the current
// query only when its stamp matches, so starting a query is O(1) and no slot is ever deleted
// within one (linear probing needs no tombstones).
//
// node() may insert and so move every record: a reference to a record is valid until the next
// node() call.

#include "search_workspace.h"

#include <bit>

namespace aoctomap::search_detail
{
    template <typename Payload>
    class HashedSearchWorkspace : public SearchState
    {
    public:
        using Record = BasicNodeRecord<Payload>;

        /// Prepares for a query on a grid of `cells` cells.
        void begin(std::size_t cells)
        {
            if (cells >= std::numeric_limits<std::uint32_t>::max())
                throw InvalidArgument("grid of " + std::to_string(cells) + " cells is too large to search (limit 2^32 - 1)");
            if (slots_.empty())
                slots_.assign(kInitialSlots, Slot{});
            if (nextGeneration())
                std::fill(slots_.begin(), slots_.end(), Slot{});
            setCapacity(kInitialSlots);
            used_ = 0;
            clear();
        }

        /// The record of `index`; a cell not yet touched in this query gets one that is not seen().
        Record &node(std::uint32_t index)
        {
            std::size_t at = home(index);
            while (slots_[at].stamp == generation_)
            {
                if (slots_[at].key == index)
                    return slots_[at].record;
                at = (at + 1) & mask_;
            }
            if (2 * (used_ + 1) > mask_ + 1)
            {
                grow();
                return node(index);  // one level deep: the table now has room
            }
            ++used_;
            slots_[at] = Slot{index, generation_, Record{}};
            return slots_[at].record;
        }

        void prefetch(std::uint32_t index) const { __builtin_prefetch(&slots_[home(index)]); }

        /// The slots this query's table spans (at least twice the records in it).
        std::size_t capacity() const { return mask_ + 1; }

        template <typename Grid, typename Cell>
        void parentChain(const Grid &grid, std::uint32_t start, std::uint32_t goal, std::vector<Cell> &out)
        {
            chainParents(*this, grid, start, goal, out);
        }

    private:
        static constexpr std::size_t kInitialSlots = 1u << 12;

        struct Slot
        {
            std::uint32_t key = 0;
            /// The query the slot belongs to; 0 is no query's (generations start at 1).
            std::uint32_t stamp = 0;
            Record record{};
        };

        std::size_t home(std::uint32_t index) const
        {
            // Fibonacci hashing: neighbouring cells land far apart, so runs stay short.
            return static_cast<std::size_t>((index * 0x9E3779B97F4A7C15ULL) >> shift_);
        }

        void setCapacity(std::size_t count)
        {
            mask_ = count - 1;
            shift_ = 64 - std::countr_zero(count);
        }

        /// Doubles the capacity: the live records (all in the first mask_ + 1 slots) are taken
        /// out and put back under the new hash. The slots past the old capacity hold no record
        /// of this query, so they are free.
        void grow()
        {
            const std::size_t capacity = mask_ + 1;
            moved_.clear();
            for (std::size_t at = 0; at < capacity; ++at)
                if (slots_[at].stamp == generation_)
                {
                    moved_.push_back(slots_[at]);
                    slots_[at].stamp = 0;
                }
            if (slots_.size() < 2 * capacity)
                slots_.resize(2 * capacity, Slot{});
            setCapacity(2 * capacity);
            for (const Slot &slot : moved_)
            {
                std::size_t at = home(slot.key);
                while (slots_[at].stamp == generation_)
                    at = (at + 1) & mask_;
                slots_[at] = slot;
            }
        }

        using Slots = std::vector<Slot, detail::HugePageAllocator<Slot>>;
        /// All slots ever allocated; the query uses the first mask_ + 1.
        Slots slots_;
        /// The live records while grow() rehashes them (kept to reuse its memory).
        std::vector<Slot> moved_;
        std::size_t mask_ = 0;
        int shift_ = 64;
        std::size_t used_ = 0;
    };
}  // namespace aoctomap::search_detail
