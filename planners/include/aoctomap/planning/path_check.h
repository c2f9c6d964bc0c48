#pragma once
// World paths against the raw points: the check every reported path passes, and line-of-sight
// shortcutting. Exact: each segment is tested against the points themselves through the tree
// (AdaptiveTree::anyPointNearSegment), never against cells.

#include "aoctomap/tree/adaptive_tree.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace aoctomap
{
    template <int D>
    using WorldPath = std::vector<Eigen::Matrix<double, D, 1>>;

    template <int D>
    struct PathCheck
    {
        bool valid = true;
        /// The first failing segment (vertex i to i + 1), or the failing vertex for a vertex outside
        /// the region; unset when valid.
        std::optional<std::size_t> failure;
        std::string reason;
    };

    /// A path is valid iff it has at least one vertex, every vertex is finite and lies in the
    /// closed region, and every segment keeps a distance greater than `radius` from every point.
    template <int D>
    PathCheck<D> checkPath(const AdaptiveTree<D> &tree, const WorldPath<D> &path, double radius,
                           const Eigen::AlignedBox<double, D> &region);

    /// Sum of the segment lengths.
    template <int D>
    double pathLength(const WorldPath<D> &path);

    /// Greedy line of sight: from each kept vertex on, the farthest later vertex found by a
    /// galloping search over clear straight segments (distance > radius from every point) is kept
    /// next. Visibility along a path is not monotone, so this is a fast greedy choice, not the
    /// farthest visible vertex; every kept segment is checked. The output keeps the first and last
    /// vertex and is never longer than the input. Returns the index of an input segment that is
    /// itself blocked (the input path is then not valid and `out` is unspecified), or nothing.
    /// `seenUpTo`, if given, holds for each vertex i the last vertex known to be seen from it (the
    /// path from i to there lies on one segment already checked): the search starts there.
    /// `endsBlocked`: the caller found the segment from the first vertex to the last blocked (a
    /// planner that checked the straight segment first), so it is not asked again.
    template <int D>
    std::optional<std::size_t> shortcutPath(const AdaptiveTree<D> &tree, const WorldPath<D> &path, double radius,
                                            WorldPath<D> &out, const std::vector<std::size_t> *seenUpTo = nullptr,
                                            bool endsBlocked = false);
    /// Shortens a valid path further: repeatedly inserts vertices every `spacing` along its
    /// segments and shortcuts again (so corners can slide along the obstacles), until a pass gains
    /// less than 0.1% or after maxPasses. Every vertex added lies on a checked segment, so the
    /// result stays valid. `spacing` > 0; `endsBlocked` as for shortcutPath.
    template <int D>
    WorldPath<D> tightenPath(const AdaptiveTree<D> &tree, WorldPath<D> path, double radius, double spacing, int maxPasses = 4,
                             bool endsBlocked = false);
}  // namespace aoctomap
