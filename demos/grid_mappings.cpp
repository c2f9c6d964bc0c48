// Fixed against adaptive mapping on a Perlin map: the same tree, the same cell edge; the fixed grid
// blocks every cell holding a point, the adaptive grid (staggered half a cell, see
// adaptive_mapping.h) only the corners the points reach. Writes one PNG with both side by side.
// Usage: grid_mappings [--seed S] [--leaf METRES] [--out PNG]

#include <aoctomap/grid/adaptive_mapping.h>
#include <aoctomap/grid/grid_mapping.h>
#include <aoctomap/render/image.h>
#include <aoctomap/scenes/perlin_map.h>
#include <aoctomap/tree/adaptive_tree.h>

#include <cstdlib>
#include <iostream>
#include <string>

using namespace aoctomap;

namespace
{
    /// Occupied cells shaded over the points, on the part of `image` that `view` maps to.
    void drawGrid(Image &image, const WorldView &view, int offsetX, const OccupancyGrid<2> &grid, const PointCloud &cloud,
                  Rgb colour)
    {
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const auto cell = grid.cellAt(i);
            if (!grid.occupied(cell))
                continue;
            const Eigen::Vector2d lo = grid.cellMin(cell), hi = lo + Eigen::Vector2d::Constant(grid.cellSize());
            const int x0 = offsetX + static_cast<int>(view.px(lo.x())), x1 = offsetX + static_cast<int>(view.px(hi.x())) - 1;
            const int y0 = static_cast<int>(view.py(hi.y())) + 1, y1 = static_cast<int>(view.py(lo.y()));
            for (int y = y0; y <= y1; ++y)
                for (int x = std::max(x0, offsetX); x <= std::min(x1, offsetX + view.width() - 1); ++x)
                    image.blend(x, y, colour, 0.45);
            image.strokeRect(std::max(x0, offsetX), y0, std::min(x1, offsetX + view.width() - 1), y1, colour);
        }
        for (const Point3 &p : cloud.points)
            image.blend(offsetX + static_cast<int>(view.px(p.x())), static_cast<int>(view.py(p.y())), {30, 30, 30}, 0.5);
    }
}  // namespace

int main(int argc, char **argv)
{
    std::uint64_t seed = 1;
    double leaf = 3.0;
    std::string out = "grid_mappings.png";
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string flag = argv[i];
        if (flag == "--seed")
            seed = std::strtoull(argv[i + 1], nullptr, 10);
        else if (flag == "--leaf")
            leaf = std::atof(argv[i + 1]);
        else if (flag == "--out")
            out = argv[i + 1];
        else
        {
            std::cerr << "usage: grid_mappings [--seed S] [--leaf METRES] [--out PNG]\n";
            return 2;
        }
    }
    PerlinMapOptions options = PerlinMap::small(seed);
    const PerlinMap map(options);
    const PointCloud cloud = map.samplePoints();
    const Eigen::AlignedBox2d box(Eigen::Vector2d::Zero(), Eigen::Vector2d(options.width, options.height));
    const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(leaf), box);

    OccupancyGrid<2> fixed = emptyGridOver<2>(tree.domain(), tree.leafSize());
    mapFixed(tree, 0.0, fixed);
    OccupancyGrid<2> adaptive = adaptiveGridFor(tree, tree.depth());
    mapAdaptive(tree, AdaptiveMappingOptions{}, adaptive);

    const WorldView view(map.bounds(), 1000);
    Image image(2 * view.width() + 10, view.height());
    drawGrid(image, view, 0, fixed, cloud, {200, 60, 60});
    drawGrid(image, view, view.width() + 10, adaptive, cloud, {40, 90, 200});
    image.writePng(out);
    std::cout << "seed " << seed << ", cell " << tree.leafSize() << " m: fixed grid " << fixed.occupiedCount()
              << " occupied cells (left, red), adaptive " << adaptive.occupiedCount() << " (right, blue) -> " << out << "\n";
    return 0;
}
