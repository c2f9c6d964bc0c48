// libFuzzer target for the tree and the planner on fuzzed points. Layout: byte 0 picks the
// dimension (bit 0) and the depth (bits 1-4), byte 1 the robot radius (/ 64 m), then 6 bytes per
// point (three int16, / 256 m), at most 400 points. Every query is compared with brute force,
// and a path the planner reports (with and without the one-waypoint detour) must pass the
// brute-force check.

#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/tree/adaptive_tree.h"

#include "fuzz_support.h"
#include "planning/planning_support.h"

#include <cstdint>
#include <cstring>
#include <limits>

namespace
{
    using namespace aoctomap;

    template <int D>
    void run(const PointCloud &cloud, int depth, double r)
    {
        using Tree = AdaptiveTree<D>;
        using Vector = typename Tree::Vector;
        std::optional<Tree> built;
        fuzz::expectingErrors([&] { built.emplace(cloud, TreeResolution::depth(depth)); });
        if (!built)
            return;
        const Tree &tree = *built;
        fuzz::require(tree.pointCount() == cloud.size(), "the tree lost or gained points");

        // Every input index in exactly one leaf, every point inside its leaf's boxes.
        std::vector<int> seen(cloud.size(), 0);
        tree.forEachLeaf([&](typename Tree::NodeIndex leaf) {
            const auto points = tree.leafPoints(leaf);
            const auto indices = tree.leafInputIndices(leaf);
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                fuzz::require(indices[i] < cloud.size(), "a leaf names a point the cloud does not have");
                ++seen[indices[i]];
                fuzz::require(points[i] == Vector(cloud.points[indices[i]].template head<D>()), "a leaf holds a moved point");
                fuzz::require(tree.node(leaf).nodeBoundary.contains(points[i]), "a point outside its NodeBoundary");
                fuzz::require(tree.splitBoundary(leaf).contains(points[i]), "a point outside its SplitBoundary");
            }
        });
        for (int count : seen)
            fuzz::require(count == 1, "a point is in no leaf or in two");

        // Queries at and between the points, against brute force.
        const auto bruteNearest = [&](const Vector &p) {
            double best = std::numeric_limits<double>::infinity();
            for (const Point3 &q : cloud.points)
                best = std::min(best, (Vector(q.template head<D>()) - p).norm());
            return best;
        };
        for (std::size_t i = 0; i + 1 < cloud.size() && i < 24; ++i)
        {
            const Vector a = cloud.points[i].template head<D>(), b = cloud.points[i + 1].template head<D>();
            const Vector mid = 0.5 * (a + b) + Vector::Constant(0.37);
            fuzz::require(tree.nearest(mid).distance == bruteNearest(mid), "nearest point differs from brute force");
            double segment = std::numeric_limits<double>::infinity();
            for (const Point3 &q : cloud.points)
                segment = std::min(
                    segment, test::bruteSegmentDistance(Vector(q.template head<D>()), mid, Vector(b + Vector::Constant(0.5))));
            const bool near = tree.anyPointNearSegment(mid, Vector(b + Vector::Constant(0.5)), r);
            // Rounding may differ in the last bits between two correct distance formulas.
            if (segment < r - 1e-9)
                fuzz::require(near, "a point within r of the segment was missed");
            if (segment > r + 1e-9)
                fuzz::require(!near, "a segment clear by more than r was reported blocked");
        }

        // One plan across the domain; a reported path must pass the brute-force check.
        // Small grids (3D: at most 32^3 cells at the finest level), so an input runs in milliseconds.
        GridPlannerOptions options;
        options.grid.depth = std::min(depth, D == 2 ? 6 : 3);
        options.radius = r;
        options.maxRefinements = 2;
        options.timeLimit = 0.2;
        // Twice: the grid search alone, and with the one-waypoint detour first (JpsPlanner's default).
        for (const double detour : {0.0, kDefaultDetourTolerance})
            fuzz::expectingErrors([&] {
                options.detourTolerance = detour;
                GridPlanner<D> planner(tree, tree.domain(), options);
                const Vector lo = tree.domain().min(), hi = tree.domain().max();
                const Vector start = lo + 0.01 * (hi - lo), goal = lo + 0.99 * (hi - lo);
                const PlanResult<D> result = planner.plan(start, goal);
                if (!result.found())
                    return;
                fuzz::require(test::brutePathProblem<D>(cloud, result.path, r, tree.domain()).empty(),
                              "a reported path fails the brute-force check");
                if (result.detour)
                    fuzz::require(result.path.size() == 3 && result.length <= (1 + detour) * (goal - start).norm() * (1 + 1e-12),
                                  "a detour has more than one waypoint or exceeds its tolerance");
            });
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 2)
        return 0;
    const bool threeD = (data[0] & 1) != 0;
    const int depth = (data[0] >> 1) & 15;
    const double r = data[1] / 64.0;
    PointCloud cloud;
    for (std::size_t at = 2; at + 6 <= size && cloud.size() < 400; at += 6)
    {
        std::int16_t v[3];
        std::memcpy(v, data + at, sizeof v);
        cloud.points.emplace_back(v[0] / 256.0, v[1] / 256.0, threeD ? v[2] / 256.0 : 0.0);
    }
    if (threeD)
        run<3>(cloud, depth, r);
    else
        run<2>(cloud, depth, r);
    return 0;
}
