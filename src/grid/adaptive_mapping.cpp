#include "aoctomap/grid/adaptive_mapping.h"

#include "aoctomap/error.h"

#include "mapping_rules.h"

#include <cmath>
#include <string>

namespace aoctomap
{
    template <int D>
    OccupancyGrid<D> adaptiveGridFor(const AdaptiveTree<D> &tree, int depth)
    {
        if (depth < 0 || depth > tree.maxDepth() || depth > 24)
            throw InvalidArgument("adaptive grid depth " + std::to_string(depth) + " is outside 0.." +
                                  std::to_string(std::min(tree.maxDepth(), 24)));
        const double s = tree.cellSize(depth);
        typename OccupancyGrid<D>::Cell dims;
        dims.fill((1 << depth) + 1);
        using Vector = typename AdaptiveTree<D>::Vector;
        return OccupancyGrid<D>(dims, s, Vector(tree.origin() - Vector::Constant(s / 2)));
    }

    template <int D>
    void mapAdaptive(const AdaptiveTree<D> &tree, const AdaptiveMappingOptions &options, OccupancyGrid<D> &grid)
    {
        using NodeIndex = typename AdaptiveTree<D>::NodeIndex;
        const int depth = options.depth < 0 ? tree.depth() : options.depth;
        if (!(options.ratio >= 0 && options.ratio < 1))
            throw InvalidArgument("adaptive mapping ratio " + std::to_string(options.ratio) + " must lie in [0, 1)");
        if (!(options.inflation >= 0) || !std::isfinite(options.inflation))
            throw InvalidArgument("adaptive mapping inflation " + std::to_string(options.inflation) + " must be >= 0");
        const OccupancyGrid<D> expected = adaptiveGridFor(tree, depth);
        if (grid.dims() != expected.dims() || grid.cellSize() != expected.cellSize() || grid.origin() != expected.origin())
            throw InvalidArgument("mapAdaptive needs the grid of adaptiveGridFor(tree, " + std::to_string(depth) + ")");

        std::vector<grid_detail::RuleCell<D>> marks;
        std::vector<grid_detail::RuleBox<D>> grown;
        for (std::size_t i = 0; i < tree.nodes().size(); ++i)
            if (tree.nodes()[i].depth == depth)
            {
                marks.clear();
                grid_detail::adaptiveRuleMarks<D>(tree, static_cast<NodeIndex>(i), depth, options.ratio, options.inflation, marks,
                                                  &grown);
                for (const auto &cell : marks)
                    grid.setOccupied(cell);
            }
        for (const auto &box : grown)
            grid.markCellsNearBox(box.min(), box.max(), options.inflation);
    }

    template OccupancyGrid<2> adaptiveGridFor<2>(const AdaptiveTree<2> &, int);
    template OccupancyGrid<3> adaptiveGridFor<3>(const AdaptiveTree<3> &, int);
    template void mapAdaptive<2>(const AdaptiveTree<2> &, const AdaptiveMappingOptions &, OccupancyGrid<2> &);
    template void mapAdaptive<3>(const AdaptiveTree<3> &, const AdaptiveMappingOptions &, OccupancyGrid<3> &);
}  // namespace aoctomap
