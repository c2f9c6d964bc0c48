#include "aoctomap/search/grid_search.h"

#include "aoctomap/error.h"

#include "grid_access.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace aoctomap
{
    const char *searchStatusName(SearchStatus status)
    {
        switch (status)
        {
        case SearchStatus::Found:
            return "found";
        case SearchStatus::NoPath:
            return "no path";
        case SearchStatus::StartBlocked:
            return "start blocked";
        case SearchStatus::GoalBlocked:
            return "goal blocked";
        case SearchStatus::OutOfBounds:
            return "out of bounds";
        case SearchStatus::Stopped:
            return "stopped";
        }
        return "unknown";
    }

    double heuristicWeight(const SearchOptions &options)
    {
        const double w = options.heuristicWeight;
        if (!(w >= 1) || !std::isfinite(w))
            throw InvalidArgument("heuristic weight " + std::to_string(w) + " must be finite and >= 1");
        return w;
    }

    template <int D>
    bool stepAllowed(const OccupancyGrid<D> &grid, const std::array<int, D> &from, const std::array<int, D> &to)
    {
        std::array<int, D> d;
        bool moves = false;
        for (int axis = 0; axis < D; ++axis)
        {
            d[axis] = to[axis] - from[axis];
            if (d[axis] < -1 || d[axis] > 1)
                return false;
            moves |= d[axis] != 0;
        }
        if (!moves || grid.occupied(from))
            return false;
        using Dirs = search_detail::Directions<D>;
        const std::uint32_t occupancy = search_detail::neighbourhood<D>(grid, from);
        return (occupancy & Dirs::get().box[Dirs::codeOf(d)]) == 0;
    }

    template <int D>
    bool pathValid(const OccupancyGrid<D> &grid, const std::vector<std::array<int, D>> &path, std::string *reason)
    {
        const auto fail = [&](const std::string &why) {
            if (reason)
                *reason = why;
            return false;
        };
        if (path.empty())
            return fail("empty path");
        if (grid.occupied(path.front()))
            return fail("first cell is occupied or outside the grid");
        for (std::size_t i = 1; i < path.size(); ++i)
            if (!stepAllowed<D>(grid, path[i - 1], path[i]))
                return fail("step " + std::to_string(i - 1) + " -> " + std::to_string(i) + " is not an allowed unit step");
        return true;
    }

    template <int D>
    double pathCost(const std::vector<std::array<int, D>> &path)
    {
        double cost = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            int changed = 0;
            for (int axis = 0; axis < D; ++axis)
                changed += path[i][axis] != path[i - 1][axis];
            cost += stepCost(changed);
        }
        return cost;
    }

    template <int D>
    SearchStatus checkEndpoints(const OccupancyGrid<D> &grid, const std::array<int, D> &start, const std::array<int, D> &goal)
    {
        if (!grid.inside(start) || !grid.inside(goal))
            return SearchStatus::OutOfBounds;
        if (grid.occupied(start))
            return SearchStatus::StartBlocked;
        if (grid.occupied(goal))
            return SearchStatus::GoalBlocked;
        return SearchStatus::Found;
    }

#define AOCTOMAP_INSTANTIATE(D)                                                                                                  \
    template bool stepAllowed<D>(const OccupancyGrid<D> &, const std::array<int, D> &, const std::array<int, D> &);              \
    template bool pathValid<D>(const OccupancyGrid<D> &, const std::vector<std::array<int, D>> &, std::string *);                \
    template double pathCost<D>(const std::vector<std::array<int, D>> &);                                                        \
    template SearchStatus checkEndpoints<D>(const OccupancyGrid<D> &, const std::array<int, D> &, const std::array<int, D> &);
    AOCTOMAP_INSTANTIATE(2)
    AOCTOMAP_INSTANTIATE(3)
#undef AOCTOMAP_INSTANTIATE
}  // namespace aoctomap
