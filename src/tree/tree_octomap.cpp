#include "aoctomap/tree/tree_octomap.h"

#include "../io/text_scanner.h"

#include "aoctomap/error.h"

#include <octomap/OcTree.h>

#include <cstdio>
#include <sstream>

namespace aoctomap
{
    std::string formatOctomapBt(const AdaptiveTree<3> &tree)
    {
        const int finest = tree.maxDepth();
        const double resolution = tree.cellSize(finest);
        octomap::OcTree map(resolution);
        tree.forEachLeaf([&](AdaptiveTree<3>::NodeIndex leaf) {
            const auto &node = tree.node(leaf);
            const int span = 1 << (finest - node.depth);
            const Eigen::Vector3d corner = tree.splitBoundary(leaf).min();
            for (int i = 0; i < span; ++i)
                for (int j = 0; j < span; ++j)
                    for (int k = 0; k < span; ++k)
                    {
                        const Eigen::Vector3d centre = corner + resolution * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
                        octomap::OcTreeKey key;
                        // OctoMap's keys reach 2^15 voxels either side of the origin; a leaf past
                        // them would be dropped without a word.
                        if (!map.coordToKeyChecked(centre.x(), centre.y(), centre.z(), key))
                        {
                            char text[256];
                            std::snprintf(text, sizeof text,
                                          "a leaf at (%.3f, %.3f, %.3f) lies outside OctoMap's key range (32768 voxels "
                                          "of %.4g m either side of the origin, +-%.4g m): shift the cloud nearer the "
                                          "origin or use a coarser tree",
                                          centre.x(), centre.y(), centre.z(), resolution, 32768 * resolution);
                            throw InvalidArgument(text);
                        }
                        map.updateNode(key, true, true);
                    }
        });
        map.updateInnerOccupancy();
        map.toMaxLikelihood();
        map.prune();
        // OctoMap's writeBinary() prints " done." on stderr in Debian's build: the same header
        // and data are written here without it.
        std::ostringstream out;
        out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
            << "id " << map.getTreeType() << "\n"
            << "size " << map.size() << "\n"
            << "res " << map.getResolution() << "\n"
            << "data\n";
        map.writeBinaryData(out);
        return std::move(out).str();
    }

    void writeOctomapBt(const AdaptiveTree<3> &tree, const std::string &path)
    {
        io_detail::writeFile(path, formatOctomapBt(tree));
    }
}  // namespace aoctomap
