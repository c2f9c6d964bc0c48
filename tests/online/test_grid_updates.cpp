// Grids kept current under scan updates (PartitionedGrid::update, GridPlanner::updateMap) against
// the reference: a grid made afresh over the map as it is after each frame. On room_scan1 seen by
// a moving 32-ring sensor and on a Perlin map seen by a planar one, each map holding a cluster of
// ghost points the scans clear.

#include "aoctomap/grid/partitioned_grid.h"
#include "aoctomap/online/scan_update.h"
#include "aoctomap/planning/grid_planner.h"

#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/range_sensor.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <random>

using namespace aoctomap;

namespace
{
    /// A scene: the world the sensor sees, the map to update (the world's points and a ghost
    /// cluster in the open), the sensor and its path.
    template <int D>
    struct Scene
    {
        AdaptiveTree<D> world, map;
        RangeSensor<D> sensor;
        std::vector<Point3> origins;
        Eigen::AlignedBox<double, D> region;
    };

    PointCloud withGhosts(PointCloud cloud, const Point3 &centre, double halfWidth, int dims, int count)
    {
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(-halfWidth, halfWidth);
        for (int i = 0; i < count; ++i)
            cloud.points.push_back(centre + Point3(u(rng), u(rng), dims == 3 ? u(rng) : 0.0));
        return cloud;
    }

    Scene<3> roomScene()
    {
        const PointCloud room = readPointCloud(test::dataPath("pointclouds/room_scan1.pcd"));
        const Box3 b = room.bounds();
        const Point3 centre = (b.min + b.max) / 2;
        AdaptiveTree<3> world(room, TreeResolution::leafSize(0.1));
        AdaptiveTree<3> map(withGhosts(room, centre + Point3(1.5, 0.4, -0.3), 0.4, 3, 1500), TreeResolution::leafSize(0.1),
                            world.domain());
        std::vector<Point3> origins;
        for (int f = 0; f < 5; ++f)
            origins.push_back(centre + Point3(-2 + 0.5 * f, 0.1 * f, 0));
        const Eigen::AlignedBox3d region(b.min, b.max);
        return {std::move(world), std::move(map), RangeSensor<3>(ringBeams(hdl32Elevations(), 512), {30, 0.05, 0.01, 1}), origins,
                region};
    }

    Scene<2> perlinScene()
    {
        const PerlinMap perlin(PerlinMap::small(3));
        const PointCloud sites = perlin.samplePoints();
        const Box3 b = perlin.bounds();
        const Point3 start = perlin.start();
        AdaptiveTree<2> world(sites, TreeResolution::leafSize(0.25));
        AdaptiveTree<2> map(withGhosts(sites, start + Point3(3, 0, 0), 0.5, 2, 300), TreeResolution::leafSize(0.25),
                            world.domain());
        std::vector<Point3> origins;
        for (int f = 0; f < 8; ++f)
            origins.push_back(perlin.freeSpotNear(start.x() + 0.5 * f, start.y(), 0.3));
        const Eigen::AlignedBox2d region(b.min.head<2>(), b.max.head<2>());
        return {std::move(world), std::move(map), RangeSensor<2>(planarBeams(720, 270), {30, 0.05, 0.01, 1}), origins, region};
    }

    /// Frame by frame: the scan goes into the map, each kept grid is told the changed cells, and
    /// must equal a grid made afresh; a refined copy must equal the fresh grid refined alike.
    template <int D>
    void keptGridsEqualFreshOnes(Scene<D> scene)
    {
        struct Kept
        {
            PartitionedGridOptions options;
            PartitionedGrid<D> grid;
        };
        std::vector<Kept> kept;
        for (const GridMapping mapping : {GridMapping::Fixed, GridMapping::Adaptive})
            for (const double inflation : {0.0, 0.35})
                for (const int below : {0, 1})
                {
                    PartitionedGridOptions options;
                    options.mapping = mapping;
                    options.inflation = inflation;
                    options.depth = scene.map.depth() - below;
                    kept.push_back({options, PartitionedGrid<D>(scene.map, scene.region, options)});
                }
        std::size_t cleared = 0, changedCells = 0;
        for (std::size_t f = 0; f < scene.origins.size(); ++f)
        {
            const PointCloud scan =
                scene.sensor.scan(scene.world, scene.origins[f], Eigen::Quaterniond::Identity(), static_cast<std::uint64_t>(f));
            const ScanUpdateResult result = updateWithScan(scene.map, scan, scene.origins[f]);
            cleared += result.cleared;
            changedCells += result.changedCells.size();
            for (Kept &k : kept)
            {
                k.grid.update(scene.map, Span<const Box3>(result.changedCells));
                const PartitionedGrid<D> fresh(scene.map, scene.region, k.options);
                const std::string what = std::string(gridMappingName(k.options.mapping)) + " inflation " +
                                         std::to_string(*k.options.inflation) + " depth " + std::to_string(k.options.depth) +
                                         " frame " + std::to_string(f);
                ASSERT_EQ(k.grid.grid().occupiedCount(), fresh.grid().occupiedCount()) << what;
                ASSERT_TRUE(k.grid.grid() == fresh.grid()) << what;
                if (f + 1 == scene.origins.size())
                {
                    // The units are listed again for a refinement of a copy.
                    std::vector<typename AdaptiveTree<D>::NodeIndex> leaves;
                    scene.map.forEachLeaf([&](auto leaf) { leaves.push_back(leaf); });
                    PartitionedGrid<D> refinedKept = k.grid, refinedFresh = fresh;
                    EXPECT_EQ(refinedKept.refine(leaves, scene.map.depth() + 1),
                              refinedFresh.refine(leaves, scene.map.depth() + 1))
                        << what;
                    EXPECT_TRUE(refinedKept.grid() == refinedFresh.grid()) << what;
                    EXPECT_THROW(refinedKept.update(scene.map, {}), InvalidArgument) << what;
                }
            }
        }
        EXPECT_GT(cleared, 100u) << "the scans clear the ghosts";
        EXPECT_GT(changedCells, 100u);
    }
}  // namespace

TEST(GridUpdates, KeptGridsEqualFreshOnesOnTheRoom)
{
    keptGridsEqualFreshOnes(roomScene());
}

TEST(GridUpdates, KeptGridsEqualFreshOnesOnAPerlinMap)
{
    keptGridsEqualFreshOnes(perlinScene());
}

TEST(GridUpdates, AnUpdatedPlannerPlansAsANewOne)
{
    // A planner told of each frame's changes finds the path a planner made afresh finds, through
    // the space the ghosts held (the polish grid rebuilt after the change).
    Scene<2> scene = perlinScene();
    GridPlannerOptions options;
    options.radius = 0.2;
    options.grid.depth = scene.map.depth();
    GridPlanner<2> kept(scene.map, scene.region, options);
    const Eigen::Vector2d start = scene.origins.front().head<2>(), goal = scene.origins.back().head<2>() + Eigen::Vector2d(4, 0);
    for (std::size_t f = 0; f < scene.origins.size(); ++f)
    {
        const PointCloud scan =
            scene.sensor.scan(scene.world, scene.origins[f], Eigen::Quaterniond::Identity(), static_cast<std::uint64_t>(f));
        const ScanUpdateResult result = updateWithScan(scene.map, scan, scene.origins[f]);
        kept.updateMap(Span<const Box3>(result.changedCells));
        GridPlanner<2> fresh(scene.map, scene.region, options);
        const PlanResult<2> a = kept.plan(start, goal), b = fresh.plan(start, goal);
        ASSERT_EQ(a.status, b.status) << "frame " << f;
        ASSERT_EQ(a.path.size(), b.path.size()) << "frame " << f;
        for (std::size_t i = 0; i < a.path.size(); ++i)
            EXPECT_EQ(a.path[i], b.path[i]) << "frame " << f << " waypoint " << i;
        EXPECT_TRUE(kept.baseGrid().grid() == fresh.baseGrid().grid()) << "frame " << f;
    }
}
