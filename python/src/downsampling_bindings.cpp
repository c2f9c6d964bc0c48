// aoctomap.hull_downsample and the baselines it is measured against.

#include "arrays.h"
#include "bindings.h"
#include "py_tree.h"

#include "aoctomap/downsampling/baselines.h"
#include "aoctomap/downsampling/hull_downsampling.h"

namespace aoctomap::python
{
    void bindDownsampling(py::module_ &m)
    {
        m.def(
            "hull_downsample",
            [](const PyTree &t, int threads, bool meshes) -> py::object {
                HullDownsampleResult result = t.read([&](const auto &tree) {
                    const py::gil_scoped_release release;
                    return hullDownsample(tree, {threads, meshes});
                });
                py::array_t<std::uint32_t> kept = arrayOwning(std::move(result.kept));
                if (!meshes)
                    return kept;
                std::vector<std::int32_t> triangles;
                triangles.reserve(3 * result.mesh.triangles.size());
                for (const auto &triangle : result.mesh.triangles)
                    triangles.insert(triangles.end(), triangle.begin(), triangle.end());
                py::array_t<std::int32_t> faces = arrayOwning(std::move(triangles));
                return py::make_tuple(kept, rowsOwning(std::move(result.mesh.vertices)),
                                      faces.attr("reshape")(py::make_tuple(-1, 3)));
            },
            py::arg("tree"), py::kw_only(), py::arg("threads") = 0, py::arg("meshes") = false,
            "the paper's Algorithm 3 on every leaf: the input rows of the kept points (uint32, leaf after leaf); with "
            "meshes=True (3D), (kept, vertices (V, 3), triangles (T, 3)) of every leaf's hull surface");
        m.def(
            "voxel_downsample",
            [](const PyTree &t, const py::handle &points) {
                const PointCloud cloud = cloudOf(points, "points");
                PointCloud kept = t.read([&](const auto &tree) {
                    const py::gil_scoped_release release;
                    return voxelGridDownsample(tree, cloud);
                });
                return rowsOwning(std::move(kept.points));
            },
            py::arg("tree"), py::arg("points"),
            "the voxel-grid baseline: one point per leaf, the centroid of its points (points: the array the tree was built from)");
        m.def(
            "random_sample",
            [](std::size_t n, std::size_t keep, std::uint64_t seed) { return arrayOwning(randomSample(n, keep, seed)); },
            py::arg("n"), py::arg("keep"), py::arg("seed") = 0, "keep distinct indices of range(n), seeded, ascending");
        m.def(
            "cloud_distances",
            [](const py::handle &original, const py::handle &sample, int threads) {
                const PointCloud a = cloudOf(original, "original"), b = cloudOf(sample, "sample");
                CloudDistances d;
                {
                    const py::gil_scoped_release release;
                    d = cloudDistances(a, b, threads);
                }
                py::dict out;
                out["mean_original_to_sample"] = d.meanOriginalToSample;
                out["mean_sample_to_original"] = d.meanSampleToOriginal;
                out["chamfer"] = d.chamfer;
                out["hausdorff"] = d.hausdorff;
                return out;
            },
            py::arg("original"), py::arg("sample"), py::kw_only(), py::arg("threads") = 0,
            "exact nearest-point distances between two clouds: the two means, Chamfer (their sum) and Hausdorff");
    }
}  // namespace aoctomap::python
