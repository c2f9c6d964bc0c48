#pragma once
// The successor masks of 3D JPS by (direction, window), computed on first use and kept: a 3D
// window has up to 64 bits, too many for the full table 2D uses. Open addressing with linear
// probing in one flat array, so that a lookup is one cache line (a std::unordered_map per
// direction, a bucket and a node to chase, was about a tenth of a Warframe query). Entries are
// never removed; the table doubles at half load.

#include <bit>
#include <cstdint>
#include <vector>

namespace aoctomap::search_detail
{
    class SuccessorCache
    {
    public:
        /// The mask for (window, code), from compute() the first time it is asked for.
        template <typename Compute>
        std::uint32_t get(std::uint64_t window, int code, Compute &&compute)
        {
            if (2 * (used_ + 1) > slots_.size())
                resize(slots_.empty() ? kInitialSlots : 2 * slots_.size());
            const auto tag = static_cast<std::uint32_t>(code) + 1;
            for (std::size_t at = home(window, tag);; at = (at + 1) & (slots_.size() - 1))
            {
                Slot &slot = slots_[at];
                if (slot.tag == tag && slot.window == window)
                    return slot.mask;
                if (slot.tag == 0)
                {
                    slot = Slot{window, tag, compute()};
                    ++used_;
                    return slot.mask;
                }
            }
        }

        std::size_t size() const { return used_; }

    private:
        static constexpr std::size_t kInitialSlots = 1u << 12;

        struct Slot
        {
            std::uint64_t window = 0;
            /// The direction code + 1; 0 marks an empty slot.
            std::uint32_t tag = 0;
            std::uint32_t mask = 0;
        };

        std::size_t home(std::uint64_t window, std::uint32_t tag) const
        {
            // Fibonacci hashing of the window with the direction folded into its top bits.
            return static_cast<std::size_t>(((window ^ (std::uint64_t{tag} << 58)) * 0x9E3779B97F4A7C15ULL) >> shift_);
        }

        void resize(std::size_t count)
        {
            std::vector<Slot> old = std::move(slots_);
            slots_.assign(count, Slot{});
            shift_ = 64 - std::countr_zero(count);
            for (const Slot &slot : old)
                if (slot.tag != 0)
                {
                    std::size_t at = home(slot.window, slot.tag);
                    while (slots_[at].tag != 0)
                        at = (at + 1) & (count - 1);
                    slots_[at] = slot;
                }
        }

        std::vector<Slot> slots_;
        std::size_t used_ = 0;
        int shift_ = 64;
    };
}  // namespace aoctomap::search_detail
