#include "corridor_grid.h"

#include "aoctomap/grid/grid_mapping.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace aoctomap::planning_detail
{
    template <int D>
    std::vector<typename OccupancyGrid<D>::Cell> visibleFreeCells(const AdaptiveTree<D> &tree, const OccupancyGrid<D> &grid,
                                                                  const Eigen::Matrix<double, D, 1> &p, double r,
                                                                  std::size_t limit)
    {
        using Cell = typename OccupancyGrid<D>::Cell;
        const Cell home = grid.cellOf(p);
        Cell lo = home, hi = home;
        for (int axis = 0; axis < D; ++axis)
            --lo[axis], ++hi[axis];
        // At most 3^D candidates: a fixed buffer, no allocation (this runs twice per search).
        std::array<std::pair<double, Cell>, D == 2 ? 9 : 27> candidates;
        std::size_t count = 0;
        OccupancyGrid<D>::forEachCellIn(lo, hi, [&](const Cell &cell) {
            if (grid.free(cell))
                candidates[count++] = {(grid.cellCentre(cell) - p).squaredNorm(), cell};
        });
        std::vector<Cell> visible;
        if (count == 0)
            return visible;
        // Nearest first. The nearest is usually seen and one is usually asked for, so it is found
        // alone and the rest sorted only when more are needed (the order is the full sort's).
        const auto first = candidates.begin(), last = first + static_cast<std::ptrdiff_t>(count);
        std::iter_swap(first, std::min_element(first, last));
        if (!tree.anyPointNearSegment(p, grid.cellCentre(first->second), r))
            visible.push_back(first->second);
        if (visible.size() < limit)
        {
            std::sort(first + 1, last);
            for (auto c = first + 1; c != last && visible.size() < limit; ++c)
                if (!tree.anyPointNearSegment(p, grid.cellCentre(c->second), r))
                    visible.push_back(c->second);
        }
        return visible;
    }

    template <int D>
    OccupancyGrid<D> inflatedLeafGrid(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region, double cell,
                                      double inflation)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        using Cell = typename OccupancyGrid<D>::Cell;
        OccupancyGrid<D> grid = emptyGridOver<D>(region, cell);
        // The last cell on an axis may stick out of the region: its centre must stay inside.
        for (int axis = 0; axis < D; ++axis)
        {
            Cell top = grid.dims();
            for (int a = 0; a < D; ++a)
                --top[a];
            Cell bottom{};
            bottom[axis] = top[axis];
            if (!(grid.cellCentre(bottom)[axis] <= region.max()[axis]))
                grid.fillBox(bottom, top);
        }
        tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
            const auto &box = tree.node(leaf).nodeBoundary;
            grid.fillBox(grid.cellOf(Vector(box.min().array() - inflation)), grid.cellOf(Vector(box.max().array() + inflation)));
        });
        return grid;
    }

    template <int D>
    void restrictToCorridor(const OccupancyGrid<D> &fine, std::initializer_list<const WorldPath<D> *> paths, double halfWidth,
                            OccupancyGrid<D> &out)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        using Cell = typename OccupancyGrid<D>::Cell;
        if (out.dims() != fine.dims() || out.cellSize() != fine.cellSize() || out.origin() != fine.origin())
            out = OccupancyGrid<D>(fine.dims(), fine.cellSize(), fine.origin());
        Cell top = fine.dims();
        for (int axis = 0; axis < D; ++axis)
            --top[axis];
        out.fillBox(Cell{}, top);
        const double piece = std::max(halfWidth, fine.cellSize());
        for (const WorldPath<D> *path : paths)
            for (std::size_t i = 0; i + 1 < path->size(); ++i)
            {
                const Vector &a = (*path)[i], &b = (*path)[i + 1];
                const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / piece)));
                for (int k = 0; k < pieces; ++k)
                {
                    const Vector p = a + (b - a) * (static_cast<double>(k) / pieces);
                    const Vector q = a + (b - a) * (static_cast<double>(k + 1) / pieces);
                    out.fillBox(out.cellOf(Vector(p.cwiseMin(q).array() - halfWidth)),
                                out.cellOf(Vector(p.cwiseMax(q).array() + halfWidth)), false);
                }
            }
        out |= fine;
    }

    template std::vector<OccupancyGrid<2>::Cell> visibleFreeCells<2>(const AdaptiveTree<2> &, const OccupancyGrid<2> &,
                                                                     const Eigen::Vector2d &, double, std::size_t);
    template std::vector<OccupancyGrid<3>::Cell> visibleFreeCells<3>(const AdaptiveTree<3> &, const OccupancyGrid<3> &,
                                                                     const Eigen::Vector3d &, double, std::size_t);
    template OccupancyGrid<2> inflatedLeafGrid<2>(const AdaptiveTree<2> &, const Eigen::AlignedBox2d &, double, double);
    template OccupancyGrid<3> inflatedLeafGrid<3>(const AdaptiveTree<3> &, const Eigen::AlignedBox3d &, double, double);
    template void restrictToCorridor<2>(const OccupancyGrid<2> &, std::initializer_list<const WorldPath<2> *>, double,
                                        OccupancyGrid<2> &);
    template void restrictToCorridor<3>(const OccupancyGrid<3> &, std::initializer_list<const WorldPath<3> *>, double,
                                        OccupancyGrid<3> &);
}  // namespace aoctomap::planning_detail
