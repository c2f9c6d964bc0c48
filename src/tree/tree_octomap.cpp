#include "aoctomap/tree/tree_octomap.h"

#include "../io/text_scanner.h"

#include <octomap/OcTree.h>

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
                        map.updateNode(octomap::point3d(static_cast<float>(centre.x()), static_cast<float>(centre.y()),
                                                        static_cast<float>(centre.z())),
                                       true, true);
                    }
        });
        map.updateInnerOccupancy();
        map.prune();
        std::ostringstream out;
        map.writeBinary(out);
        return std::move(out).str();
    }

    void writeOctomapBt(const AdaptiveTree<3> &tree, const std::string &path)
    {
        io_detail::writeFile(path, formatOctomapBt(tree));
    }
}  // namespace aoctomap
