#pragma once
// Shared vocabulary of the grid searches (A*, Jump Point Search) on OccupancyGrid<D>.
//
// Move rules (docs/design.md section 2, the rules the Moving AI optimal lengths assume):
// - 2D is 8-connected, 3D is 26-connected; a step changes each coordinate by -1, 0 or +1.
// - A step that changes k coordinates costs sqrt(k): 1, sqrt(2), sqrt(3).
// - A step is legal only if every cell of the box spanned by its two end cells is free (2D: a
//   diagonal needs both side cells free; 3D: no corner or edge cutting).
// - The heuristic is the octile distance and its 3D analogue, admissible and consistent.

#include "aoctomap/grid/occupancy_grid.h"

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace aoctomap
{
    enum class SearchStatus
    {
        Found,
        NoPath,
        StartBlocked,
        GoalBlocked,
        OutOfBounds,
        Stopped
    };

    const char *searchStatusName(SearchStatus status);

    struct SearchOptions
    {
        /// Polled every stopInterval expansions; returning true ends the search with Stopped.
        /// This is where an OMPL PlannerTerminationCondition plugs in.
        std::function<bool()> stop;
        std::size_t stopInterval = 256;
        /// The weight w of the heuristic (weighted A*: nodes ordered by g + w h). 1 keeps the
        /// search optimal; w > 1 finds a path that costs at most w times the optimum, and expands
        /// fewer nodes where the straight way is blocked (in 3D, where JPS prunes little in open
        /// space, w = 1.1 halved the total time of 60 queries on building scans). Finite and >= 1,
        /// else the search throws InvalidArgument.
        double heuristicWeight = 1;
    };

    /// options.heuristicWeight, or InvalidArgument when it is not finite and >= 1.
    double heuristicWeight(const SearchOptions &options);

    template <int D>
    struct SearchResult
    {
        using Cell = std::array<int, D>;

        SearchStatus status = SearchStatus::NoPath;
        /// The full cell-by-cell path from start to goal (both included), every step a legal unit
        /// step; empty unless status is Found. JPS fills it too, by walking between its jump points.
        std::vector<Cell> path;
        /// Cost of path under the move rules; infinity unless Found.
        double cost = std::numeric_limits<double>::infinity();
        /// Nodes taken off the open list and expanded (for JPS: jump points).
        std::size_t expanded = 0;

        bool found() const { return status == SearchStatus::Found; }
    };

    /// Cost of a unit step that changes `changed` coordinates: 1, sqrt(2), sqrt(3).
    /// (Inline, like octileDistance: both run once per node a search relaxes.)
    inline double stepCost(int changed)
    {
        constexpr double kCosts[4] = {0.0, 1.0, 1.4142135623730951, 1.7320508075688772};
        return kCosts[changed < 0 ? 0 : (changed > 3 ? 3 : changed)];
    }

    /// Octile distance (2D) and its 3D analogue: the cost of the cheapest path on an empty grid.
    template <int D>
    inline double octileDistance(const std::array<int, D> &a, const std::array<int, D> &b)
    {
        std::array<int, D> delta;
        for (int axis = 0; axis < D; ++axis)
            delta[axis] = a[axis] > b[axis] ? a[axis] - b[axis] : b[axis] - a[axis];
        // Sorted |d| (a sorting network): the smallest count of steps changes all D axes, the
        // next D - 1, ...
        const auto order = [&](int i, int j) {
            if (delta[i] > delta[j])
                std::swap(delta[i], delta[j]);
        };
        order(0, 1);
        if constexpr (D == 3)
        {
            order(1, 2);
            order(0, 1);
        }
        double cost = 0.0;
        int previous = 0;
        for (int i = 0; i < D; ++i)
        {
            cost += (delta[i] - previous) * stepCost(D - i);
            previous = delta[i];
        }
        return cost;
    }

    /// True when `from` -> `to` is a unit step (not zero) allowed by the box rule.
    template <int D>
    bool stepAllowed(const OccupancyGrid<D> &grid, const std::array<int, D> &from, const std::array<int, D> &to);

    /// Checks that path is a sequence of allowed unit steps; on failure says why in *reason.
    template <int D>
    bool pathValid(const OccupancyGrid<D> &grid, const std::vector<std::array<int, D>> &path, std::string *reason = nullptr);

    /// Sum of the step costs along path (which must consist of unit steps).
    template <int D>
    double pathCost(const std::vector<std::array<int, D>> &path);

    /// The status for a query whose endpoints are unusable, or Found when both are usable.
    template <int D>
    SearchStatus checkEndpoints(const OccupancyGrid<D> &grid, const std::array<int, D> &start, const std::array<int, D> &goal);
}  // namespace aoctomap
