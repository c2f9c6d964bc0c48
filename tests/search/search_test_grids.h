#pragma once
// Grids for the search tests: random obstacles at a density, and corridor worlds (walls with
// one-cell gaps) where the no-corner-cutting rules decide everything.

#include "aoctomap/grid/occupancy_grid.h"

#include <random>
#include <vector>

namespace aoctomap::test
{
    template <int D>
    OccupancyGrid<D> randomGrid(const std::array<int, D> &dims, double density, std::mt19937 &rng)
    {
        OccupancyGrid<D> grid(dims, 1.0, Eigen::Matrix<double, D, 1>::Zero());
        std::bernoulli_distribution blocked(density);
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            if (blocked(rng))
                grid.setOccupied(grid.cellAt(i));
        return grid;
    }

    /// Walls across axis 1 every other layer, each with a few one-cell gaps; in 3D the walls are
    /// plates with holes. Free space is a set of one-cell-wide corridors joined through the gaps.
    template <int D>
    OccupancyGrid<D> corridorGrid(const std::array<int, D> &dims, int gapsPerWall, std::mt19937 &rng)
    {
        OccupancyGrid<D> grid(dims, 1.0, Eigen::Matrix<double, D, 1>::Zero());
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const auto cell = grid.cellAt(i);
            if (cell[1] % 2 == 1)
                grid.setOccupied(cell);
        }
        for (int layer = 1; layer < dims[1]; layer += 2)
            for (int g = 0; g < gapsPerWall; ++g)
            {
                std::array<int, D> hole{};
                for (int axis = 0; axis < D; ++axis)
                    hole[axis] = std::uniform_int_distribution<int>(0, dims[axis] - 1)(rng);
                hole[1] = layer;
                grid.setOccupied(hole, false);
            }
        return grid;
    }

    template <int D>
    std::vector<std::array<int, D>> freeCells(const OccupancyGrid<D> &grid)
    {
        std::vector<std::array<int, D>> cells;
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
            if (grid.free(grid.cellAt(i)))
                cells.push_back(grid.cellAt(i));
        return cells;
    }
}  // namespace aoctomap::test
