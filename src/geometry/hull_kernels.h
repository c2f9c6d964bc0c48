#pragma once
// The hull algorithms behind geometry/convex_hull.h, on CGAL points and with caller-owned
// buffers, so that a loop over many small sets (the downsampling's leaf groups) allocates nothing
// per set once the buffers have grown. Internal to aoctomap::cgal (it includes CGAL).

#include "extremal_hull_interior.h"
#include "oriented_plane.h"

#include <array>
#include <cstddef>
#include <vector>

namespace aoctomap::geometry_detail
{
    using Triangle = std::array<std::size_t, 3>;

    /// Buffers reused from call to call; one per thread.
    struct HullScratch
    {
        std::vector<std::size_t> order, chain, projectedOrder;
        std::vector<Kernel::Point_2> projected;
        std::vector<std::size_t> extremal, visibleFaces;
        std::vector<char> visible;
        std::vector<Triangle> faces, surface;
        std::vector<OrientedPlane<3>> facePlanes;                // of faces, position by position
        std::vector<std::array<std::size_t, 3>> faceNeighbours;  // across each edge
        std::vector<std::size_t> faceHead, faceFarthest, next;   // quickhull's outside lists
        std::vector<std::size_t> tested, vertexFace;
        std::vector<double> faceHeight;
        std::vector<std::size_t> incidentStart, incident;
    };

    /// Positions in pts of the extreme points of their convex hull, ascending; of identical points
    /// only the first counts. Collinear and (3D) coplanar sets give the ends and the polygon
    /// corners. Exact. pts must be finite.
    void extremePositions(const std::vector<Kernel::Point_2> &pts, HullScratch &scratch, std::vector<std::size_t> &out);
    void extremePositions(const std::vector<Kernel::Point_3> &pts, HullScratch &scratch, std::vector<std::size_t> &out);

    /// The extreme points as extremePositions() gives them, and, when they span 3D, the hull
    /// surface over them: triangles of ranks into `extreme` (as a mesh over those vertices wants
    /// them), counter-clockwise seen from outside, every vertex used. Points that do not span 3D
    /// give no triangles, except that with fanFlat a coplanar set (not collinear) gives its hull
    /// polygon as a fan of triangles.
    void hullSurface(const std::vector<Kernel::Point_3> &pts, HullScratch &scratch, std::vector<std::size_t> &extreme,
                     std::vector<std::array<int, 3>> &triangles, bool fanFlat = false);
}  // namespace aoctomap::geometry_detail
