#pragma once
// The point cloud every part of the library consumes. A 2D cloud is a 3D cloud whose z is ignored.

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <vector>

namespace aoctomap
{
    using Point3 = Eigen::Vector3d;

    /// Axis-aligned box; empty() while no point was added.
    struct Box3
    {
        Point3 min{Point3::Constant(std::numeric_limits<double>::infinity())};
        Point3 max{Point3::Constant(-std::numeric_limits<double>::infinity())};

        bool empty() const { return (min.array() > max.array()).any(); }
        void extend(const Point3 &p)
        {
            min = min.cwiseMin(p);
            max = max.cwiseMax(p);
        }
    };

    /// Points in metres. Coordinates are always finite: readers reject NaN/inf (or skip the NaN
    /// padding of organized PCD clouds, as PCL does).
    struct PointCloud
    {
        std::vector<Point3> points;

        std::size_t size() const { return points.size(); }
        bool empty() const { return points.empty(); }
        Box3 bounds() const;
    };

    /// Points stored as rows of numbers somewhere else, read in place (a numpy array, a ROS
    /// message's buffer): point i's coordinate c is data[i * rowStride + c * columnStride], for the
    /// first `columns` (2 or 3) coordinates; a missing z reads as 0. Strides are in elements of T
    /// and may be of any sign. The view owns nothing: the buffer must outlive its use.
    template <typename T>
    struct PointRows
    {
        const T *data = nullptr;
        std::size_t count = 0;
        int columns = 3;
        std::ptrdiff_t rowStride = 3, columnStride = 1;

        std::size_t size() const { return count; }
        const T *row(std::size_t i) const { return data + static_cast<std::ptrdiff_t>(i) * rowStride; }
        Point3 operator[](std::size_t i) const
        {
            const T *r = row(i);
            return {static_cast<double>(r[0]), static_cast<double>(r[columnStride]),
                    columns > 2 ? static_cast<double>(r[2 * columnStride]) : 0.0};
        }
    };
}  // namespace aoctomap
