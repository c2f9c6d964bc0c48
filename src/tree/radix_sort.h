#pragma once
// Internal: a stable LSD radix sort of (prefix, input index) records, for the tree build.
//
// Only the bits that decide a point's leaf are sorted (D * depth of them, not the whole key), and
// records are as narrow as those bits allow: 8 bytes with a 32-bit prefix, 16 with a 64-bit one.
// The caller counts every digit's histogram while it writes the records, so each counting pass is
// one scatter and no extra read; passes whose digit is the same for every record are skipped.

#include "aoctomap/detail/huge_page_allocator.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoctomap::tree_detail
{
    template <typename Prefix>
    struct PrefixRecord
    {
        Prefix prefix;
        std::uint32_t index;
    };

    template <typename Prefix>
    using PrefixRecords = std::vector<PrefixRecord<Prefix>, detail::HugePageAllocator<PrefixRecord<Prefix>>>;

    /// How a prefix of `bits` bits is cut into counting passes: as few as digits of at most
    /// kMaxDigitBits allow, of balanced widths (24 bits: two passes of 12, not 16 + 8). Up to 16
    /// bits is one pass (the build then sorts without records, see AdaptiveTree): 2^16 counters
    /// (256 KiB) still sit in L2.
    struct RadixDigits
    {
        static constexpr int kMaxDigitBits = 12;
        static constexpr int kMaxPasses = 6;  // 64 bits in digits of at least 11

        int passes = 0;
        std::array<int, kMaxPasses> shift{}, width{};

        explicit RadixDigits(int bits)
        {
            passes = bits <= 16 ? (bits > 0 ? 1 : 0) : (bits + kMaxDigitBits - 1) / kMaxDigitBits;
            for (int p = 0, low = 0; p < passes; ++p)
            {
                width[p] = (bits - low + (passes - p) - 1) / (passes - p);
                shift[p] = low;
                low += width[p];
            }
        }
    };

    /// Counters of every pass, filled by the caller: counts[p][digit] for pass p.
    struct RadixHistograms
    {
        std::vector<std::uint32_t> counts;  // passes * 2^width[p], packed
        std::array<std::size_t, RadixDigits::kMaxPasses> offset{};

        explicit RadixHistograms(const RadixDigits &digits)
        {
            std::size_t total = 0;
            for (int p = 0; p < digits.passes; ++p)
            {
                offset[p] = total;
                total += std::size_t{1} << digits.width[p];
            }
            counts.assign(total, 0);
        }

        std::uint32_t *pass(int p) { return counts.data() + offset[p]; }

        /// Counts one prefix in every pass's histogram.
        template <typename Prefix>
        void add(const RadixDigits &digits, Prefix prefix)
        {
            for (int p = 0; p < digits.passes; ++p)
                ++pass(p)[(prefix >> digits.shift[p]) & ((Prefix{1} << digits.width[p]) - 1)];
        }
    };

    /// Sorts `records` stably by prefix, given every pass's histogram of them; `buffer` is scratch
    /// of the same size. On return `records` holds the sorted sequence.
    template <typename Prefix>
    void radixSort(PrefixRecords<Prefix> &records, PrefixRecords<Prefix> &buffer, const RadixDigits &digits,
                   RadixHistograms &histograms)
    {
        const std::size_t n = records.size();
        buffer.resize(n);
        for (int p = 0; p < digits.passes; ++p)
        {
            std::uint32_t *start = histograms.pass(p);
            const std::size_t buckets = std::size_t{1} << digits.width[p];
            if (std::find(start, start + buckets, static_cast<std::uint32_t>(n)) != start + buckets)
                continue;  // one digit for all: the pass would change nothing
            // Counts -> first slot of each digit.
            std::uint32_t sum = 0;
            for (std::size_t d = 0; d < buckets; ++d)
            {
                const std::uint32_t count = start[d];
                start[d] = sum;
                sum += count;
            }
            const int shift = digits.shift[p];
            const Prefix mask = (Prefix{1} << digits.width[p]) - 1;
            const PrefixRecord<Prefix> *in = records.data();
            PrefixRecord<Prefix> *out = buffer.data();
            for (std::size_t i = 0; i < n; ++i)
                out[start[(in[i].prefix >> shift) & mask]++] = in[i];
            records.swap(buffer);
        }
    }
}  // namespace aoctomap::tree_detail
