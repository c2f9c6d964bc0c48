#pragma once
// Internal: LSD radix sort of (key, payload) records on a bit field of the key. Linear in the
// number of records, stable, and passes whose digit is the same for every record are skipped.

#include "aoctomap/detail/huge_page_allocator.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoctomap::tree_detail
{
    struct KeyedSlot
    {
        std::uint64_t key;
        std::uint32_t index;
    };

    using KeyedSlots = std::vector<KeyedSlot, detail::HugePageAllocator<KeyedSlot>>;

    /// Sorts by (key >> shift) & ((1 << bits) - 1), bits <= 64 - shift, 8 bits per pass.
    /// `buffer` is scratch space, kept by callers that sort many small ranges.
    inline void radixSort(KeyedSlots &records, int shift, int bits, KeyedSlots &buffer)
    {
        buffer.resize(records.size());
        for (int low = 0; low < bits; low += 8)
        {
            const int width = bits - low < 8 ? bits - low : 8;
            const int digitShift = shift + low;
            const std::uint64_t mask = (std::uint64_t{1} << width) - 1;
            std::array<std::size_t, 257> start{};
            for (const KeyedSlot &r : records)
                ++start[((r.key >> digitShift) & mask) + 1];
            bool trivial = false;
            for (std::size_t d = 1; d <= 256; ++d)
                if (start[d] == records.size())
                    trivial = true;
            if (trivial)
                continue;
            for (std::size_t d = 1; d <= 256; ++d)
                start[d] += start[d - 1];
            for (const KeyedSlot &r : records)
                buffer[start[(r.key >> digitShift) & mask]++] = r;
            records.swap(buffer);
        }
    }

    inline void radixSort(KeyedSlots &records, int shift, int bits)
    {
        KeyedSlots buffer;
        radixSort(records, shift, bits, buffer);
    }
}  // namespace aoctomap::tree_detail
