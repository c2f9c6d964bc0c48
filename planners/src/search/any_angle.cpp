#include "aoctomap/search/any_angle.h"

#include "grid_access.h"
#include "search_workspace.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>

namespace aoctomap
{
    using search_detail::Directions;
    using search_detail::SearchWorkspace;

    template <int D>
    bool lineOfSight(const OccupancyGrid<D> &grid, const std::array<int, D> &a, const std::array<int, D> &b)
    {
        // Walking from a's centre to b's, along axis i the segment crosses n_i cell borders, the
        // m-th (from 0) at t = (2m + 1) / (2 n_i). The next crossing is the least of these over
        // the axes, compared by cross-multiplying; axes that tie cross at a corner (or an edge),
        // where every cell of the box of that multi-axis step must be free.
        std::array<long, D> n{}, crossed{};
        std::array<int, D> sign{};
        for (int axis = 0; axis < D; ++axis)
        {
            const long d = static_cast<long>(b[axis]) - a[axis];
            n[axis] = std::labs(d);
            sign[axis] = d > 0 ? 1 : d < 0 ? -1 : 0;
        }
        std::array<int, D> cell = a;
        if (grid.occupied(cell))
            return false;
        while (cell != b)
        {
            // Axes whose next crossing comes first; numerator 2m + 1 over denominator 2n.
            int first = -1;
            std::uint32_t tied = 0;
            for (int axis = 0; axis < D; ++axis)
            {
                if (crossed[axis] == n[axis])
                    continue;
                if (first < 0)
                {
                    first = axis;
                    tied = 1u << axis;
                    continue;
                }
                const long lhs = (2 * crossed[axis] + 1) * n[first], rhs = (2 * crossed[first] + 1) * n[axis];
                if (lhs < rhs)
                {
                    first = axis;
                    tied = 1u << axis;
                }
                else if (lhs == rhs)
                    tied |= 1u << axis;
            }
            // Every cell of the step's box: each non-empty subset of the tied axes moved.
            for (std::uint32_t subset = tied; subset != 0; subset = (subset - 1) & tied)
            {
                std::array<int, D> corner = cell;
                for (int axis = 0; axis < D; ++axis)
                    if (subset >> axis & 1u)
                        corner[axis] += sign[axis];
                if (grid.occupied(corner))
                    return false;
            }
            for (int axis = 0; axis < D; ++axis)
                if (tied >> axis & 1u)
                {
                    cell[axis] += sign[axis];
                    ++crossed[axis];
                }
        }
        return true;
    }

    template <int D>
    AnyAngleSearch<D>::AnyAngleSearch()
      : workspace_(std::make_unique<SearchWorkspace>())
    {
    }
    template <int D>
    AnyAngleSearch<D>::~AnyAngleSearch() = default;
    template <int D>
    AnyAngleSearch<D>::AnyAngleSearch(AnyAngleSearch &&) noexcept = default;
    template <int D>
    AnyAngleSearch<D> &AnyAngleSearch<D>::operator=(AnyAngleSearch &&) noexcept = default;

    template <int D>
    AnyAngleResult<D> AnyAngleSearch<D>::search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                                                const SearchOptions &options)
    {
        AnyAngleResult<D> result;
        const double weight = heuristicWeight(options);
        result.status = checkEndpoints<D>(grid, start, goal);
        if (result.status != SearchStatus::Found)
            return result;
        const Directions<D> &dirs = Directions<D>::get();
        const auto distance = [](const Cell &p, const Cell &q) {
            double sum = 0;
            for (int axis = 0; axis < D; ++axis)
            {
                const double d = static_cast<double>(p[axis]) - q[axis];
                sum += d * d;
            }
            return std::sqrt(sum);
        };
        const auto neighbour = [&](const Cell &cell, int code) {
            Cell next = cell;
            for (int axis = 0; axis < D; ++axis)
                next[axis] += dirs.offset[code][axis];
            return next;
        };

        SearchWorkspace &ws = *workspace_;
        ws.begin(grid.cellCount());
        const auto startIndex = static_cast<std::uint32_t>(grid.linearIndex(start));
        const auto goalIndex = static_cast<std::uint32_t>(grid.linearIndex(goal));
        ws.open(startIndex, 0.0, startIndex, weight * distance(start, goal));
        const std::size_t interval = std::max<std::size_t>(1, options.stopInterval);
        bool reached = false;
        while (!ws.empty())
        {
            const search_detail::OpenEntry top = ws.pop();
            if (ws.closed(top.index) || top.g > ws.node(top.index).g)
                continue;
            const Cell cell = grid.cellAt(top.index);
            const std::uint32_t allowed = search_detail::allowedSteps<D>(search_detail::neighbourhood<D>(grid, cell));
            // Lazy: the parent was taken on trust when the node was opened; check it now, and
            // if it is out of sight fall back to the best expanded neighbour (one exists: the
            // node that opened this one).
            search_detail::NodeRecord &record = ws.node(top.index);
            if (record.parent != top.index && !lineOfSight<D>(grid, grid.cellAt(record.parent), cell))
            {
                record.g = std::numeric_limits<double>::infinity();
                for (std::uint32_t bits = allowed; bits != 0; bits &= bits - 1)
                {
                    const int code = std::countr_zero(bits);
                    const auto index = static_cast<std::uint32_t>(grid.linearIndex(neighbour(cell, code)));
                    if (ws.closed(index) && ws.node(index).g + dirs.cost[code] < record.g)
                    {
                        record.g = ws.node(index).g + dirs.cost[code];
                        record.parent = index;
                    }
                }
            }
            ws.close(top.index);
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
            const std::uint32_t parent = record.parent;
            const Cell parentCell = grid.cellAt(parent);
            const double parentG = ws.node(parent).g;
            for (std::uint32_t bits = allowed; bits != 0; bits &= bits - 1)
            {
                const Cell next = neighbour(cell, std::countr_zero(bits));
                const auto index = static_cast<std::uint32_t>(grid.linearIndex(next));
                if (ws.seen(index) && ws.closed(index))
                    continue;
                const double g = parentG + distance(parentCell, next);
                if (ws.seen(index) && ws.node(index).g <= g)
                    continue;
                ws.open(index, g, parent, weight * distance(next, goal));
            }
        }
        if (!reached)
        {
            result.status = SearchStatus::NoPath;
            return result;
        }
        result.cost = ws.node(goalIndex).g;
        ws.parentChain(grid, startIndex, goalIndex, result.vertices);
        return result;
    }

    template bool lineOfSight<2>(const OccupancyGrid<2> &, const std::array<int, 2> &, const std::array<int, 2> &);
    template bool lineOfSight<3>(const OccupancyGrid<3> &, const std::array<int, 3> &, const std::array<int, 3> &);
    template class AnyAngleSearch<2>;
    template class AnyAngleSearch<3>;
}  // namespace aoctomap
