#pragma once
// The Python Tree: an AdaptiveTree of 2 or 3 dimensions behind one class, with the lock and the
// revision that let planners and grids made from it refuse a tree changed under them.

#include "aoctomap/tree/adaptive_tree.h"

#include <cstdint>
#include <mutex>
#include <shared_mutex>
#include <variant>

namespace aoctomap::python
{
    class PyTree
    {
    public:
        template <int D>
        explicit PyTree(AdaptiveTree<D> &&tree)
          : tree_(std::move(tree))
        {
        }

        int dim() const { return tree_.index() == 0 ? 2 : 3; }
        /// Calls f(const AdaptiveTree<D> &) under a shared lock: queries and plans may overlap.
        template <typename F>
        decltype(auto) read(F &&f) const
        {
            const std::shared_lock lock(mutex_);
            return std::visit(f, tree_);
        }
        /// Calls f(AdaptiveTree<D> &) under an exclusive lock and counts a change, unless f throws
        /// (the library's changes change nothing when they throw).
        template <typename F>
        decltype(auto) change(F &&f)
        {
            const std::unique_lock lock(mutex_);
            try
            {
                ++revision_;
                return std::visit(f, tree_);
            }
            catch (...)
            {
                --revision_;
                throw;
            }
        }
        /// Bumped by every change: what was built from the tree at one revision is stale at another.
        std::uint64_t revision() const { return revision_; }
        std::shared_mutex &mutex() const { return mutex_; }

    private:
        std::variant<AdaptiveTree<2>, AdaptiveTree<3>> tree_;
        mutable std::shared_mutex mutex_;
        std::uint64_t revision_ = 0;
    };
}  // namespace aoctomap::python
