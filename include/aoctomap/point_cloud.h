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
}  // namespace aoctomap
