// aoctomap.Grid: the uniform occupancy grids the planners search, mapped from a tree.

#include "arrays.h"
#include "bindings.h"
#include "py_tree.h"

#include "aoctomap/grid/adaptive_mapping.h"
#include "aoctomap/grid/grid_mapping.h"

#include <pybind11/stl.h>

#include <optional>
#include <variant>

namespace aoctomap::python
{
    namespace
    {
        /// A grid never changes once made, so its bit words can be handed out as a view.
        struct PyGrid
        {
            std::variant<OccupancyGrid<2>, OccupancyGrid<3>> grid;
        };

        /// Occupancy as a bool array indexed [x, y(, z)] (a copy: the grid keeps one bit a cell).
        template <int D>
        py::array_t<bool> occupiedArray(const OccupancyGrid<D> &grid)
        {
            std::vector<py::ssize_t> shape, strides;
            py::ssize_t stride = 1;
            for (int axis = 0; axis < D; ++axis)
            {
                shape.push_back(grid.dims()[static_cast<std::size_t>(axis)]);
                strides.push_back(stride);  // x fastest, as the grid's own linear index
                stride *= grid.dims()[static_cast<std::size_t>(axis)];
            }
            py::array_t<bool> out(shape, strides);
            bool *data = out.mutable_data();
            for (std::size_t i = 0; i < grid.cellCount(); ++i)
                data[i] = grid.occupied(grid.cellAt(i));
            return out;
        }
    }  // namespace

    void bindGrids(py::module_ &m)
    {
        py::class_<PyGrid, std::shared_ptr<PyGrid>>(m, "Grid", R"doc(
A uniform occupancy grid (one bit a cell), as the planners search it. Made by Tree.fixed_grid or
Tree.adaptive_grid; it never changes.)doc")
            .def_property_readonly("dim", [](const PyGrid &g) { return g.grid.index() == 0 ? 2 : 3; })
            .def_property_readonly(
                "shape",
                [](const PyGrid &g) {
                    return std::visit(
                        [](const auto &grid) {
                            py::tuple shape(grid.dims().size());
                            for (std::size_t a = 0; a < grid.dims().size(); ++a)
                                shape[a] = grid.dims()[a];
                            return shape;
                        },
                        g.grid);
                },
                "cells along x, y(, z)")
            .def_property_readonly(
                "cell_size", [](const PyGrid &g) { return std::visit([](const auto &grid) { return grid.cellSize(); }, g.grid); })
            .def_property_readonly(
                "origin",
                [](const PyGrid &g) { return std::visit([](const auto &grid) { return vectorArray(grid.origin()); }, g.grid); },
                "world position of the corner of cell (0, ...)")
            .def_property_readonly(
                "occupied_count",
                [](const PyGrid &g) { return std::visit([](const auto &grid) { return grid.occupiedCount(); }, g.grid); })
            .def(
                "occupied",
                [](const PyGrid &g) { return std::visit([](const auto &grid) { return occupiedArray(grid); }, g.grid); },
                "a bool array indexed [x, y(, z)], True where a cell is occupied (a copy)")
            .def_property_readonly(
                "words",
                [](const std::shared_ptr<PyGrid> &g) {
                    return std::visit(
                        [&](const auto &grid) {
                            // Rows of words along x, one row per (y(, z)): a read-only view, alive with the grid.
                            const auto &words = grid.words();
                            py::array_t<std::uint64_t> view({static_cast<py::ssize_t>(words.size())},
                                                            {static_cast<py::ssize_t>(sizeof(std::uint64_t))}, words.data(),
                                                            py::cast(g));
                            py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
                            return view;
                        },
                        g->grid);
                },
                "the grid's bit words (a read-only view, no copy): bit i of word w of a row is the cell "
                "x = 64 w + i; rows of words_per_row words follow y, then z; padding bits read as occupied")
            .def_property_readonly(
                "words_per_row",
                [](const PyGrid &g) { return std::visit([](const auto &grid) { return grid.wordsPerRow(); }, g.grid); })
            .def(
                "cell_of",
                [](const PyGrid &g, const py::handle &p) {
                    return std::visit(
                        [&](const auto &grid) {
                            constexpr int D = dimOf<decltype(grid)>;
                            const auto cell = grid.cellOf(vectorOf<D>(p, "p"));
                            return py::tuple(py::cast(std::vector<int>(cell.begin(), cell.end())));
                        },
                        g.grid);
                },
                py::arg("p"), "the cell holding a world point (may lie outside the grid)");

        py::class_<PyTree, std::shared_ptr<PyTree>> treeClass =
            py::reinterpret_borrow<py::class_<PyTree, std::shared_ptr<PyTree>>>(m.attr("Tree"));
        treeClass
            .def(
                "fixed_grid",
                [](const PyTree &t, double cell, double inflation, std::optional<std::pair<py::object, py::object>> region) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        auto grid = emptyGridOver<D>(region ? boxOf<D>(*region, "region") : tree.domain(), cell);
                        {
                            const py::gil_scoped_release release;
                            mapFixed<D>(tree, inflation, grid);
                        }
                        return std::make_shared<PyGrid>(PyGrid{std::move(grid)});
                    });
                },
                py::arg("cell"), py::kw_only(), py::arg("inflation") = 0.0, py::arg("region") = py::none(),
                "the fixed mapping: a cell of edge `cell` is occupied iff a point lies within `inflation` of it; "
                "over `region` ((low, high), default the tree's domain)")
            .def(
                "adaptive_grid",
                [](const PyTree &t, int depth, double ratio, double inflation) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        const int at = depth < 0 ? tree.depth() : depth;
                        auto grid = adaptiveGridFor<D>(tree, at);
                        {
                            const py::gil_scoped_release release;
                            mapAdaptive<D>(tree, {at, ratio, inflation}, grid);
                        }
                        return std::make_shared<PyGrid>(PyGrid{std::move(grid)});
                    });
                },
                py::kw_only(), py::arg("depth") = -1, py::arg("ratio") = 0.5, py::arg("inflation") = 0.0,
                "the paper's adaptive mapping (SplitBoundary against NodeBoundary) at a tree depth (-1: the build depth)");
    }
}  // namespace aoctomap::python
