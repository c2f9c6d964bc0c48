#include "aoctomap/grid/adaptive_mapping.h"

#include "aoctomap/error.h"

#include <cmath>
#include <string>

namespace aoctomap
{
    namespace
    {
        /// The grid cell at corner q of the tree cell with integer coordinates `cell`.
        template <int D>
        typename OccupancyGrid<D>::Cell cornerCell(const std::array<std::uint32_t, D> &cell, int q)
        {
            typename OccupancyGrid<D>::Cell corner;
            for (int axis = 0; axis < D; ++axis)
                corner[axis] = static_cast<int>(cell[axis]) + ((q >> axis) & 1);
            return corner;
        }

        /// Both corners of every diagonal pair of quadrants that both hold points.
        template <int D>
        void markDiagonalPairs(OccupancyGrid<D> &grid, const std::array<std::uint32_t, D> &cell,
                               const std::array<bool, (1 << D)> &holds)
        {
            constexpr int kChildren = 1 << D;
            for (int q = 0; q < kChildren; ++q)
                if (holds[q] && holds[q ^ (kChildren - 1)])
                    grid.setOccupied(cornerCell<D>(cell, q));
        }
    }  // namespace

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
        using Vector = typename AdaptiveTree<D>::Vector;
        using NodeIndex = typename AdaptiveTree<D>::NodeIndex;
        constexpr int kChildren = AdaptiveTree<D>::kChildren;
        const int depth = options.depth < 0 ? tree.depth() : options.depth;
        if (!(options.ratio >= 0 && options.ratio < 1))
            throw InvalidArgument("adaptive mapping ratio " + std::to_string(options.ratio) + " must lie in [0, 1)");
        if (!(options.inflation >= 0) || !std::isfinite(options.inflation))
            throw InvalidArgument("adaptive mapping inflation " + std::to_string(options.inflation) + " must be >= 0");
        const OccupancyGrid<D> expected = adaptiveGridFor(tree, depth);
        if (grid.dims() != expected.dims() || grid.cellSize() != expected.cellSize() || grid.origin() != expected.origin())
            throw InvalidArgument("mapAdaptive needs the grid of adaptiveGridFor(tree, " + std::to_string(depth) + ")");

        const double h = tree.cellSize(depth) / 2;
        const double safeHalfWidth = options.ratio * h;
        // At or past this distance from the centre a point is within the inflation of a face.
        const double faceLimit = h - options.inflation;
        std::vector<NodeIndex> stack;
        for (std::size_t i = 0; i < tree.nodes().size(); ++i)
        {
            const auto &node = tree.nodes()[i];
            if (node.depth != depth)
                continue;
            const Vector centre = tree.splitBoundary(static_cast<NodeIndex>(i)).center();
            std::array<bool, kChildren> holds{};
            if (!node.isLeaf() && options.inflation == 0)
            {
                // The children answer without a look at the points: a quadrant holds points iff its
                // child exists, and holds an unsafe point iff the child's NodeBoundary leaves the
                // central box (each box face is some point's coordinate); such a point's grid cell
                // is the quadrant's corner.
                const Eigen::AlignedBox<double, D> central(Vector(centre.array() - safeHalfWidth),
                                                           Vector(centre.array() + safeHalfWidth));
                for (int q = 0; q < kChildren; ++q)
                {
                    const NodeIndex child = node.children[q];
                    if (child == AdaptiveTree<D>::kNone)
                        continue;
                    holds[q] = true;
                    if (!central.contains(tree.node(child).nodeBoundary))
                        grid.setOccupied(cornerCell<D>(node.cell, q));
                }
                markDiagonalPairs<D>(grid, node.cell, holds);
                continue;
            }
            // The points below the node: its own if a leaf, else its leaves'.
            stack.assign(1, static_cast<NodeIndex>(i));
            while (!stack.empty())
            {
                const NodeIndex current = stack.back();
                stack.pop_back();
                const auto &n = tree.node(current);
                if (!n.isLeaf())
                {
                    for (NodeIndex child : n.children)
                        if (child != AdaptiveTree<D>::kNone)
                            stack.push_back(child);
                    continue;
                }
                for (const Vector &p : tree.leafPoints(current))
                {
                    int q = 0;
                    for (int axis = 0; axis < D; ++axis)
                        q |= (p[axis] >= centre[axis] ? 1 : 0) << axis;
                    holds[q] = true;
                    const double offCentre = (p - centre).cwiseAbs().maxCoeff();
                    if (offCentre > safeHalfWidth || offCentre >= faceLimit)
                        grid.markCellsWithin(p, options.inflation);
                }
            }
            markDiagonalPairs<D>(grid, node.cell, holds);
        }
    }

    template OccupancyGrid<2> adaptiveGridFor<2>(const AdaptiveTree<2> &, int);
    template OccupancyGrid<3> adaptiveGridFor<3>(const AdaptiveTree<3> &, int);
    template void mapAdaptive<2>(const AdaptiveTree<2> &, const AdaptiveMappingOptions &, OccupancyGrid<2> &);
    template void mapAdaptive<3>(const AdaptiveTree<3> &, const AdaptiveMappingOptions &, OccupancyGrid<3> &);
}  // namespace aoctomap
