#pragma once
// An allocator for the large flat arrays (points, nodes, sort buffers): blocks of 2 MiB and more are
// 2 MiB-aligned mappings advised for transparent huge pages. On virtual machines a first touch of a
// 4 KiB page can cost tens of microseconds; for a 1.2M-point tree that alone took longer than the
// build itself, and huge pages cut the number of faults 512-fold.
//
// Even a huge page's first touch is dear there (0.1 to 3 ms each, as the host backs it), so freed
// large blocks are kept in a small process-wide cache and handed to the next large allocation:
// rebuilding a tree (a planner does, scan after scan) then writes into memory already mapped
// instead of faulting in the same amount afresh. The cache holds at most kCacheBlocks blocks and
// kCacheBytes bytes; beyond that blocks go back to the system.
//
// resize() default-initialises the new elements (no zeroing of integers): the tree's arrays are
// always written in full right after they are sized, and zeroing them first was a wasted pass.
//
// Under AddressSanitizer every block comes from operator new, so overflows stay detectable.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>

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
    inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

#if AOCTOMAP_HUGE_PAGE_MAPPINGS
    /// Large blocks: 2 MiB-aligned anonymous mappings of a multiple of 2 MiB, and the cache of
    /// freed ones. Thread-safe.
    class HugeBlocks
    {
    public:
        static constexpr std::size_t kCacheBlocks = 16;
        static constexpr std::size_t kCacheBytes = std::size_t{512} << 20;

        /// The process's instance, never destroyed (arrays may be freed during static destruction).
        static HugeBlocks &instance()
        {
            static HugeBlocks *blocks = new HugeBlocks;
            return *blocks;
        }

        /// A block of `bytes` (a multiple of kHugePage): the smallest cached one that is large
        /// enough, its excess unmapped, or else a fresh mapping. nullptr if the system has none.
        void *take(std::size_t bytes)
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                std::size_t best = count_;
                for (std::size_t i = 0; i < count_; ++i)
                    if (cached_[i].bytes >= bytes && (best == count_ || cached_[i].bytes < cached_[best].bytes))
                        best = i;
                if (best < count_)
                {
                    const Block block = cached_[best];
                    cached_[best] = cached_[--count_];
                    cachedBytes_ -= block.bytes;
                    if (block.bytes > bytes)
                        munmap(static_cast<char *>(block.address) + bytes, block.bytes - bytes);
                    return block.address;
                }
            }
            // Map one huge page more than asked, then trim to a 2 MiB boundary.
            void *mapped = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (mapped == MAP_FAILED)
                return nullptr;
            char *start = static_cast<char *>(mapped);
            char *aligned = reinterpret_cast<char *>((reinterpret_cast<std::uintptr_t>(start) + kHugePage - 1) / kHugePage * kHugePage);
            if (aligned > start)
                munmap(start, static_cast<std::size_t>(aligned - start));
            const std::size_t tail = static_cast<std::size_t>(start + bytes + kHugePage - (aligned + bytes));
            if (tail > 0)
                munmap(aligned + bytes, tail);
#if defined(MADV_HUGEPAGE)
            madvise(aligned, bytes, MADV_HUGEPAGE);  // advice only: failure just means small pages
#endif
            return aligned;
        }

        /// Returns a block from take(): into the cache while it has room, else to the system.
        void give(void *address, std::size_t bytes) noexcept
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (count_ < kCacheBlocks && cachedBytes_ + bytes <= kCacheBytes)
                {
                    cached_[count_++] = {address, bytes};
                    cachedBytes_ += bytes;
                    return;
                }
            }
            munmap(address, bytes);
        }

    private:
        struct Block
        {
            void *address = nullptr;
            std::size_t bytes = 0;
        };
        std::mutex mutex_;
        std::array<Block, kCacheBlocks> cached_{};
        std::size_t count_ = 0, cachedBytes_ = 0;
    };
#endif

    template <typename T>
    struct HugePageAllocator
    {
        using value_type = T;

        HugePageAllocator() = default;
        template <typename U>
        HugePageAllocator(const HugePageAllocator<U> &) noexcept
        {
        }

        T *allocate(std::size_t n)
        {
            if (n > (static_cast<std::size_t>(-1) - 2 * kHugePage) / sizeof(T))
                throw std::bad_array_new_length();
            const std::size_t bytes = n * sizeof(T);
#if AOCTOMAP_HUGE_PAGE_MAPPINGS
            if (bytes >= kHugePage)
            {
                void *p = HugeBlocks::instance().take(rounded(bytes));
                if (!p)
                    throw std::bad_alloc();
                return static_cast<T *>(p);
            }
#endif
            return static_cast<T *>(::operator new(bytes, std::align_val_t(alignof(T))));
        }

        void deallocate(T *p, std::size_t n) noexcept
        {
#if AOCTOMAP_HUGE_PAGE_MAPPINGS
            if (n * sizeof(T) >= kHugePage)
            {
                HugeBlocks::instance().give(p, rounded(n * sizeof(T)));
                return;
            }
#endif
            ::operator delete(p, std::align_val_t(alignof(T)));
        }

        /// Value-less construction default-initialises (see above); anything else as usual.
        template <typename U>
        void construct(U *p) noexcept(noexcept(::new (static_cast<void *>(p)) U))
        {
            ::new (static_cast<void *>(p)) U;
        }
        template <typename U, typename... Args>
        void construct(U *p, Args &&...args)
        {
            ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
        }

        template <typename U>
        bool operator==(const HugePageAllocator<U> &) const noexcept
        {
            return true;
        }

    private:
        static std::size_t rounded(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }
    };
}  // namespace aoctomap::detail
