// aoctomap.Planner and aoctomap.plan: the planning pipeline of GridPlanner (grid from the tree, JPS,
// dynamic partition on failure, polish, the exact check against the points).

#include "arrays.h"
#include "bindings.h"
#include "py_tree.h"

#include "aoctomap/detail/statistics.h"
#include "aoctomap/planning/grid_planner.h"

#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <tuple>

namespace aoctomap::python
{
    namespace
    {
        struct PyPlanResult
        {
            std::string status, message;
            int dim = 0;
            py::array_t<double> path, gridPath;
            double length = 0, gridLength = 0, timeMs = 0, cellSize = 0, gridMs = 0;
            std::size_t refinements = 0, refinedUnits = 0, cells = 0, expanded = 0, points = 0;
            bool polished = false, anyAngleRoute = false, detour = false;

            bool found() const { return status == "exact"; }
            /// The fields of `aoctomap plan`'s JSON line (tree_ms aside: the tree is the caller's).
            py::dict asDict() const
            {
                py::dict d;
                d["status"] = status;
                d["length"] = found() ? py::object(py::float_(length)) : py::none();
                d["grid_length"] = found() ? py::object(py::float_(gridLength)) : py::none();
                d["time_ms"] = timeMs;
                d["refinements"] = refinements;
                d["polished"] = polished;
                d["any_angle_route"] = anyAngleRoute;
                d["detour"] = detour;
                d["cells"] = cells;
                d["cell_size"] = cellSize;
                d["refined_units"] = refinedUnits;
                d["expanded"] = expanded;
                d["waypoints"] = path.shape(0);
                d["points"] = points;
                d["dim"] = dim;
                d["grid_ms"] = gridMs;
                d["message"] = message;
                return d;
            }
        };

        /// The base depth whose cell edge is `cell` (to 1e-9), or ValueError listing the tree's edges near it.
        template <int D>
        int depthForCell(const AdaptiveTree<D> &tree, double cell)
        {
            if (!(cell > 0) || !std::isfinite(cell))
                throw py::value_error("cell must be finite and > 0");
            for (int depth = 0; depth <= AdaptiveTree<D>::kMaxDepth; ++depth)
                if (std::abs(tree.cellSize(depth) - cell) <= 1e-9 * cell)
                    return depth;
            std::ostringstream edges;
            for (int depth = std::max(0, tree.depth() - 6); depth <= tree.depth(); ++depth)
                edges << (depth > std::max(0, tree.depth() - 6) ? ", " : "") << tree.cellSize(depth);
            throw py::value_error("cell " + std::to_string(cell) + " is not a cell edge of this tree (domain edge / 2^depth: " +
                                  edges.str() + ", ...); build the tree with leaf_size = cell / 2^levels");
        }

        class PyPlanner
        {
            // First: the members below deduce their return type from it.
            template <typename F>
            decltype(auto) withPlanner(F &&f)
            {
                if (auto &flat = std::get<0>(planners_))
                    return f(*flat);
                return f(*std::get<1>(planners_));
            }

        public:
            PyPlanner(std::shared_ptr<PyTree> pyTree, double radius, std::optional<std::pair<py::object, py::object>> region,
                      std::optional<double> cell, const std::string &mapping, std::optional<int> refine,
                      std::optional<double> corridor, std::optional<double> inflation, double maxCells, double timeLimit,
                      bool shortcut, bool anyAngle, double heuristicWeight, double detourTolerance)
              : tree_(std::move(pyTree))
            {
                if (mapping != "fixed" && mapping != "adaptive")
                    throw py::value_error("mapping must be 'fixed' or 'adaptive', not '" + mapping + "'");
                if (!(maxCells >= 1 && maxCells <= 1e12))
                    throw py::value_error("max_cells must lie in 1 .. 1e12");
                if (!(heuristicWeight >= 1) || !std::isfinite(heuristicWeight))
                    throw py::value_error("heuristic_weight must be finite and >= 1, not " + std::to_string(heuristicWeight));
                if (!(detourTolerance >= 0) || !std::isfinite(detourTolerance))
                    throw py::value_error("detour_tolerance must be finite and >= 0, not " + std::to_string(detourTolerance));
                revision_ = tree_->revision();
                tree_->read([&](const auto &tree) {
                    constexpr int D = dimOf<decltype(tree)>;
                    using Box = Eigen::AlignedBox<double, D>;
                    GridPlannerOptions options;
                    options.grid.mapping = mapping == "fixed" ? GridMapping::Fixed : GridMapping::Adaptive;
                    options.grid.maxCells = static_cast<std::size_t>(maxCells);
                    options.radius = radius;
                    options.timeLimit = timeLimit;
                    options.shortcut = shortcut;
                    options.anyAngleRoute = anyAngle;
                    options.heuristicWeight = heuristicWeight;
                    options.detourTolerance = detourTolerance;
                    options.corridorCells = corridor.value_or(defaultCorridorCells<D>());
                    if (inflation)
                        options.grid.inflation = *inflation;
                    // The map region: given, or the points' box (as `aoctomap plan --cloud`).
                    const Box box = region         ? boxOf<D>(*region, "region")
                                    : tree.empty() ? tree.domain()
                                                   : Box(tree.node(tree.root()).nodeBoundary);
                    const std::optional<int> base = cell ? std::optional<int>(depthForCell(tree, *cell)) : std::nullopt;
                    // The same rule as JpsPlanner's when the caller chooses neither (defaultGridDepths).
                    const GridDepths depths =
                        defaultGridDepths<D>(tree, box, options.grid.mapping, radius, options.grid.maxCells, base);
                    options.grid.depth = depths.base;
                    options.maxRefinements = refine.value_or(depths.refinements);
                    const py::gil_scoped_release release;
                    std::get<std::unique_ptr<GridPlanner<D>>>(planners_) = std::make_unique<GridPlanner<D>>(tree, box, options);
                });
            }

            PyPlanResult plan(const py::handle &startObject, const py::handle &goalObject)
            {
                return withPlanner([&](auto &planner) {
                    using Planner = std::decay_t<decltype(planner)>;
                    constexpr int D = dimOf<Planner>;
                    const auto start = vectorOf<D>(startObject, "start"), goal = vectorOf<D>(goalObject, "goal");
                    PlanResult<D> result;
                    bool stale = false;
                    {
                        const py::gil_scoped_release release;
                        const std::shared_lock treeLock(tree_->mutex());
                        const std::lock_guard lock(mutex_);
                        // Scan updates since the last query: the grid is redrawn where they changed the map.
                        if (tree_->revision() != revision_)
                        {
                            const std::optional<std::vector<Box3>> cells = tree_->changedCellsSince(revision_);
                            stale = !cells;
                            if (cells)
                            {
                                planner.updateMap(Span<const Box3>(*cells));
                                revision_ = tree_->revision();
                            }
                        }
                        if (!stale)
                            result = planner.plan(start, goal);
                    }
                    if (stale)
                        throw py::value_error("the tree changed after this Planner was made, and not only by update_with_scan "
                                              "(the changes a Planner catches up with); make a new Planner");
                    PyPlanResult out;
                    out.status = planStatusName(result.status);
                    out.message = std::move(result.message);
                    out.dim = D;
                    out.path = rowsCopied(result.path, D);
                    out.gridPath = rowsCopied(result.gridPath, D);
                    out.length = result.length;
                    out.gridLength = result.gridLength;
                    out.timeMs = result.timeMs;
                    out.cellSize = result.cellSize;
                    out.gridMs = planner.baseGridMs();
                    out.refinements = result.refinements;
                    out.refinedUnits = result.refinedUnits;
                    out.cells = result.cells;
                    out.expanded = result.expanded;
                    out.points = planner.tree().pointCount();
                    out.polished = result.polished;
                    out.anyAngleRoute = result.anyAngleRoute;
                    out.detour = result.detour;
                    return out;
                });
            }

            /// The median wall time of the same query called from C++ `repeats` times: the anchor of
            /// the binding's overhead (bench/bench_python.py).
            double cppMedianNs(const py::handle &startObject, const py::handle &goalObject, int repeats)
            {
                return withPlanner([&](auto &planner) {
                    using Planner = std::decay_t<decltype(planner)>;
                    constexpr int D = dimOf<Planner>;
                    const auto start = vectorOf<D>(startObject, "start"), goal = vectorOf<D>(goalObject, "goal");
                    const py::gil_scoped_release release;
                    const std::shared_lock treeLock(tree_->mutex());
                    const std::lock_guard lock(mutex_);
                    std::vector<double> times;
                    for (int i = 0; i < repeats; ++i)
                    {
                        const auto begin = std::chrono::steady_clock::now();
                        const PlanResult<D> result = planner.plan(start, goal);
                        times.push_back(
                            std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - begin).count());
                    }
                    return detail::median(times);
                });
            }

            double gridMs()
            {
                return withPlanner([](const auto &planner) { return planner.baseGridMs(); });
            }

        private:
            std::shared_ptr<PyTree> tree_;
            std::uint64_t revision_ = 0;
            /// The planner of the tree's dimension (the other stays null).
            std::tuple<std::unique_ptr<GridPlanner<2>>, std::unique_ptr<GridPlanner<3>>> planners_;
            std::mutex mutex_;  // one query at a time per planner
        };

        const char *const kPlannerDoc = R"doc(
The planning pipeline on a tree: a grid from the tree, JPS, dynamic partition where the search
fails, shortcutting (and in 2D the corridor polish), and the exact check of every segment against
the points with the robot radius. A path reported as found keeps more than `radius` from every
point.

Planner(tree, *, radius, region=None, cell=None, mapping="adaptive", refine=None, corridor=None,
        inflation=None, max_cells=16777216, time_limit=10.0, shortcut=True, any_angle=False,
        heuristic_weight=1.0, detour_tolerance=0.0)

With only a radius, the base cell and refinement levels follow JpsPlanner's rule
(defaultGridDepths in grid_planner.h): base cells of at most radius / 2, refined down to radius / 4.
region: (low, high) the path must stay in; default the points' box. cell: the base cell edge (one of
the tree's cell edges). refine: partition levels. corridor: polish corridor in base cells (default 2
in 2D, 0 in 3D). inflation: how far the grid grows obstacles (default the radius less half a base cell;
0 is the paper's mapping). max_cells: the cell budget of every grid. time_limit: seconds per query.
heuristic_weight: w >= 1 orders the searches by g + w h; 1 keeps them optimal, w > 1 finds a grid path
of at most w times the optimal cost, faster where the straight way is blocked.
detour_tolerance: t > 0 takes, before any search, a path through one waypoint at most (1 + t) times
the straight line from start to goal, so within (1 + t) of the shortest path (JpsPlanner: 0.02).
The tree may change between queries through update_with_scan: plan() first redraws the grid where
the scans changed the map. Any other change (insert, remove_points, ...) makes plan() raise.)doc";
    }  // namespace

    void bindPlanning(py::module_ &m)
    {
        py::class_<PyPlanResult>(m, "PlanResult",
                                 "The outcome of one query; as_dict() gives the fields of `aoctomap plan`'s JSON")
            .def_readonly("status", &PyPlanResult::status, "'exact', 'no_path', 'invalid_start', 'invalid_goal' or 'timeout'")
            .def_property_readonly("found", &PyPlanResult::found)
            .def_readonly("message", &PyPlanResult::message, "why the query ended without a path, or ''")
            .def_readonly("path", &PyPlanResult::path, "(K, dim) waypoints from start to goal; empty unless found")
            .def_readonly("grid_path", &PyPlanResult::gridPath, "the path through the cell centres JPS found")
            .def_readonly("length", &PyPlanResult::length)
            .def_readonly("grid_length", &PyPlanResult::gridLength)
            .def_readonly("time_ms", &PyPlanResult::timeMs)
            .def_readonly("grid_ms", &PyPlanResult::gridMs, "milliseconds the planner's grids took to build")
            .def_readonly("refinements", &PyPlanResult::refinements)
            .def_readonly("refined_units", &PyPlanResult::refinedUnits)
            .def_readonly("cells", &PyPlanResult::cells)
            .def_readonly("cell_size", &PyPlanResult::cellSize)
            .def_readonly("expanded", &PyPlanResult::expanded)
            .def_readonly("polished", &PyPlanResult::polished)
            .def_readonly("any_angle_route", &PyPlanResult::anyAngleRoute)
            .def_readonly("detour", &PyPlanResult::detour, "whether the path is the one-waypoint detour (detour_tolerance)")
            .def("as_dict", &PyPlanResult::asDict)
            .def("__repr__", [](const PyPlanResult &r) {
                return "<aoctomap.PlanResult " + r.status + (r.found() ? " length=" + std::to_string(r.length) : "") +
                       " waypoints=" + std::to_string(r.path.shape(0)) +
                       (r.message.empty() ? "" : " message='" + r.message + "'") + ">";
            });

        py::class_<PyPlanner>(m, "Planner", kPlannerDoc)
            .def(py::init<std::shared_ptr<PyTree>, double, std::optional<std::pair<py::object, py::object>>,
                          std::optional<double>, const std::string &, std::optional<int>, std::optional<double>,
                          std::optional<double>, double, double, bool, bool, double, double>(),
                 py::arg("tree"), py::kw_only(), py::arg("radius"), py::arg("region") = py::none(), py::arg("cell") = py::none(),
                 py::arg("mapping") = "adaptive", py::arg("refine") = py::none(), py::arg("corridor") = py::none(),
                 py::arg("inflation") = py::none(), py::arg("max_cells") = 16777216.0, py::arg("time_limit") = 10.0,
                 py::arg("shortcut") = true, py::arg("any_angle") = false, py::arg("heuristic_weight") = 1.0,
                 py::arg("detour_tolerance") = 0.0)
            .def("plan", &PyPlanner::plan, py::arg("start"), py::arg("goal"), "one query from start to goal: a PlanResult")
            .def_property_readonly("grid_ms", &PyPlanner::gridMs, "milliseconds the base (and polish) grids took to build")
            .def("_cpp_median_ns", &PyPlanner::cppMedianNs, py::arg("start"), py::arg("goal"), py::arg("repeats"));
    }
}  // namespace aoctomap::python
