#pragma once
// Internal: the parallel passes of the tree build and of the online update. A pass over n items is
// cut into a fixed number of contiguous chunks (a few per thread); each chunk writes only its own
// outputs, so the result is the same for any thread count. Small inputs run as one chunk on the
// calling thread, where starting worker threads would cost more than the pass.

#include "aoctomap/error.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>

namespace aoctomap::tree_detail
{
    class ChunkRunner
    {
    public:
        /// Below this many points a build runs on one thread.
        static constexpr std::size_t kParallelPoints = std::size_t{1} << 17;
        static constexpr std::size_t kChunksPerThread = 4;

        /// threads: 0 for every core, else at most that many; a pass over fewer than parallelFrom
        /// items runs on the calling thread. InvalidArgument, naming `what`, for threads < 0.
        ChunkRunner(int threads, std::size_t n, std::size_t parallelFrom = kParallelPoints, const char *what = "tree build")
        {
            if (threads < 0)
                throw InvalidArgument(std::string(what) + ": threads " + std::to_string(threads) +
                                      " must be >= 0 (0: every core)");
            if (n < parallelFrom || threads == 1)
                return;
            // automatic is declared but not defined: read its value, do not bind a reference to it.
            arena_.emplace(threads == 0 ? int{tbb::task_arena::automatic} : threads);
            // A few chunks per thread, taken as threads come free: on a shared machine one slow
            // core would otherwise hold up every pass.
            chunks_ = kChunksPerThread * static_cast<std::size_t>(std::max(1, arena_->max_concurrency()));
        }

        std::size_t chunks() const { return chunks_; }

        /// f(chunk, begin, end) for each of chunks() contiguous parts of [0, n).
        template <typename F>
        void forEachChunk(std::size_t n, const F &f)
        {
            forEachChunk(n, chunks_, f);
        }

        /// The same in `parts` chunks when running on threads (one chunk otherwise): for items
        /// of very unequal cost, where a few chunks per thread would leave one thread the dearest.
        template <typename F>
        void forEachChunk(std::size_t n, std::size_t parts, const F &f)
        {
            if (chunks_ == 1 || parts <= 1)
            {
                f(std::size_t{0}, std::size_t{0}, n);
                return;
            }
            arena_->execute([&] {
                tbb::parallel_for(
                    std::size_t{0}, parts, [&](std::size_t c) { f(c, n * c / parts, n * (c + 1) / parts); },
                    tbb::simple_partitioner{});
            });
        }

        /// f() and g() at once (each may run passes of its own): two independent passes of one
        /// update keep both threads busy where each alone would leave one waiting on its
        /// serial parts.
        template <typename F, typename G>
        void both(const F &f, const G &g)
        {
            if (chunks_ == 1)
            {
                f();
                g();
                return;
            }
            arena_->execute([&] { tbb::parallel_invoke(f, g); });
        }

    private:
        std::optional<tbb::task_arena> arena_;
        std::size_t chunks_ = 1;
    };
}  // namespace aoctomap::tree_detail
