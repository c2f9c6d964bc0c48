#include "arrays.h"

namespace aoctomap::python
{
    namespace
    {
        template <typename T>
        PointRows<T> rowsOf(const py::array &array)
        {
            const auto item = static_cast<py::ssize_t>(sizeof(T));
            PointRows<T> rows;
            rows.data = static_cast<const T *>(array.data());
            rows.count = static_cast<std::size_t>(array.shape(0));
            rows.columns = static_cast<int>(array.shape(1));
            rows.rowStride = array.strides(0) / item;
            rows.columnStride = array.strides(1) / item;
            return rows;
        }
    }  // namespace

    PointArray pointArray(const py::handle &object, const char *name)
    {
        if (!py::isinstance<py::array>(object))
            throw py::type_error(std::string(name) + " must be a numpy array of shape (N, 2) or (N, 3), not " +
                                 std::string(py::str(py::type::of(object).attr("__name__"))));
        PointArray result;
        result.array = py::reinterpret_borrow<py::array>(object);
        const py::array &a = result.array;
        const std::string shape = a.ndim() == 2 ? "(" + std::to_string(a.shape(0)) + ", " + std::to_string(a.shape(1)) + ")"
                                                : std::to_string(a.ndim()) + " dimensions";
        if (a.ndim() != 2 || (a.shape(1) != 2 && a.shape(1) != 3))
            throw py::value_error(std::string(name) + " must have shape (N, 2) or (N, 3), got " + shape);
        const py::dtype dtype = a.dtype();
        if (dtype.equal(py::dtype::of<double>()))
            result.doubles = rowsOf<double>(a);
        else if (dtype.equal(py::dtype::of<float>()))
        {
            result.floats = rowsOf<float>(a);
            result.isFloat = true;
        }
        else
            throw py::type_error(std::string(name) + " must be float64 or float32, not " +
                                 dtype.attr("name").cast<std::string>() + " (convert with .astype(numpy.float64))");
        const auto item = static_cast<py::ssize_t>(result.isFloat ? sizeof(float) : sizeof(double));
        if (a.strides(0) % item != 0 || a.strides(1) % item != 0)
            throw py::value_error(std::string(name) +
                                  " has strides that are not whole elements; pass a copy (numpy.ascontiguousarray)");
        return result;
    }

    PointCloud cloudOf(const py::handle &object, const char *name)
    {
        const PointArray points = pointArray(object, name);
        PointCloud cloud;
        cloud.points.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
            cloud.points[i] = points.isFloat ? points.floats[i] : points.doubles[i];
        return cloud;
    }
}  // namespace aoctomap::python
