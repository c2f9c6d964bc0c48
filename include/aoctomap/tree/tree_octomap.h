#pragma once
// OctoMap interop: a 3D AdaptiveTree written as an OctoMap binary tree (.bt) that octomap's reader
// and octovis load. (Reading .bt files as clouds is readPointCloud / parseOctomapBt.)

#include "aoctomap/tree/adaptive_tree.h"

#include <string>

namespace aoctomap
{
    /// The tree's occupied cells as OctoMap voxels of edge cellSize(maxDepth()): each leaf's cell
    /// is marked occupied (a leaf above the finest depth as all its finest sub-cells, which
    /// OctoMap prunes back into one node). The voxels coincide with the leaf cells when the tree's
    /// origin is a multiple of that edge, as trees built with TreeResolution::leafSize are;
    /// otherwise each is the OctoMap voxel holding the cell's centre. Empty trees give an empty map.
    /// Throws InvalidArgument when a leaf lies outside OctoMap's key range (2^15 voxels either side
    /// of the origin), rather than dropping it.
    std::string formatOctomapBt(const AdaptiveTree<3> &tree);
    void writeOctomapBt(const AdaptiveTree<3> &tree, const std::string &path);
}  // namespace aoctomap
