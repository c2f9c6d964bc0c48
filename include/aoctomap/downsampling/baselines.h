#pragma once
// The downsampling baselines the hull method is measured against, on the same tree so that they
// share its build: the voxel-grid centroid filter (what PCL's VoxelGrid does, with the tree's
// leaves as voxels) and seeded random sampling. Also the distances between two clouds that tell
// how much geometry a downsampled cloud lost.

#include "aoctomap/point_cloud.h"
#include "aoctomap/span.h"
#include "aoctomap/tree/adaptive_tree.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoctomap
{
    /// One point per leaf, the centroid of the leaf's points (their full 3D coordinates in cloud,
    /// also for a 2D tree), in the order of AdaptiveTree::forEachLeaf. The tree must have been
    /// built from cloud (InvalidArgument when an input index is out of its range). With a tree
    /// built at TreeResolution::leafSize(s), leaves sit on the world grid of edge s, as PCL's voxels
    /// do.
    template <int D>
    PointCloud voxelGridDownsample(const AdaptiveTree<D> &tree, const PointCloud &cloud);

    /// The voxel edge at which voxelGridDownsample keeps about `target` points of the cloud
    /// (bisection on the edge, to 0.2%): the voxel grid at a matched retention. D = 2 bins x and y
    /// only. InvalidArgument for an empty cloud or a target of 0.
    template <int D>
    double voxelEdgeForCount(const PointCloud &cloud, std::size_t target);

    /// keep distinct indices of [0, n) drawn uniformly with a seeded generator (the same on every
    /// platform), ascending. InvalidArgument when keep > n.
    std::vector<std::uint32_t> randomSample(std::size_t n, std::size_t keep, std::uint64_t seed);

    /// The points of cloud at indices, in that order. InvalidArgument for an index out of range.
    PointCloud selectPoints(const PointCloud &cloud, Span<const std::uint32_t> indices);

    /// Distances between an original cloud A and a downsampled one B, each point to its nearest
    /// point of the other cloud (exact, through a tree over each cloud).
    struct CloudDistances
    {
        /// Mean over A of d(a, B): how far the lost points are from what was kept.
        double meanOriginalToSample = 0;
        /// Mean over B of d(b, A): 0 when B is a subset of A.
        double meanSampleToOriginal = 0;
        /// Chamfer distance: the sum of the two means.
        double chamfer = 0;
        /// Hausdorff distance: the largest of all those nearest distances.
        double hausdorff = 0;
    };

    /// InvalidArgument when either cloud is empty. threads: 0 for every core; the result does not
    /// depend on it.
    CloudDistances cloudDistances(const PointCloud &original, const PointCloud &sample, int threads = 0);

    extern template double voxelEdgeForCount<2>(const PointCloud &, std::size_t);
    extern template double voxelEdgeForCount<3>(const PointCloud &, std::size_t);
    extern template PointCloud voxelGridDownsample<2>(const AdaptiveTree<2> &, const PointCloud &);
    extern template PointCloud voxelGridDownsample<3>(const AdaptiveTree<3> &, const PointCloud &);
}  // namespace aoctomap
