// aoctomap.read_cloud / write_cloud: the point cloud formats (.xyz .ply .pcd, .bt to read).

#include "arrays.h"
#include "bindings.h"

#include "aoctomap/io/point_cloud_io.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include <optional>

namespace aoctomap::python
{
    void bindIo(py::module_ &m)
    {
        m.def(
            "read_cloud",
            [](const std::filesystem::path &path) {
                PointCloud cloud;
                {
                    const py::gil_scoped_release release;
                    cloud = readPointCloud(path.string());
                }
                return rowsOwning(std::move(cloud.points));
            },
            py::arg("path"),
            "reads a point cloud (.xyz/.txt/.pts, .ply, .pcd, OctoMap .bt; by extension) into an (N, 3) float64 array; "
            "aoctomap.ParseError names the file and the line or byte offset of bad content");
        m.def(
            "write_cloud",
            [](const std::filesystem::path &path, const py::handle &points, std::optional<std::string> encoding,
               bool doublePrecision) {
                CloudWriteOptions options;
                options.doublePrecision = doublePrecision;
                if (encoding)
                {
                    if (*encoding == "ascii")
                        options.encoding = CloudEncoding::Ascii;
                    else if (*encoding == "binary")
                        options.encoding = CloudEncoding::Binary;
                    else if (*encoding == "binary_big_endian")
                        options.encoding = CloudEncoding::BinaryBigEndian;
                    else if (*encoding == "binary_compressed")
                        options.encoding = CloudEncoding::BinaryCompressed;
                    else
                        throw py::value_error("encoding must be ascii, binary, binary_big_endian or binary_compressed, not '" +
                                              *encoding + "'");
                }
                const PointCloud cloud = cloudOf(points, "points");
                const py::gil_scoped_release release;
                writePointCloud(path.string(), cloud, options);
            },
            py::arg("path"), py::arg("points"), py::kw_only(), py::arg("encoding") = py::none(),
            py::arg("double_precision") = false,
            "writes an (N, 2|3) array as a point cloud, the format by extension (.xyz, .ply, .pcd)");
    }
}  // namespace aoctomap::python
