#pragma once
// The Python Tree: an AdaptiveTree of 2 or 3 dimensions behind one class, with the lock and the
// revision that let planners and grids made from it refuse a tree changed under them, and the log
// of the cells recent scan updates changed, from which planners catch up instead.

#include "aoctomap/tree/adaptive_tree.h"

#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <type_traits>
#include <variant>
#include <vector>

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
            known_.reset();
            try
            {
                ++revision_;
                using Result = decltype(std::visit(f, tree_));
                if constexpr (std::is_void_v<Result>)
                {
                    std::visit(f, tree_);
                    logChange();
                }
                else
                {
                    Result result = std::visit(f, tree_);
                    logChange();
                    return result;
                }
            }
            catch (...)
            {
                --revision_;
                known_.reset();
                throw;
            }
        }
        /// The same for a change that says where it changed the tree: f returns a result with
        /// changedCells (updateWithScan), kept so planners made before can catch up.
        template <typename F>
        decltype(auto) changeReportingCells(F &&f)
        {
            return change([&](auto &tree) {
                auto result = f(tree);
                known_ = result.changedCells;
                return result;
            });
        }
        /// Bumped by every change: what was built from the tree at one revision is stale at another.
        std::uint64_t revision() const { return revision_; }
        std::shared_mutex &mutex() const { return mutex_; }
        /// Every cell changed after `revision`, when all the changes since reported theirs and are
        /// among the last kLoggedChanges; else nullopt. Call under mutex() (shared).
        std::optional<std::vector<Box3>> changedCellsSince(std::uint64_t revision) const
        {
            std::vector<Box3> cells;
            if (revision == revision_)
                return cells;
            if (log_.empty() || log_.front().revision > revision + 1)
                return std::nullopt;
            for (const Change &c : log_)
                if (c.revision > revision)
                {
                    if (!c.cells)
                        return std::nullopt;
                    cells.insert(cells.end(), c.cells->begin(), c.cells->end());
                }
            return cells;
        }

    private:
        static constexpr std::size_t kLoggedChanges = 256;
        void logChange()
        {
            log_.push_back({revision_, std::move(known_)});
            known_.reset();
            if (log_.size() > kLoggedChanges)
                log_.pop_front();
        }
        struct Change
        {
            std::uint64_t revision;
            std::optional<std::vector<Box3>> cells;  ///< nullopt: the change did not say where
        };

        std::variant<AdaptiveTree<2>, AdaptiveTree<3>> tree_;
        mutable std::shared_mutex mutex_;
        std::uint64_t revision_ = 0;
        std::deque<Change> log_;
        std::optional<std::vector<Box3>> known_;  // set by changeReportingCells while its change runs
    };
}  // namespace aoctomap::python
