#pragma once
// Conversions between numpy arrays and the library's types, shared by the binding files.
//
// - Point arrays are read in place (PointRows over the array's own buffer and strides): a tree
//   from a 1.2M-point array makes no copy of it.
// - Results the library returns in std::vector are moved into the numpy array's owner, not copied.

#include "aoctomap/point_cloud.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace aoctomap::python
{
    namespace py = pybind11;

    /// An (N, 2|3) float64 or float32 array, read in place. The variant that holds the view of the
    /// array's dtype; the other is empty. TypeError for any other array.
    struct PointArray
    {
        py::array array;  // keeps the buffer alive while the view is used
        PointRows<double> doubles;
        PointRows<float> floats;
        bool isFloat = false;
        std::size_t size() const { return isFloat ? floats.count : doubles.count; }
    };
    PointArray pointArray(const py::handle &object, const char *name);

    /// The points of an array as a PointCloud (a copy, for the calls that take one).
    PointCloud cloudOf(const py::handle &object, const char *name);

    /// A point of D coordinates from any sequence of numbers; ValueError naming the argument.
    template <int D>
    Eigen::Matrix<double, D, 1> vectorOf(const py::handle &object, const char *name)
    {
        const auto values = py::array_t<double, py::array::forcecast>::ensure(object);
        if (!values || values.ndim() != 1 || values.shape(0) != D)
            throw py::value_error(std::string(name) + " must be " + std::to_string(D) + " numbers (a " + std::to_string(D) +
                                  "D point)");
        Eigen::Matrix<double, D, 1> v;
        for (int axis = 0; axis < D; ++axis)
            v[axis] = values.at(axis);
        return v;
    }

    /// The dimension of a tree, grid or planner (anything with a fixed-size Vector type), for the
    /// generic lambdas that visit the 2D or the 3D one.
    template <typename T>
    constexpr int dimOf = std::decay_t<T>::Vector::RowsAtCompileTime;

    /// A box from Python's (low, high) pair of points; ValueError naming `what`'s corner.
    template <int D>
    Eigen::AlignedBox<double, D> boxOf(const std::pair<py::object, py::object> &corners, const std::string &what)
    {
        return {vectorOf<D>(corners.first, (what + " low corner").c_str()),
                vectorOf<D>(corners.second, (what + " high corner").c_str())};
    }

    /// A 1D float64 array copied from a fixed-size vector (a point, a corner).
    template <typename Vector>
    py::array_t<double> vectorArray(const Vector &v)
    {
        return py::array_t<double>(v.size(), v.data());
    }

    /// (low, high) of a box as two arrays.
    template <int D>
    py::tuple boxTuple(const Eigen::AlignedBox<double, D> &box)
    {
        return py::make_tuple(vectorArray(box.min()), vectorArray(box.max()));
    }

    /// A 1D array that owns the vector's buffer (moved, not copied).
    template <typename T>
    py::array_t<T> arrayOwning(std::vector<T> &&values)
    {
        auto *owner = new std::vector<T>(std::move(values));
        py::capsule free(owner, [](void *p) { delete static_cast<std::vector<T> *>(p); });
        return py::array_t<T>({static_cast<py::ssize_t>(owner->size())}, {static_cast<py::ssize_t>(sizeof(T))}, owner->data(),
                              free);
    }

    /// An (N, columns) float64 array that owns a vector of fixed-size Eigen vectors (moved).
    template <typename Vector>
    py::array_t<double> rowsOwning(std::vector<Vector> &&values, int columns = Vector::RowsAtCompileTime)
    {
        static_assert(sizeof(Vector) == sizeof(double) * Vector::RowsAtCompileTime, "packed rows");
        auto *owner = new std::vector<Vector>(std::move(values));
        py::capsule free(owner, [](void *p) { delete static_cast<std::vector<Vector> *>(p); });
        return py::array_t<double>({static_cast<py::ssize_t>(owner->size()), static_cast<py::ssize_t>(columns)},
                                   {static_cast<py::ssize_t>(sizeof(Vector)), static_cast<py::ssize_t>(sizeof(double))},
                                   reinterpret_cast<const double *>(owner->data()), free);
    }

    /// A (K, D) float64 array copied from a range of D-vectors.
    template <typename Range>
    py::array_t<double> rowsCopied(const Range &range, int columns)
    {
        py::array_t<double> out({static_cast<py::ssize_t>(std::size(range)), static_cast<py::ssize_t>(columns)});
        auto view = out.template mutable_unchecked<2>();
        py::ssize_t i = 0;
        for (const auto &v : range)
        {
            for (int axis = 0; axis < columns; ++axis)
                view(i, axis) = v[axis];
            ++i;
        }
        return out;
    }
}  // namespace aoctomap::python
