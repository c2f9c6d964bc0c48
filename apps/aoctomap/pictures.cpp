#include "pictures.h"

namespace aoctomap::cli
{
    Image drawPerlinMap(const PerlinMap &map, const PointCloud &cloud, const WorldView &view)
    {
        Image image(view.width(), view.height());
        const Box3 b = map.bounds();
        for (int py = 0; py < image.height(); ++py)
            for (int px = 0; px < image.width(); ++px)
            {
                const double wx = view.worldX(px + 0.5), wy = view.worldY(py + 0.5);
                if (wx < b.min.x() || wy < b.min.y() || wx > b.max.x() || wy > b.max.y())
                    image.set(px, py, {250, 250, 250});
                else if (map.isObstacle(wx, wy))
                    image.set(px, py, {214, 218, 224});
            }
        for (const Point3 &p : cloud.points)
            image.blend(static_cast<int>(view.px(p.x())), static_cast<int>(view.py(p.y())), {40, 48, 60}, 0.35);
        const Point3 start = map.start(), goal = map.goal();
        drawEndpoints(image, view, start.x(), start.y(), goal.x(), goal.y());
        return image;
    }

    void shadeGrid(Image &image, const WorldView &view, const OccupancyGrid<2> &grid, Rgb colour, double alpha)
    {
        for (int y = 0; y < grid.dims()[1]; ++y)
            for (int x = 0; x < grid.dims()[0]; ++x)
            {
                if (!grid.occupied({x, y}))
                    continue;
                const auto lo = grid.cellMin({x, y});
                const double s = grid.cellSize();
                const int x0 = static_cast<int>(view.px(lo.x())), x1 = static_cast<int>(view.px(lo.x() + s)) - 1;
                const int y0 = static_cast<int>(view.py(lo.y() + s)) + 1, y1 = static_cast<int>(view.py(lo.y()));
                for (int py = std::max(0, y0); py <= std::min(image.height() - 1, y1); ++py)
                    for (int px = std::max(0, x0); px <= std::min(image.width() - 1, x1); ++px)
                        image.blend(px, py, colour, alpha);
            }
    }

    void drawEndpoints(Image &image, const WorldView &view, double startX, double startY, double goalX, double goalY)
    {
        image.fillCircle(view.px(startX), view.py(startY), 7, {30, 160, 60});
        image.fillCircle(view.px(goalX), view.py(goalY), 7, {210, 40, 40});
    }

    Image planPicture3d(const PointCloud &cloud, const Box3 &region, const std::vector<Eigen::Vector3d> &gridPath,
                        const std::vector<Eigen::Vector3d> &path, const Point3 &start, const Point3 &goal)
    {
        // Each view drawn as a top view of the scene with its axes swapped: (x, y, z), then (x, z, y).
        const auto view = [&](bool side) {
            const auto swap = [side](const Point3 &p) {
                return side ? Point3(p.x(), p.z(), p.y()) : p;
            };
            PointCloud turned;
            turned.points.reserve(cloud.size());
            for (const Point3 &p : cloud.points)
                turned.points.push_back(swap(p));
            Box3 box;
            box.extend(swap(region.min));
            box.extend(swap(region.max));
            const WorldView world(box, kPictureSide);
            Image image = renderCloudTopView(turned, world);
            for (const auto *polyline : {&gridPath, &path})
            {
                std::vector<Eigen::Vector3d> drawn;
                for (const Eigen::Vector3d &v : *polyline)
                    drawn.push_back(swap(v));
                drawPath<3>(image, world, drawn, polyline == &path ? Rgb{30, 90, 220} : Rgb{240, 150, 30},
                            polyline == &path ? 3.0 : 2.0);
            }
            const Point3 a = swap(start), b = swap(goal);
            drawEndpoints(image, world, a.x(), a.y(), b.x(), b.y());
            return image;
        };
        const Image top = view(false), side = view(true);
        Image both(std::max(top.width(), side.width()), top.height() + side.height());
        both.paste(top, 0, 0);
        both.paste(side, 0, top.height());
        both.drawLine(0, top.height(), both.width(), top.height(), {160, 160, 160});
        return both;
    }
}  // namespace aoctomap::cli
