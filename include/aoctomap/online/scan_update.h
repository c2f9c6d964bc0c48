#pragma once
// Online map updates: a scan seen from a known sensor origin clears the map points its rays show
// to be free, then adds its hits, so an obstacle that moved leaves no ghost and a surface seen
// again does not grow the map without bound.
//
// The free-space rule. A scan is hits h_i (world frame) seen from the origin o; ray i runs from o
// to h_i, of length L_i and direction u_i. A map point p is cleared by ray i when
//   - p lies within w(t) = rayRadius + t tan(rayAngle) of the ray's line, t = (p - o) . u_i: a
//     ray is a thin cone, of radius rayRadius at the sensor, widening by rayAngle (half the beam
//     spacing of a sensor whose beams fan out, so the rays of one scan sweep the space between);
//   - and t lies in [0, L_i - margin - w(L_i) / tan(grazingAngle)]: in front of the sensor and
//     before the hit, less a margin and less the length over which a ray that meets a surface at
//     grazingAngle stays within w of it. So the hit's own surface, met at more than grazingAngle
//     from its plane, keeps its points (a point seen again is never cleared by its own ray).
// A cleared point is removed before the scan's hits go in, so a scan never clears its own hits.
// Range noise of standard deviation s: a margin of at least 3 s keeps a surface's noisy points.
// A beam with no return within the sensor's range is a ray only when it is given, as a miss: the
// point at the range along the beam. A miss clears by the same rule as a hit at that point (its
// margin too: past the range nothing is known) and adds nothing. Without misses, a point that
// only such beams pass (a ghost in the open, or near the edge of a map with nothing behind it) is
// never cleared.
//
// Then the hits: one that lies outside the tree's domain is dropped (counted); one within
// minSpacing of a map point of its leaf, or of an earlier hit of the scan, is dropped too (the
// map already holds that surface to within minSpacing; a path that clears the map by r clears it
// by r - minSpacing). A leaf that holds more than leafBudget points afterwards is compacted with
// the hull downsampling of hull_downsampling.h (leafHullPoints): it keeps the extreme points of
// the leaf, so its NodeBoundary, and the occupancy at the leaf size, do not change.
//
// The cost grows with the map points near the rays' free parts, not with the map: the clearing
// walks the tree from the root and skips every node whose box no ray's free part can reach (its
// rays are found by direction in a binned range image of the scan). The rays' binning, the walk's
// subtrees and the hits' test against the map are shared among threads (ScanUpdateOptions::threads);
// the hits' test runs beside the binning and the walk, on the map before the removal, and tests
// again the hits held back only by a point the rays cleared.

#include "aoctomap/point_cloud.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace aoctomap
{
    struct ScanUpdateOptions
    {
        /// Radius of a ray at the sensor (m); -1: half the tree's leaf size.
        double rayRadius = -1;
        /// Half-angle by which a ray widens with range (radians), in [0, pi/4).
        double rayAngle = 0;
        /// Length at the end of each ray that never clears (m); -1: half the tree's leaf size.
        double margin = -1;
        /// The shallowest angle between a ray and the surface it hits at which that surface keeps
        /// its points (radians, in (0, pi/2]; pi/2 adds nothing to the margin).
        double grazingAngle = 15 * 3.14159265358979323846 / 180;
        /// Hits closer than this to a map point of their leaf or to an earlier hit are dropped
        /// (m); -1: a quarter of the leaf size; 0 keeps every hit.
        double minSpacing = -1;
        /// A leaf over this many points is compacted by hull downsampling; 0: never.
        std::size_t leafBudget = 64;
        /// Threads for the rays' binning, the clearing and the hits' test: 0 for every core, else at
        /// most that many (scans of fewer than 4096 hits use one). The result is the same for any
        /// value. InvalidArgument for threads < 0.
        int threads = 0;
    };

    struct ScanUpdateResult
    {
        std::size_t cleared = 0;        ///< map points removed by the rays
        std::size_t inserted = 0;       ///< hits added
        std::size_t outsideDomain = 0;  ///< hits dropped: outside the tree's domain
        std::size_t nearMap = 0;        ///< hits dropped: within minSpacing of a point
        std::size_t compactedLeaves = 0;
        std::size_t compactedPoints = 0;  ///< points removed by compaction
        /// The world box of every change (empty when nothing changed): grids over the map need
        /// redrawing only there.
        Box3 changed;
        /// The cell (SplitBoundary) of every leaf that lost or gained points, each once, sorted by
        /// corner: the finer account of `changed`, for grids kept current (GridPlanner::updateMap).
        /// The boxes stay valid after the tree renumbers its nodes.
        std::vector<Box3> changedCells;
    };

    /// Clears, inserts and compacts as the rules above say. The scan's points and the origin are
    /// in the world frame; a 2D tree reads x and y. Throws InvalidArgument (changing nothing) for
    /// options out of range or a non-finite origin or hit.
    template <int D>
    ScanUpdateResult updateWithScan(AdaptiveTree<D> &tree, const PointCloud &scan, const Point3 &origin,
                                    const ScanUpdateOptions &options = {});
    /// The same with the scan's misses (the rule above): rays that clear, not hits. InvalidArgument
    /// (changing nothing) for a non-finite miss too.
    template <int D>
    ScanUpdateResult updateWithScan(AdaptiveTree<D> &tree, const PointCloud &scan, const Point3 &origin,
                                    const ScanUpdateOptions &options, const PointCloud &misses);

    extern template ScanUpdateResult updateWithScan<2>(AdaptiveTree<2> &, const PointCloud &, const Point3 &,
                                                       const ScanUpdateOptions &);
    extern template ScanUpdateResult updateWithScan<3>(AdaptiveTree<3> &, const PointCloud &, const Point3 &,
                                                       const ScanUpdateOptions &);
    extern template ScanUpdateResult updateWithScan<2>(AdaptiveTree<2> &, const PointCloud &, const Point3 &,
                                                       const ScanUpdateOptions &, const PointCloud &);
    extern template ScanUpdateResult updateWithScan<3>(AdaptiveTree<3> &, const PointCloud &, const Point3 &,
                                                       const ScanUpdateOptions &, const PointCloud &);
}  // namespace aoctomap
