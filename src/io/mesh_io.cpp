// ASCII PLY and OFF mesh writers.

#include "aoctomap/io/mesh_io.h"

#include "aoctomap/error.h"
#include "text_scanner.h"

#include <algorithm>
#include <cctype>

namespace aoctomap
{
    std::string formatMesh(const TriangleMesh &mesh, const std::string &format)
    {
        const int n = static_cast<int>(mesh.vertices.size());
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int v : mesh.triangles[t])
                if (v < 0 || v >= n)
                    throw Error("mesh triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) + " of " +
                                std::to_string(n));
        std::string out;
        if (format == "ply")
            out = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(n) +
                  "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                  std::to_string(mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
        else if (format == "off")
            out = "OFF\n" + std::to_string(n) + " " + std::to_string(mesh.triangles.size()) + " 0\n";
        else
            throw Error("mesh format '" + format + "': expected ply or off");
        for (const Eigen::Vector3d &v : mesh.vertices)
        {
            for (int axis = 0; axis < 3; ++axis)
            {
                io_detail::appendNumber(out, v[axis]);
                out += axis < 2 ? ' ' : '\n';
            }
        }
        for (const auto &t : mesh.triangles)
            out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
        return out;
    }

    void writeMesh(const std::string &path, const TriangleMesh &mesh)
    {
        const std::size_t dot = path.rfind('.');
        std::string extension = dot == std::string::npos ? "" : path.substr(dot + 1);
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (extension != "ply" && extension != "off")
            throw Error(path + ": a mesh is written as .ply or .off, not '." + extension + "'");
        io_detail::writeFile(path, formatMesh(mesh, extension));
    }
}  // namespace aoctomap
