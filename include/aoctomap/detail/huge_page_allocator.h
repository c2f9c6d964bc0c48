#pragma once
// HugePageAllocator<T>: the allocator of the library's large flat arrays (the tree's points and
// nodes, sort buffers, search records). Large blocks come from huge-page mappings that are cached
// when freed (src/memory/huge_page_allocator.cpp says why); smaller ones from operator new.
//
// resize() default-initialises the new elements (no zeroing of integers): the arrays are always
// written in full right after they are sized, and zeroing them first would be a wasted pass.

#include <cstddef>
#include <new>
#include <utility>

namespace aoctomap::detail
{
    /// At least `bytes` aligned to `alignment`; throws std::bad_alloc when there is no memory.
    void *allocateBlock(std::size_t bytes, std::size_t alignment);
    /// Frees a block from allocateBlock with the same size and alignment.
    void freeBlock(void *block, std::size_t bytes, std::size_t alignment) noexcept;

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
            // Room for the mapping's rounding up to the next 2 MiB.
            if (n > (static_cast<std::size_t>(-1) - (std::size_t{4} << 20)) / sizeof(T))
                throw std::bad_array_new_length();
            return static_cast<T *>(allocateBlock(n * sizeof(T), alignof(T)));
        }

        void deallocate(T *p, std::size_t n) noexcept { freeBlock(p, n * sizeof(T), alignof(T)); }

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
    };
}  // namespace aoctomap::detail
