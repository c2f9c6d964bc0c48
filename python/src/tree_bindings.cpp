// aoctomap.Tree: the adaptive quadtree / octree and its queries.

#include "arrays.h"
#include "bindings.h"
#include "py_tree.h"

#include "aoctomap/error.h"

#include <pybind11/stl.h>

#include <cmath>
#include <optional>

namespace aoctomap::python
{
    namespace
    {
        TreeResolution resolutionOf(std::optional<double> leafSize, std::optional<int> depth, std::optional<double> mcr, double k)
        {
            const int given = (leafSize ? 1 : 0) + (depth ? 1 : 0) + (mcr ? 1 : 0);
            if (given != 1)
                throw py::value_error("give exactly one of leaf_size, depth and mcr (got " + std::to_string(given) + ")");
            if (leafSize)
                return TreeResolution::leafSize(*leafSize);
            if (depth)
                return TreeResolution::depth(*depth);
            return TreeResolution::mcr(*mcr, k);
        }

        template <int D>
        AdaptiveTree<D> buildTree(const PointArray &points, const TreeResolution &resolution,
                                  const std::optional<Eigen::AlignedBox<double, D>> &domain, int threads)
        {
            // The array stays referenced by `points` during the build; the build itself needs no GIL.
            const py::gil_scoped_release release;
            return points.isFloat ? AdaptiveTree<D>(points.floats, resolution, domain, threads)
                                  : AdaptiveTree<D>(points.doubles, resolution, domain, threads);
        }

        /// IndexError unless the index names a node of the tree (a leaf, with `leaf`).
        template <int D>
        typename AdaptiveTree<D>::NodeIndex checkedNode(const AdaptiveTree<D> &tree, long long index, bool leaf)
        {
            if (index < 0 || static_cast<std::size_t>(index) >= tree.nodeCount())
                throw py::index_error("node " + std::to_string(index) + " is not in the tree (it has " +
                                      std::to_string(tree.nodeCount()) + " nodes)");
            const auto node = static_cast<typename AdaptiveTree<D>::NodeIndex>(index);
            if (leaf && !tree.node(node).isLeaf())
                throw py::value_error("node " + std::to_string(index) + " is not a leaf");
            return node;
        }
    }  // namespace

    void bindTree(py::module_ &m)
    {
        py::class_<PyTree, std::shared_ptr<PyTree>>(m, "Tree", R"doc(
The adaptive quadtree (dim=2) or octree (dim=3) over a point cloud (the paper's Data Structures 2
and 3, Algorithm 1).

Tree(points, *, leaf_size=None, depth=None, mcr=None, k=2.0, dim=3, domain=None, threads=0)

points: an (N, 2) or (N, 3) float64 or float32 array, read in place (any strides: no copy is made;
the tree keeps its own reordered points). A 2D tree reads x and y and ignores z.
Give exactly one resolution: leaf_size (leaves of exactly this edge, on the world grid of that
edge), depth (a fixed depth), or mcr (the paper's rule, depth = ceil(log2(L / (k p))), p = mcr).
domain: (low, high) corners of a box holding every point; by default the points' bounds.
threads: 0 builds on every core; the tree is the same for any value.
Raises aoctomap.InvalidArgument for non-finite points (naming the first), points outside the
domain or a resolution out of range.)doc")
            .def(py::init([](const py::handle &points, std::optional<double> leafSize, std::optional<int> depth,
                             std::optional<double> mcr, double k, int dim,
                             std::optional<std::pair<py::object, py::object>> domain, int threads) {
                     if (dim != 2 && dim != 3)
                         throw py::value_error("dim must be 2 or 3, not " + std::to_string(dim));
                     const TreeResolution resolution = resolutionOf(leafSize, depth, mcr, k);
                     const PointArray array = pointArray(points, "points");
                     if (dim == 2)
                         return std::make_shared<PyTree>(buildTree<2>(
                             array, resolution, domain ? std::optional(boxOf<2>(*domain, "domain")) : std::nullopt, threads));
                     return std::make_shared<PyTree>(buildTree<3>(
                         array, resolution, domain ? std::optional(boxOf<3>(*domain, "domain")) : std::nullopt, threads));
                 }),
                 py::arg("points"), py::kw_only(), py::arg("leaf_size") = py::none(), py::arg("depth") = py::none(),
                 py::arg("mcr") = py::none(), py::arg("k") = 2.0, py::arg("dim") = 3, py::arg("domain") = py::none(),
                 py::arg("threads") = 0)
            .def_property_readonly("dim", &PyTree::dim, "2 (quadtree) or 3 (octree)")
            .def_property_readonly(
                "depth", [](const PyTree &t) { return t.read([](const auto &tree) { return tree.depth(); }); },
                "the depth the tree was built at (refinement goes deeper)")
            .def_property_readonly("max_depth",
                                   [](const PyTree &t) { return t.read([](const auto &tree) { return tree.maxDepth(); }); })
            .def_property_readonly("leaf_size",
                                   [](const PyTree &t) { return t.read([](const auto &tree) { return tree.leafSize(); }); })
            .def_property_readonly(
                "domain_size", [](const PyTree &t) { return t.read([](const auto &tree) { return tree.domainSize(); }); },
                "edge L of the root cell")
            .def_property_readonly(
                "domain", [](const PyTree &t) { return t.read([](const auto &tree) { return boxTuple(tree.domain()); }); },
                "(low, high) corners of the root cell")
            .def_property_readonly(
                "bounds",
                [](const PyTree &t) {
                    return t.read([](const auto &tree) {
                        using Box = typename std::decay_t<decltype(tree)>::Box;
                        if (tree.empty())
                            throw py::value_error("an empty tree has no bounds");
                        return boxTuple(Box(tree.node(tree.root()).nodeBoundary));
                    });
                },
                "(low, high) of the points' tight box (the root's NodeBoundary)")
            .def_property_readonly("point_count",
                                   [](const PyTree &t) { return t.read([](const auto &tree) { return tree.pointCount(); }); })
            .def_property_readonly("leaf_count",
                                   [](const PyTree &t) { return t.read([](const auto &tree) { return tree.leafCount(); }); })
            .def_property_readonly("node_count",
                                   [](const PyTree &t) { return t.read([](const auto &tree) { return tree.nodeCount(); }); })
            .def_property_readonly(
                "memory_bytes", [](const PyTree &t) { return t.read([](const auto &tree) { return tree.memoryBytes(); }); },
                "approximate heap bytes held by the tree")
            .def(
                "cell_size",
                [](const PyTree &t, int depth) { return t.read([&](const auto &tree) { return tree.cellSize(depth); }); },
                py::arg("depth"), "edge of a node's cell at this depth")
            .def(
                "leaves",
                [](const PyTree &t) {
                    return t.read([](const auto &tree) {
                        std::vector<std::int32_t> leaves;
                        leaves.reserve(tree.leafCount());
                        tree.forEachLeaf([&](std::int32_t leaf) { leaves.push_back(leaf); });
                        return arrayOwning(std::move(leaves));
                    });
                },
                "every leaf's node index, in Morton order")
            .def(
                "leaf_at",
                [](const PyTree &t, const py::handle &p) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        return tree.leafAt(vectorOf<D>(p, "p"));
                    });
                },
                py::arg("p"), "the leaf whose cell holds p, or -1 (outside the domain, or no points there)")
            .def(
                "leaves_in_box",
                [](const PyTree &t, const py::handle &low, const py::handle &high) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        return arrayOwning(tree.leavesInBox({vectorOf<D>(low, "low"), vectorOf<D>(high, "high")}));
                    });
                },
                py::arg("low"), py::arg("high"), "leaves whose cell intersects the closed box")
            .def(
                "leaf_points",
                [](const PyTree &t, long long leaf) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        return rowsCopied(tree.leafPoints(checkedNode(tree, leaf, true)), D);
                    });
                },
                py::arg("leaf"), "a leaf's points, (k, dim)")
            .def(
                "leaf_indices",
                [](const PyTree &t, long long leaf) {
                    return t.read([&](const auto &tree) {
                        const auto indices = tree.leafInputIndices(checkedNode(tree, leaf, true));
                        return arrayOwning(std::vector<std::uint32_t>(indices.begin(), indices.end()));
                    });
                },
                py::arg("leaf"), "the rows of the input array of a leaf's points (inserted points continue the numbering)")
            .def(
                "split_boundary",
                [](const PyTree &t, long long node) {
                    return t.read([&](const auto &tree) { return boxTuple(tree.splitBoundary(checkedNode(tree, node, false))); });
                },
                py::arg("node"), "(low, high) of a node's cell (the paper's SplitBoundary)")
            .def(
                "node_boundary",
                [](const PyTree &t, long long node) {
                    return t.read(
                        [&](const auto &tree) { return boxTuple(tree.node(checkedNode(tree, node, false)).nodeBoundary); });
                },
                py::arg("node"), "(low, high) of the points below a node (the paper's NodeBoundary)")
            .def(
                "nearest",
                [](const PyTree &t, const py::handle &p) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        const auto nearest = tree.nearest(vectorOf<D>(p, "p"));
                        return py::make_tuple(nearest.found() ? static_cast<long long>(tree.inputIndex(nearest.slot)) : -1LL,
                                              nearest.distance);
                    });
                },
                py::arg("p"), "(row of the nearest point in the input, distance); (-1, inf) on an empty tree")
            .def(
                "any_point_near_segment",
                [](const PyTree &t, const py::handle &a, const py::handle &b, double r) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        return tree.anyPointNearSegment(vectorOf<D>(a, "a"), vectorOf<D>(b, "b"), r);
                    });
                },
                py::arg("a"), py::arg("b"), py::arg("r"), "whether some point lies within r (<= r) of the segment a-b")
            .def(
                "points_near_segment",
                [](const PyTree &t, const py::handle &a, const py::handle &b, double r) {
                    return t.read([&](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        std::vector<std::uint32_t> rows;
                        for (const std::size_t slot : tree.pointsNearSegment(vectorOf<D>(a, "a"), vectorOf<D>(b, "b"), r))
                            rows.push_back(tree.inputIndex(slot));
                        return arrayOwning(std::move(rows));
                    });
                },
                py::arg("a"), py::arg("b"), py::arg("r"), "rows (input indices) of every point within r of the segment a-b")
            .def(
                "points",
                [](const PyTree &t) {
                    return t.read([](const auto &tree) {
                        constexpr int D = dimOf<decltype(tree)>;
                        std::vector<Eigen::Matrix<double, D, 1>> points;
                        std::vector<std::uint32_t> rows;
                        points.reserve(tree.pointCount());
                        rows.reserve(tree.pointCount());
                        tree.forEachLeaf([&](std::int32_t leaf) {
                            const auto p = tree.leafPoints(leaf);
                            const auto i = tree.leafInputIndices(leaf);
                            points.insert(points.end(), p.begin(), p.end());
                            rows.insert(rows.end(), i.begin(), i.end());
                        });
                        return py::make_tuple(rowsOwning(std::move(points)), arrayOwning(std::move(rows)));
                    });
                },
                "(points (N, dim), their input rows): every point the tree holds, leaf after leaf")
            .def(
                "subdivide",
                [](PyTree &t, const std::vector<long long> &leaves) {
                    return t.change([&](auto &tree) {
                        std::vector<std::int32_t> nodes;
                        for (const long long leaf : leaves)
                            nodes.push_back(checkedNode(tree, leaf, true));
                        return arrayOwning(tree.subdivide(nodes));
                    });
                },
                py::arg("leaves"), "splits each leaf one level; returns the new leaves")
            .def(
                "insert",
                [](PyTree &t, const py::handle &points) {
                    const PointCloud cloud = cloudOf(points, "points");
                    t.change([&](auto &tree) { tree.insert(cloud); });
                },
                py::arg("points"), "adds points (an (N, 2|3) array) into the leaves whose cells hold them")
            .def("__repr__", [](const PyTree &t) {
                return t.read([&](const auto &tree) {
                    return "<aoctomap.Tree dim=" + std::to_string(t.dim()) + " points=" + std::to_string(tree.pointCount()) +
                           " leaves=" + std::to_string(tree.leafCount()) + " depth=" + std::to_string(tree.depth()) +
                           " leaf_size=" + std::to_string(tree.leafSize()) + ">";
                });
            });
    }
}  // namespace aoctomap::python
