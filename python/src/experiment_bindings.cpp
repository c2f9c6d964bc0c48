// The paper's experiment one map at a time, for aoctomap.sweep: the rows `aoctomap experiment
// perlin --csv` writes for the same maps.

#include "bindings.h"

#include "perlin_experiment.h"

#include <pybind11/stl.h>

namespace aoctomap::python
{
    namespace py = pybind11;

    void bindExperiment(py::module_ &m)
    {
        m.attr("EXPERIMENT_CSV_HEADER") = experiment::kCsvHeader;
        m.def(
            "experiment_rows",
            [](const std::vector<std::uint64_t> &seeds, const std::vector<double> &cells, double radius) {
                for (const double s : cells)
                    if (!(s > 0))
                        throw py::value_error("cells must be positive");
                if (!(radius >= 0) || !std::isfinite(radius))
                    throw py::value_error("radius must be finite and >= 0");
                std::string rows;
                const py::gil_scoped_release release;
                for (const std::uint64_t seed : seeds)
                    rows += experiment::perlinCsvRows(experiment::runPerlinMap(seed, cells, radius), cells);
                return rows;
            },
            py::arg("seeds"), py::arg("cells"), py::arg("radius") = 0.2,
            "the experiment's CSV rows (without the header) for these map seeds, on one thread");
    }
}  // namespace aoctomap::python
