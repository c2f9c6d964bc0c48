#include "aoctomap/point_cloud.h"

namespace aoctomap
{
    Box3 PointCloud::bounds() const
    {
        Box3 box;
        for (const Point3 &p : points)
            box.extend(p);
        return box;
    }
}  // namespace aoctomap
