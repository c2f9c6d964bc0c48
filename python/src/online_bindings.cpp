// aoctomap.update_with_scan: map updates from a moving sensor's scans, free space cleared along the rays.

#include "arrays.h"
#include "bindings.h"
#include "py_tree.h"

#include "aoctomap/online/scan_update.h"

namespace aoctomap::python
{
    void bindOnline(py::module_ &m)
    {
        m.def(
            "update_with_scan",
            [](PyTree &t, const py::handle &scan, const py::handle &origin, double rayRadius, double rayAngle, double margin,
               double grazingAngle, double minSpacing, std::size_t leafBudget, int threads, const py::handle &misses) {
                const PointCloud cloud = cloudOf(scan, "scan");
                const PointCloud missCloud = misses.is_none() ? PointCloud{} : cloudOf(misses, "misses");
                const Point3 o = t.dim() == 2 ? Point3(vectorOf<2>(origin, "origin").x(), vectorOf<2>(origin, "origin").y(), 0)
                                              : Point3(vectorOf<3>(origin, "origin"));
                const ScanUpdateOptions options{rayRadius, rayAngle, margin, grazingAngle, minSpacing, leafBudget, threads};
                const ScanUpdateResult r =
                    t.changeReportingCells([&](auto &tree) { return updateWithScan(tree, cloud, o, options, missCloud); });
                py::dict out;
                out["cleared"] = r.cleared;
                out["inserted"] = r.inserted;
                out["outside_domain"] = r.outsideDomain;
                out["near_map"] = r.nearMap;
                out["compacted_leaves"] = r.compactedLeaves;
                out["compacted_points"] = r.compactedPoints;
                return out;
            },
            py::arg("tree"), py::arg("scan"), py::arg("origin"), py::kw_only(), py::arg("ray_radius") = -1.0,
            py::arg("ray_angle") = 0.0, py::arg("margin") = -1.0, py::arg("grazing_angle") = ScanUpdateOptions{}.grazingAngle,
            py::arg("min_spacing") = -1.0, py::arg("leaf_budget") = 64, py::arg("threads") = 0, py::arg("misses") = py::none(),
            "one scan (hits in the world frame, from the sensor at origin): clears the map points the rays show free, "
            "inserts the hits, compacts leaves over the budget (scan_update.h states the rule; -1: the defaults in leaf "
            "sizes; threads: 0 for every core). Returns the counts. Planners made on the tree before catch up at "
            "their next plan(): their grids are redrawn where the scan changed the map. misses: the beams that returned "
            "nothing, as the point at the sensor's range along each; they clear as rays and add nothing.");
    }
}  // namespace aoctomap::python
