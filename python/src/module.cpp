// The extension module aoctomap._aoctomap; python/aoctomap/__init__.py re-exports it.

#include "bindings.h"

#include "aoctomap/error.h"

namespace py = pybind11;

PYBIND11_MODULE(_aoctomap, m)
{
    m.doc() = "aoctomap: adaptive quadtree/octree maps of point clouds and Jump Point Search planning on them";
    m.attr("__version__") = AOCTOMAP_VERSION;
    // Library errors keep their C++ message. aoctomap.Error is a RuntimeError; the bad-input ones
    // (InvalidArgument, ParseError) are Errors and ValueErrors both, so either except clause works.
    static PyObject *error = PyErr_NewException("aoctomap.Error", PyExc_RuntimeError, nullptr);
    const py::tuple valueBases = py::make_tuple(py::handle(error), py::handle(PyExc_ValueError));
    static PyObject *invalidArgument = PyErr_NewException("aoctomap.InvalidArgument", valueBases.ptr(), nullptr);
    static PyObject *parseError = PyErr_NewException("aoctomap.ParseError", valueBases.ptr(), nullptr);
    m.attr("Error") = py::handle(error);
    m.attr("InvalidArgument") = py::handle(invalidArgument);
    m.attr("ParseError") = py::handle(parseError);
    py::register_exception_translator([](std::exception_ptr thrown) {
        try
        {
            if (thrown)
                std::rethrow_exception(thrown);
        }
        catch (const aoctomap::ParseError &e)
        {
            PyErr_SetString(parseError, e.what());
        }
        catch (const aoctomap::InvalidArgument &e)
        {
            PyErr_SetString(invalidArgument, e.what());
        }
        catch (const aoctomap::Error &e)
        {
            PyErr_SetString(error, e.what());
        }
    });
    aoctomap::python::bindTree(m);
    aoctomap::python::bindGrids(m);
    aoctomap::python::bindPlanning(m);
    aoctomap::python::bindIo(m);
    aoctomap::python::bindDownsampling(m);
    aoctomap::python::bindScenes(m);
    aoctomap::python::bindOnline(m);
    aoctomap::python::bindExperiment(m);
}
