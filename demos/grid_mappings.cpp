// Fixed against adaptive mapping on a Perlin map: the same tree, the same cell edge; the fixed grid
// blocks every cell holding a point, the adaptive grid (staggered half a cell, see
// adaptive_mapping.h) only the corners the points reach. Writes one PNG with both side by side.
// Usage: grid_mappings [--seed S] [--leaf METRES] [--out PNG]

#include <aoctomap/grid/adaptive_mapping.h>
#include <aoctomap/grid/grid_mapping.h>
#include <aoctomap/render/image.h>
#include <aoctomap/scenes/perlin_map.h>
#include <aoctomap/tree/adaptive_tree.h>

#include "cli.h"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

using namespace aoctomap;
namespace po = boost::program_options;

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

    int run(const std::vector<std::string> &args)
    {
        po::options_description flags("options");
        flags.add_options()("seed", po::value<std::uint64_t>()->default_value(1), "the Perlin map's seed (its small variant)")(
            "leaf", po::value<double>()->default_value(3.0),
            "cell edge in metres, > 0")("out", po::value<std::string>()->default_value("grid_mappings.png"), "the PNG to write");
        po::variables_map values;
        if (!cli::parseOptions("grid_mappings", "[--seed S] [--leaf METRES] [--out PNG]", args, flags, values))
            return 0;
        const std::uint64_t seed = values["seed"].as<std::uint64_t>();
        const double leaf = values["leaf"].as<double>();
        if (!(leaf > 0) || !std::isfinite(leaf))
            throw cli::UsageError("--leaf " + cli::shortestNumber(leaf) + ": expected a cell edge > 0 in metres");
        const std::string out = values["out"].as<std::string>();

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
}  // namespace

int main(int argc, char **argv)
{
    return cli::runProgram("grid_mappings", argc, argv, run);
}
