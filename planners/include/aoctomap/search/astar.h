#pragma once
// A* on OccupancyGrid<D> under the move rules of grid_search.h: the reference the Jump Point
// Search is checked against, and the baseline it is timed against. With the zero heuristic it is
// Dijkstra. Octile heuristic; among equal f the node with the larger g goes first (f compared in
// units of 2^-32, so rounding noise does not decide ties). Per-cell records take 16 bytes a cell
// and are reused across queries.

#include "aoctomap/search/grid_search.h"

#include <memory>

namespace aoctomap
{
    namespace search_detail
    {
        class SearchWorkspace;
    }

    template <int D>
    class AStar
    {
    public:
        using Cell = std::array<int, D>;

        AStar();
        ~AStar();
        AStar(AStar &&) noexcept;
        AStar &operator=(AStar &&) noexcept;

        /// false turns the heuristic off (Dijkstra).
        void setUseHeuristic(bool use) { useHeuristic_ = use; }
        bool getUseHeuristic() const { return useHeuristic_; }

        /// Optimal path from start to goal. Per-cell records are kept between calls, so repeated
        /// queries on grids of the same size allocate nothing once the open list has grown.
        SearchResult<D> search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                               const SearchOptions &options = {});

    private:
        std::unique_ptr<search_detail::SearchWorkspace> workspace_;
        bool useHeuristic_ = true;
    };

    /// One-shot A* (allocates its workspace; use AStar<D> for repeated queries).
    template <int D>
    SearchResult<D> astarSearch(const OccupancyGrid<D> &grid, const std::array<int, D> &start, const std::array<int, D> &goal,
                                const SearchOptions &options = {});

    extern template class AStar<2>;
    extern template class AStar<3>;
}  // namespace aoctomap
