#include "aoctomap/grid/grid_mapping.h"

#include "aoctomap/error.h"

#include <cmath>
#include <string>

namespace aoctomap
{
    template <int D>
    OccupancyGrid<D> emptyGridOver(const Eigen::AlignedBox<double, D> &region, double cellSize)
    {
        if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite())
            throw InvalidArgument("grid region must be a non-empty finite box");
        if (!(cellSize > 0) || !std::isfinite(cellSize))
            throw InvalidArgument("grid cell size " + std::to_string(cellSize) + " must be finite and > 0");
        typename OccupancyGrid<D>::Cell dims;
        for (int axis = 0; axis < D; ++axis)
        {
            const double cells = std::ceil(region.sizes()[axis] / cellSize - 1e-9);
            if (cells > 1e9)
                throw InvalidArgument("grid of cell size " + std::to_string(cellSize) + " over the region needs " +
                                      std::to_string(cells) + " cells on axis " + std::to_string(axis));
            dims[axis] = std::max(1, static_cast<int>(cells));
        }
        return OccupancyGrid<D>(dims, cellSize, region.min());
    }

    template <int D>
    void mapFixed(const AdaptiveTree<D> &tree, double inflation, OccupancyGrid<D> &grid)
    {
        using Cell = typename OccupancyGrid<D>::Cell;
        using Vector = typename AdaptiveTree<D>::Vector;
        if (!(inflation >= 0) || !std::isfinite(inflation))
            throw InvalidArgument("inflation radius " + std::to_string(inflation) + " must be finite and >= 0");
        const double s = grid.cellSize();
        // A grid on the tree's own cells of some depth d: every node of depth d is exactly one grid
        // cell, so the cells are read off the nodes without touching a point.
        if (inflation == 0 && grid.origin() == tree.origin())
            for (int d = 0; d <= tree.maxDepth(); ++d)
                if (tree.cellSize(d) == s)
                {
                    for (const auto &node : tree.nodes())
                    {
                        if (node.depth != d && !(node.depth < d && node.isLeaf()))
                            continue;
                        if (node.depth == d)
                        {
                            Cell cell;
                            for (int axis = 0; axis < D; ++axis)
                                cell[axis] = static_cast<int>(node.cell[axis]);
                            grid.setOccupied(cell);
                            continue;
                        }
                        // A leaf above depth d (none in a tree built at depth >= d): its points.
                        const auto index = static_cast<typename AdaptiveTree<D>::NodeIndex>(&node - tree.nodes().data());
                        for (const Vector &p : tree.leafPoints(index))
                            grid.setOccupied(grid.cellOf(p));
                    }
                    return;
                }
        tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
            const auto &box = tree.node(leaf).nodeBoundary;
            const Cell lo = grid.cellOf(Vector(box.min().array() - inflation));
            const Cell hi = grid.cellOf(Vector(box.max().array() + inflation));
            if (lo == hi)
            {
                // Every point of the leaf, grown by the inflation, stays in one cell.
                grid.setOccupied(lo);
                return;
            }
            for (const Vector &p : tree.leafPoints(leaf))
                grid.markCellsWithin(p, inflation);
        });
    }

    template OccupancyGrid<2> emptyGridOver<2>(const Eigen::AlignedBox<double, 2> &, double);
    template OccupancyGrid<3> emptyGridOver<3>(const Eigen::AlignedBox<double, 3> &, double);
    template void mapFixed<2>(const AdaptiveTree<2> &, double, OccupancyGrid<2> &);
    template void mapFixed<3>(const AdaptiveTree<3> &, double, OccupancyGrid<3> &);
}  // namespace aoctomap
