// Orthographic z-buffered rasterisation of a triangle mesh.

#include "aoctomap/render/mesh_view.h"

#include "aoctomap/error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace aoctomap
{
    Image renderMeshView(const TriangleMesh &mesh, const MeshViewOptions &options)
    {
        if (mesh.vertices.empty() || mesh.triangles.empty())
            throw InvalidArgument("renderMeshView: the mesh is empty");
        const int n = static_cast<int>(mesh.vertices.size());
        for (const auto &t : mesh.triangles)
            for (int v : t)
                if (v < 0 || v >= n)
                    throw InvalidArgument("renderMeshView: a triangle refers to vertex " + std::to_string(v) + " of " +
                                          std::to_string(n));

        // Camera frame: toViewer points from the scene to the viewer, right and up span the image.
        const double az = options.azimuthDegrees * std::numbers::pi / 180;
        const double el = options.elevationDegrees * std::numbers::pi / 180;
        const Eigen::Vector3d toViewer(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(toViewer).normalized();
        const Eigen::Vector3d up = toViewer.cross(right);
        // A light over the viewer's shoulder.
        const Eigen::Vector3d light = (toViewer + 0.6 * up + 0.3 * right).normalized();

        Eigen::AlignedBox2d extent;
        double zMin = std::numeric_limits<double>::infinity(), zMax = -zMin;
        for (const Eigen::Vector3d &v : mesh.vertices)
        {
            extent.extend(Eigen::Vector2d(v.dot(right), v.dot(up)));
            zMin = std::min(zMin, v.z());
            zMax = std::max(zMax, v.z());
        }
        const int margin = 10;
        const double span = std::max(extent.sizes().maxCoeff(), 1e-12);
        const double scale = (options.maxSide - 2 * margin) / span;
        const int width = std::max(1, static_cast<int>(std::ceil(extent.sizes().x() * scale)) + 2 * margin);
        const int height = std::max(1, static_cast<int>(std::ceil(extent.sizes().y() * scale)) + 2 * margin);
        Image image(width, height);
        std::vector<double> depth(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                                  -std::numeric_limits<double>::infinity());

        const auto project = [&](const Eigen::Vector3d &v) {
            return Eigen::Vector3d(margin + (v.dot(right) - extent.min().x()) * scale,
                                   height - 1 - margin - (v.dot(up) - extent.min().y()) * scale, v.dot(toViewer));
        };
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a3 = mesh.vertices[t[0]], &b3 = mesh.vertices[t[1]], &c3 = mesh.vertices[t[2]];
            const Eigen::Vector3d normal = (b3 - a3).cross(c3 - a3);
            if (normal.squaredNorm() == 0)
                continue;
            const double shade = 0.3 + 0.7 * std::abs(normal.normalized().dot(light));
            const double meanZ = (a3.z() + b3.z() + c3.z()) / 3;
            const Rgb tint = heatColour(zMax > zMin ? (meanZ - zMin) / (zMax - zMin) : 0.5);
            const Rgb colour{static_cast<std::uint8_t>(tint.r * shade), static_cast<std::uint8_t>(tint.g * shade),
                             static_cast<std::uint8_t>(tint.b * shade)};

            const Eigen::Vector3d a = project(a3), b = project(b3), c = project(c3);
            const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
            if (area == 0)
                continue;
            const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
            const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
            const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
            const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                {
                    // Barycentric weights of the pixel centre; inside when all have the sign of area.
                    const double px = x + 0.5, py = y + 0.5;
                    const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
                    const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
                    const double wc = 1 - wa - wb;
                    if (wa < 0 || wb < 0 || wc < 0)
                        continue;
                    const double z = wa * a.z() + wb * b.z() + wc * c.z();
                    double &stored =
                        depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
                    if (z <= stored)
                        continue;
                    stored = z;
                    image.set(x, y, colour);
                }
        }
        return image;
    }
}  // namespace aoctomap
