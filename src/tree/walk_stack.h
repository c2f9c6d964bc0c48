#pragma once
// WalkStack: the explicit stack of the tree's depth-first walks, of fixed capacity, so a walk's
// depth does not grow the call stack and a walk allocates nothing.

#include "aoctomap/tree/adaptive_tree.h"

#include <array>
#include <cassert>
#include <cstddef>

namespace aoctomap::tree_detail
{
    /// The stack of a depth-first walk that pushes a node's children when it pops the node:
    /// at most 2^D - 1 siblings wait on each level above, so kMaxDepth levels bound it.
    template <typename T, int D>
    class WalkStack
    {
    public:
        explicit WalkStack(const T &root) { push(root); }
        bool empty() const { return size_ == 0; }
        void push(const T &item)
        {
            assert(size_ < kCapacity);
            items_[size_++] = item;
        }
        T pop() { return items_[--size_]; }

    private:
        static constexpr std::size_t kCapacity = AdaptiveTree<D>::kMaxDepth * ((std::size_t{1} << D) - 1) + 1;
        std::array<T, kCapacity> items_;
        std::size_t size_ = 0;
    };
}  // namespace aoctomap::tree_detail
