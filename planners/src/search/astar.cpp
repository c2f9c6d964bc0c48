#include "aoctomap/search/astar.h"

#include "grid_access.h"
#include "search_workspace.h"

#include <algorithm>

namespace aoctomap
{
    using search_detail::Directions;
    using search_detail::SearchWorkspace;

    template <int D>
    AStar<D>::AStar()
      : workspace_(std::make_unique<SearchWorkspace>())
    {
    }
    template <int D>
    AStar<D>::~AStar() = default;
    template <int D>
    AStar<D>::AStar(AStar &&) noexcept = default;
    template <int D>
    AStar<D> &AStar<D>::operator=(AStar &&) noexcept = default;

    template <int D>
    SearchResult<D> AStar<D>::search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                                     const SearchOptions &options)
    {
        SearchResult<D> result;
        const double weight = heuristicWeight(options);
        result.status = checkEndpoints<D>(grid, start, goal);
        if (result.status != SearchStatus::Found)
            return result;

        const Directions<D> &dirs = Directions<D>::get();
        // Linear-index offset of each step, so neighbours are found without rebuilding cells.
        std::array<long, Directions<D>::kCount> indexStep{};
        for (int code = 0; code < Directions<D>::kCount; ++code)
        {
            long step = 0;
            long scale = 1;
            for (int axis = 0; axis < D; ++axis)
            {
                step += dirs.offset[code][axis] * scale;
                scale *= grid.dims()[axis];
            }
            indexStep[code] = step;
        }
        const auto heuristic = [&](const Cell &cell) {
            return useHeuristic_ ? weight * octileDistance<D>(cell, goal) : 0.0;
        };

        SearchWorkspace &ws = *workspace_;
        ws.begin(grid.cellCount());
        const auto startIndex = static_cast<std::uint32_t>(grid.linearIndex(start));
        const auto goalIndex = static_cast<std::uint32_t>(grid.linearIndex(goal));
        ws.open(startIndex, 0.0, startIndex, heuristic(start));

        const std::size_t interval = std::max<std::size_t>(1, options.stopInterval);
        bool reached = false;
        while (!ws.empty())
        {
            const search_detail::OpenEntry top = ws.pop();
            auto &record = ws.node(top.index);
            if (ws.closed(record) || top.g > record.g)
                continue;
            ws.close(record);
            if (top.index == goalIndex)
            {
                reached = true;
                break;
            }
            ++result.expanded;
            if (options.stop && result.expanded % interval == 0 && options.stop())
            {
                result.status = SearchStatus::Stopped;
                return result;
            }
            const Cell cell = grid.cellAt(top.index);
            const std::uint32_t allowed = search_detail::allowedSteps<D>(search_detail::neighbourhood<D>(grid, cell));
            for (std::uint32_t bits = allowed; bits != 0; bits &= bits - 1)
            {
                const int code = std::countr_zero(bits);
                const auto next = static_cast<std::uint32_t>(static_cast<long>(top.index) + indexStep[code]);
                const double g = top.g + dirs.cost[code];
                auto &neighbour = ws.node(next);
                if (ws.seen(neighbour) && (ws.closed(neighbour) || neighbour.g <= g))
                    continue;
                Cell nextCell = cell;
                for (int axis = 0; axis < D; ++axis)
                    nextCell[axis] += dirs.offset[code][axis];
                ws.open(neighbour, next, g, top.index, heuristic(nextCell));
            }
        }
        if (!reached)
        {
            result.status = SearchStatus::NoPath;
            return result;
        }
        result.status = SearchStatus::Found;
        result.cost = ws.node(goalIndex).g;
        ws.parentChain(grid, startIndex, goalIndex, result.path);
        return result;
    }

    template <int D>
    SearchResult<D> astarSearch(const OccupancyGrid<D> &grid, const std::array<int, D> &start, const std::array<int, D> &goal,
                                const SearchOptions &options)
    {
        AStar<D> astar;
        return astar.search(grid, start, goal, options);
    }

    template class AStar<2>;
    template class AStar<3>;
    template SearchResult<2> astarSearch<2>(const OccupancyGrid<2> &, const std::array<int, 2> &, const std::array<int, 2> &,
                                            const SearchOptions &);
    template SearchResult<3> astarSearch<3>(const OccupancyGrid<3> &, const std::array<int, 3> &, const std::array<int, 3> &,
                                            const SearchOptions &);
}  // namespace aoctomap
