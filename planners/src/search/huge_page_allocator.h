#pragma once
// An allocator that asks Linux for transparent huge pages (madvise MADV_HUGEPAGE) on blocks of
// 2 MiB and more. The per-cell search records of a 512 x 512 grid span about 1500 small pages
// and a Warframe map's about 500,000, and a search touches them in no particular order, so with
// small pages most record reads also miss the TLB. Where THP is off (or not Linux) the advice is
// ignored and the block behaves like any other.

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace aoctomap::search_detail
{
    template <typename T>
    struct HugePageAllocator
    {
        using value_type = T;
        static constexpr std::size_t kHugePage = std::size_t{2} << 20;

        HugePageAllocator() = default;
        template <typename U>
        HugePageAllocator(const HugePageAllocator<U> &) noexcept
        {
        }

        T *allocate(std::size_t n)
        {
            const std::size_t bytes = n * sizeof(T);
            if (bytes < kHugePage)
                return static_cast<T *>(::operator new(bytes));
            const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
            void *block = std::aligned_alloc(kHugePage, rounded);
            if (block == nullptr)
                throw std::bad_alloc();
#if defined(__linux__)
            // Before the first touch, so the pages are huge from the start.
            madvise(block, rounded, MADV_HUGEPAGE);
#endif
            return static_cast<T *>(block);
        }

        void deallocate(T *block, std::size_t n) noexcept
        {
            if (n * sizeof(T) < kHugePage)
                ::operator delete(block);
            else
                std::free(block);
        }

        template <typename U>
        bool operator==(const HugePageAllocator<U> &) const noexcept
        {
            return true;
        }
    };
}  // namespace aoctomap::search_detail
