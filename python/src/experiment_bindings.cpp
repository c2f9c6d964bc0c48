// The paper's experiment one map at a time, for aoctomap.sweep: the rows `aoctomap experiment
// perlin --csv` writes for the same maps.

#include "bindings.h"

#include "perlin_experiment.h"

#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <optional>

namespace aoctomap::python
{
    namespace py = pybind11;

    void bindExperiment(py::module_ &m)
    {
        m.attr("EXPERIMENT_CSV_HEADER") = experiment::kCsvHeader;
        m.def(
            "experiment_rows",
            [](const std::vector<std::uint64_t> &seeds, const std::vector<double> &cells, double radius, int threads) {
                for (const double s : cells)
                    if (!(s > 0))
                        throw py::value_error("cells must be positive");
                if (!(radius >= 0) || !std::isfinite(radius))
                    throw py::value_error("radius must be finite and >= 0");
                if (threads < 0)
                    throw py::value_error("threads must be >= 0 (0: every core)");
                std::string rows;
                const py::gil_scoped_release release;
                // The maps' parallel parts (tree builds, map sampling) on at most this many threads
                // of the process: a single-threaded Dask worker must not take the other cores.
                std::optional<tbb::global_control> limit;
                if (threads > 0)
                    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
                for (const std::uint64_t seed : seeds)
                    rows += experiment::perlinCsvRows(experiment::runPerlinMap(seed, cells, radius), cells);
                return rows;
            },
            py::arg("seeds"), py::arg("cells"), py::arg("radius") = 0.2, py::arg("threads") = 0,
            "the experiment's CSV rows (without the header) for these map seeds, one map after another; threads: "
            "at most that many for a map's parallel parts (0: every core)");
    }
}  // namespace aoctomap::python
