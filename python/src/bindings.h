#pragma once
// One function per part of the library, each adding its classes and functions to the module.

#include <pybind11/pybind11.h>

namespace aoctomap::python
{
    void bindTree(pybind11::module_ &m);
    void bindGrids(pybind11::module_ &m);
    void bindPlanning(pybind11::module_ &m);
    void bindIo(pybind11::module_ &m);
    void bindDownsampling(pybind11::module_ &m);
    void bindScenes(pybind11::module_ &m);
    void bindOnline(pybind11::module_ &m);
    void bindExperiment(pybind11::module_ &m);
}  // namespace aoctomap::python
