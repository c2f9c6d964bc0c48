// The blocks behind HugePageAllocator (include/aoctomap/detail/huge_page_allocator.h).
//
// Blocks of 2 MiB and more are 2 MiB-aligned mappings advised for transparent huge pages. On
// virtual machines a first touch of a 4 KiB page can cost tens of microseconds; for a 1.2M-point
// tree that alone took longer than the build itself, and huge pages cut the number of faults
// 512-fold.
//
// Even a huge page's first touch is dear there (0.1 to 3 ms each, as the host backs it), so freed
// blocks of kLargeBlock and more (smaller ones are plain mappings, in 64 KiB steps) are kept in a
// small process-wide cache and handed to the next allocation they fit: rebuilding a tree (a planner
// does, scan after scan) then writes into memory already mapped instead of faulting in the same
// amount afresh. malloc would not do that reliably: it maps and unmaps blocks of this size as its
// thresholds move, and a 110k-point build was seen to take 5x longer for its page faults. The cache
// holds at most kCacheBlocks blocks and kCacheBytes bytes; beyond that the oldest go back to the
// system.
//
// Under AddressSanitizer every block comes from operator new, so overflows stay detectable.

#include "aoctomap/detail/huge_page_allocator.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <mutex>
#include <new>
#include <unordered_map>

#if defined(__SANITIZE_ADDRESS__)
#define AOCTOMAP_HUGE_PAGE_MAPPINGS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AOCTOMAP_HUGE_PAGE_MAPPINGS 0
#endif
#endif
#if !defined(AOCTOMAP_HUGE_PAGE_MAPPINGS) && defined(__linux__)
#define AOCTOMAP_HUGE_PAGE_MAPPINGS 1
#endif
#if !defined(AOCTOMAP_HUGE_PAGE_MAPPINGS)
#define AOCTOMAP_HUGE_PAGE_MAPPINGS 0
#endif

#if AOCTOMAP_HUGE_PAGE_MAPPINGS
#include <sys/mman.h>
#endif

namespace aoctomap::detail
{
    namespace
    {
#if AOCTOMAP_HUGE_PAGE_MAPPINGS
        constexpr std::size_t kHugePage = std::size_t{2} << 20;
        /// Blocks from this size on are mappings of their own, and cached when freed. glibc maps
        /// blocks from 128 KiB on afresh and trims its heap's freed top from 128 KiB on: a scan
        /// update's per-frame arrays of 64-256 KiB (a 32k-ray index's bins and tables) faulted in
        /// about 50 pages a frame that way on one thread, 1.3 ms of a 6 ms update.
        constexpr std::size_t kLargeBlock = std::size_t{64} << 10;

        /// Large blocks: 2 MiB-aligned anonymous mappings of a multiple of 2 MiB, and the cache of
        /// freed ones. Thread-safe.
        class HugeBlocks
        {
        public:
            static constexpr std::size_t kCacheBlocks = 64;
            static constexpr std::size_t kCacheBytes = std::size_t{512} << 20;

            /// The process's instance, never destroyed (arrays may be freed during static destruction).
            static HugeBlocks &instance()
            {
                static HugeBlocks *blocks = new HugeBlocks;
                return *blocks;
            }

            /// A block of at least `bytes` (from rounded()): the smallest cached one that is
            /// large enough but not over twice as large (a block is reused whole: trimming it would
            /// unmap memory already faulted in), or else a fresh mapping. nullptr if the system has none.
            void *take(std::size_t bytes)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                std::size_t best = count_;
                for (std::size_t i = 0; i < count_; ++i)
                    if (cached_[i].bytes >= bytes && cached_[i].bytes / 2 <= bytes &&
                        (best == count_ || cached_[i].bytes < cached_[best].bytes))
                        best = i;
                Block block;
                if (best < count_)
                {
                    block = cached_[best];
                    std::copy(cached_.begin() + best + 1, cached_.begin() + count_, cached_.begin() + best);
                    --count_;
                    cachedBytes_ -= block.bytes;
                }
                else
                {
                    block = {map(bytes), bytes};
                    if (!block.address)
                        return nullptr;
                }
                try
                {
                    live_.emplace(block.address, block.bytes);
                }
                catch (...)
                {
                    munmap(block.address, block.bytes);
                    throw;
                }
                return block.address;
            }

            /// Returns a block from take() into the cache, the oldest cached blocks going back to the
            /// system to make room.
            void give(void *address) noexcept
            {
                std::lock_guard<std::mutex> lock(mutex_);
                const auto found = live_.find(address);
                const Block block{address, found->second};
                live_.erase(found);
                if (block.bytes > kCacheBytes)
                {
                    munmap(block.address, block.bytes);
                    return;
                }
                while (count_ == kCacheBlocks || cachedBytes_ + block.bytes > kCacheBytes)
                {
                    munmap(cached_[0].address, cached_[0].bytes);
                    cachedBytes_ -= cached_[0].bytes;
                    std::copy(cached_.begin() + 1, cached_.begin() + count_, cached_.begin());
                    --count_;
                }
                cached_[count_++] = block;
                cachedBytes_ += block.bytes;
            }

        private:
            struct Block
            {
                void *address = nullptr;
                std::size_t bytes = 0;
            };

            /// A fresh mapping; from 2 MiB on, one huge page more than asked, trimmed to a 2 MiB
            /// boundary and advised for huge pages.
            static void *map(std::size_t bytes)
            {
                if (bytes < kHugePage)
                {
                    void *mapped = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
                    return mapped == MAP_FAILED ? nullptr : mapped;
                }
                void *mapped = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
                if (mapped == MAP_FAILED)
                    return nullptr;
                char *start = static_cast<char *>(mapped);
                char *aligned =
                    reinterpret_cast<char *>((reinterpret_cast<std::uintptr_t>(start) + kHugePage - 1) / kHugePage * kHugePage);
                if (aligned > start)
                    munmap(start, static_cast<std::size_t>(aligned - start));
                const std::size_t tail = kHugePage - static_cast<std::size_t>(aligned - start);
                if (tail > 0)
                    munmap(aligned + bytes, tail);
#if defined(MADV_HUGEPAGE)
                madvise(aligned, bytes, MADV_HUGEPAGE);  // advice only: failure just means small pages
#endif
                return aligned;
            }

            std::mutex mutex_;
            std::array<Block, kCacheBlocks> cached_{};  // oldest first
            std::size_t count_ = 0, cachedBytes_ = 0;
            std::unordered_map<void *, std::size_t> live_;  // blocks handed out, by address: their size
        };

        /// Block sizes: multiples of 2 MiB from 2 MiB on, of 64 KiB below.
        std::size_t rounded(std::size_t bytes)
        {
            const std::size_t step = bytes >= kHugePage ? kHugePage : std::size_t{64} << 10;
            return (bytes + step - 1) / step * step;
        }
#endif
    }  // namespace

    void *allocateBlock(std::size_t bytes, std::size_t alignment)
    {
#if AOCTOMAP_HUGE_PAGE_MAPPINGS
        if (bytes >= kLargeBlock)
        {
            void *p = HugeBlocks::instance().take(rounded(bytes));
            if (!p)
                throw std::bad_alloc();
            return p;
        }
#endif
        return ::operator new(bytes, std::align_val_t(alignment));
    }

    void freeBlock(void *block, [[maybe_unused]] std::size_t bytes, std::size_t alignment) noexcept
    {
#if AOCTOMAP_HUGE_PAGE_MAPPINGS
        if (bytes >= kLargeBlock)
        {
            HugeBlocks::instance().give(block);
            return;
        }
#endif
        ::operator delete(block, std::align_val_t(alignment));
    }
}  // namespace aoctomap::detail
