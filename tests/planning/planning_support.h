#pragma once
// Shared by the planning tests: random obstacle clouds and the brute-force path check every
// reported path must pass (every point against every segment, no tree).

#include "aoctomap/point_cloud.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace aoctomap::test
{
    /// Random boxes of points (walls and blobs) in [0, extent]^D, z = 0 in 2D.
    template <int D>
    PointCloud obstacleCloud(unsigned seed, double extent, int boxes, double spacing)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, extent), size(0.3, extent / 5);
        PointCloud cloud;
        for (int b = 0; b < boxes; ++b)
        {
            Point3 lo(u(rng), u(rng), D == 3 ? u(rng) : 0.0), edge(size(rng), size(rng), D == 3 ? size(rng) : 0.0);
            for (double x = lo.x(); x <= std::min(extent, lo.x() + edge.x()); x += spacing)
                for (double y = lo.y(); y <= std::min(extent, lo.y() + edge.y()); y += spacing)
                    for (double z = lo.z(); z <= (D == 3 ? std::min(extent, lo.z() + edge.z()) : lo.z()); z += spacing)
                        cloud.points.emplace_back(x, y, z);
        }
        return cloud;
    }

    /// Distance from p to the segment a-b, by projection (written apart from the library's).
    template <typename V>
    double bruteSegmentDistance(const V &p, const V &a, const V &b)
    {
        const V ab = b - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 == 0 ? 0 : std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
        return (a + t * ab - p).norm();
    }

    /// Empty when the path keeps more than r from every point and stays in the region; else why not.
    template <int D>
    std::string brutePathProblem(const PointCloud &cloud, const std::vector<Eigen::Matrix<double, D, 1>> &path, double r,
                                 const Eigen::AlignedBox<double, D> &region)
    {
        if (path.empty())
            return "empty path";
        for (const auto &v : path)
            if (!region.contains(v))
                return "vertex outside the region";
        for (const Point3 &p3 : cloud.points)
        {
            const Eigen::Matrix<double, D, 1> p = p3.head<D>();
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
                if (bruteSegmentDistance(p, path[i], path[i + 1]) <= r)
                    return "segment " + std::to_string(i) + " passes within r of a point";
        }
        return {};
    }
}  // namespace aoctomap::test
