#pragma once
// Lazy Theta* (Nash, Koenig and Tovey, 2010) on OccupancyGrid<D>: A* over the grid's unit steps
// (the move rules of grid_search.h) whose nodes may take any earlier node they see as parent, so
// paths bend only at obstacle corners and their cost is Euclidean. Grid searches measure paths
// in octile steps, which overcharge directions between the axes and diagonals by up to 8%; when
// two routes differ by less than that, a grid search can pick the longer one. This search is how
// the planner finds the route that is shortest in the plane, to polish beside the grid path.
//
// Sight between two cells: every cell whose closed box the segment between their centres touches
// is free (through a corner, all cells at that corner), so a straight move never cuts a corner.
// The result is not guaranteed optimal among any-angle paths (no Theta* variant is), nor even
// shorter than the grid's optimal path (a node keeps the parent it was first given in sight of,
// which now and then costs a few percent); it is usually shorter, and every leg is in sight.

#include "aoctomap/search/grid_search.h"

#include <memory>

namespace aoctomap
{
    namespace search_detail
    {
        class SearchWorkspace;
    }

    template <int D>
    struct AnyAngleResult
    {
        using Cell = std::array<int, D>;

        SearchStatus status = SearchStatus::NoPath;
        /// The turning points from start to goal (both included); consecutive ones see each other.
        std::vector<Cell> vertices;
        /// Euclidean length of the vertex chain in cells; infinity unless Found.
        double cost = std::numeric_limits<double>::infinity();
        std::size_t expanded = 0;

        bool found() const { return status == SearchStatus::Found; }
    };

    /// Whether the segment between the centres of a and b touches only free cells (see above).
    /// Exact: the crossings of cell borders are ordered in integers.
    template <int D>
    bool lineOfSight(const OccupancyGrid<D> &grid, const std::array<int, D> &a, const std::array<int, D> &b);

    template <int D>
    class AnyAngleSearch
    {
    public:
        using Cell = std::array<int, D>;

        AnyAngleSearch();
        ~AnyAngleSearch();
        AnyAngleSearch(AnyAngleSearch &&) noexcept;
        AnyAngleSearch &operator=(AnyAngleSearch &&) noexcept;

        /// Per-cell records are reused between calls, as AStar's are.
        AnyAngleResult<D> search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                                 const SearchOptions &options = {});

    private:
        std::unique_ptr<search_detail::SearchWorkspace> workspace_;
    };

    extern template class AnyAngleSearch<2>;
    extern template class AnyAngleSearch<3>;
}  // namespace aoctomap
