#pragma once
// A path through one waypoint, found before any grid search (GridPlannerOptions::detourTolerance).
// No path from s to g is shorter than |g - s|, so a clear path s -> w -> g of length at most
// (1 + t) |g - s| is within (1 + t) of the optimum: the answer, without a grid.

#include "aoctomap/tree/adaptive_tree.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace aoctomap::planning_detail
{
    /// Past this many points near a segment it runs through a dense surface or along one, which a
    /// short detour rarely passes: the walks stop there and the query goes to the search
    /// (collecting every point near a desk scan's segment cost about as much as its search).
    inline constexpr std::size_t kMaxDetourBlockers = 128;
    /// Five: the fifth answered a desk query whose waypoint moved out once, in 6 us instead of a
    /// 22 us search (0.03% longer); more answered none of the 180 scan queries of bench_plan_3d.
    inline constexpr int kMaxDetourChecks = 5;

    /// A waypoint w inside the region with s -> w and w -> g clear of every point by more than r
    /// (AdaptiveTree::pointsNearSegment) and |w - s| + |g - w| <= (1 + tolerance) |g - s|, or
    /// nothing. onLine: the caller's tree.pointsNearSegment(s, g, r, kMaxDetourBlockers + 1), the
    /// points that block the straight segment (the caller's check of it, so not walked again).
    ///
    /// How w is sought: the points blocking the straight segment, seen from the line, say how far
    /// a waypoint must stand off it in each of a few directions around the line (2 in 2D, 8 in 3D,
    /// the first horizontal) and where along it; the directions are tried shortest path first,
    /// and a waypoint whose segments meet other points takes those into account and moves out
    /// again, while the length allows. At most kMaxDetourChecks segment queries in all (the
    /// straight segment's counted), each stopping past kMaxDetourBlockers points, so a query the
    /// detour cannot answer loses little before its search: on the desk scans of bench_plan_3d,
    /// a median 2 us (2%) on the queries it leaves to the search.
    template <int D>
    std::optional<Eigen::Matrix<double, D, 1>>
    detourWaypoint(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region, const Eigen::Matrix<double, D, 1> &s,
                   const Eigen::Matrix<double, D, 1> &g, double r, double tolerance, const std::vector<std::size_t> &onLine);
}  // namespace aoctomap::planning_detail
