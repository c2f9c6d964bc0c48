// aoctomap.PerlinMap and aoctomap.shapes_scene: the seeded scenes of the benchmarks.

#include "arrays.h"
#include "bindings.h"

#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/shapes_scene.h"

namespace aoctomap::python
{
    void bindScenes(py::module_ &m)
    {
        py::class_<PerlinMap>(m, "PerlinMap", R"doc(
The paper's 2D Perlin-noise map: 200 x 150 m, 1.2M obstacle points, 45% obstacle by default, with a
start and goal in free space. Deterministic for a seed.)doc")
            .def(py::init([](std::uint64_t seed, double width, double height, std::size_t points, double obstacleFraction) {
                     PerlinMapOptions options;
                     options.seed = seed;
                     options.width = width;
                     options.height = height;
                     options.points = points;
                     options.obstacleFraction = obstacleFraction;
                     const py::gil_scoped_release release;
                     return PerlinMap(options);
                 }),
                 py::arg("seed") = 0, py::kw_only(), py::arg("width") = 200.0, py::arg("height") = 150.0,
                 py::arg("points") = 1200000, py::arg("obstacle_fraction") = 0.45)
            .def(
                "sample_points",
                [](const PerlinMap &map) {
                    PointCloud cloud;
                    {
                        const py::gil_scoped_release release;
                        cloud = map.samplePoints();
                    }
                    return rowsOwning(std::move(cloud.points));
                },
                "the obstacle points, (N, 3) with z = 0")
            .def_property_readonly("start", [](const PerlinMap &map) { return vectorArray(map.start().head<2>()); })
            .def_property_readonly("goal", [](const PerlinMap &map) { return vectorArray(map.goal().head<2>()); })
            .def_property_readonly("bounds",
                                   [](const PerlinMap &map) {
                                       const Box3 b = map.bounds();
                                       return boxTuple<2>({b.min.head<2>(), b.max.head<2>()});
                                   })
            .def("is_obstacle", &PerlinMap::isObstacle, py::arg("x"), py::arg("y"));
        m.def(
            "shapes_scene",
            [](std::uint64_t seed, bool floor) {
                ShapesSceneOptions options;
                options.seed = seed;
                options.floor = floor;
                PointCloud cloud;
                {
                    const py::gil_scoped_release release;
                    cloud = generateShapesScene(options);
                }
                return py::make_tuple(rowsOwning(std::move(cloud.points)),
                                      boxTuple<3>({Point3::Zero(), Point3(options.width, options.depth, options.height)}));
            },
            py::arg("seed") = 0, py::kw_only(), py::arg("floor") = false,
            "the 3D shapes scene (arches, helices, cylinders, cuboids in 40 x 40 x 10 m): (points (N, 3), (low, high))");
    }
}  // namespace aoctomap::python
