#pragma once
// An allocator for the large flat arrays (points, keys, sort buffers): blocks of 2 MiB and more are
// 2 MiB-aligned and advised for transparent huge pages. On virtual machines a first touch of a
// 4 KiB page can cost tens of microseconds; for a 1.2M-point tree that alone took longer than the
// build itself, and huge pages cut the number of faults 512-fold.

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace aoctomap::detail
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
            if (n > static_cast<std::size_t>(-1) / sizeof(T))
                throw std::bad_array_new_length();
            const std::size_t bytes = n * sizeof(T);
            if (bytes < kHugePage)
                return static_cast<T *>(::operator new(bytes, std::align_val_t(alignof(T))));
            const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
            void *p = std::aligned_alloc(kHugePage, rounded);
            if (!p)
                throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
            madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means small pages
#endif
            return static_cast<T *>(p);
        }

        void deallocate(T *p, std::size_t n) noexcept
        {
            if (n * sizeof(T) < kHugePage)
                ::operator delete(p, std::align_val_t(alignof(T)));
            else
                std::free(p);
        }

        template <typename U>
        bool operator==(const HugePageAllocator<U> &) const noexcept
        {
            return true;
        }
    };
}  // namespace aoctomap::detail
