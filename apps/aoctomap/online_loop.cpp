#include "online_loop.h"

#include "aoctomap/error.h"
#include "aoctomap/online/scan_update.h"
#include "aoctomap/planning/grid_planner.h"
#include "aoctomap/planning/path_check.h"
#include "aoctomap/scenes/moving_obstacles.h"
#include "aoctomap/scenes/perlin_map.h"
#include "aoctomap/scenes/range_sensor.h"
#include "aoctomap/scenes/shapes_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>

namespace aoctomap::cli
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
        constexpr double kLeaf = 0.1;             // map leaves: r / 2 for the 0.2 m robot
        constexpr double kPlanningMargin = 0.25;  // on top of r: an obstacle and the robot close up to 0.25 m per frame
        constexpr double kTightMargin = 0.02;     // the fallback's, where the margin finds no path
        constexpr int kRecentFrames = 5;          // map points this young may be a moving obstacle
        // A path that young points block, where the way round them is this much longer, is kept
        // while the robot waits up to kBlockedWaitFrames for them to move off, unless they come
        // within kBlockedWaitDistance of it.
        constexpr double kDetourFactor = 1.5, kDetourSlack = 5.0;
        constexpr int kBlockedWaitFrames = 30;
        constexpr double kBlockedWaitDistance = 1.0;
        // Changed cells the fallback planner may fall behind by before a new one is cheaper (its
        // grid counts about this many units on the shapes scenes).
        constexpr std::size_t kTightPendingCells = 100'000;

        struct Scene
        {
            PointCloud world;
            Box3 box;
            Point3 start, goal;
        };

        /// A quarter-scale Perlin map (50 x 40 m, the paper's point density, periods scaled).
        Scene perlinScene(std::uint64_t seed)
        {
            PerlinMapOptions options;
            options.seed = seed;
            options.width = 50;
            options.height = 40;
            options.points = 80'000;
            options.firstPeriod = 12;
            const PerlinMap map(options);
            return {map.samplePoints(), Box3{Point3(0, 0, 0), Point3(50, 40, 0)}, map.start(), map.goal()};
        }

        /// The shapes scene of the seed; start and goal 1.5 m up near two opposite edges, each the
        /// free spot (clearance over 1 m) nearest to its target on a 0.25 m lattice.
        Scene shapesScene(std::uint64_t seed)
        {
            ShapesSceneOptions options;
            options.seed = seed;
            Scene scene;
            scene.world = generateShapesScene(options);
            scene.box = Box3{Point3(0, 0, 0), Point3(options.width, options.depth, options.height)};
            const AdaptiveTree<3> tree(scene.world, TreeResolution::leafSize(kLeaf));
            const auto freeNear = [&](double x, double y) {
                for (int ring = 0; ring < 80; ++ring)
                    for (int i = -ring; i <= ring; ++i)
                        for (int j = -ring; j <= ring; ++j)
                        {
                            if (std::max(std::abs(i), std::abs(j)) != ring)
                                continue;
                            const Point3 p(x + 0.25 * i, y + 0.25 * j, 1.5);
                            if (p.x() > 1 && p.y() > 1 && p.x() < options.width - 1 && p.y() < options.depth - 1 &&
                                tree.nearest(p).distance > 1.0)
                                return p;
                        }
                throw Error("shapes scene " + std::to_string(seed) + ": no free spot near (" + std::to_string(x) + ", " +
                            std::to_string(y) + ")");
            };
            const std::uint64_t bits = std::mt19937_64(seed)();
            const double y0 = 5 + 30 * static_cast<double>(bits >> 11) * 0x1.0p-53;
            scene.start = freeNear(2, y0);
            scene.goal = freeNear(options.width - 2, options.depth - y0);
            return scene;
        }

        template <int D>
        class Loop
        {
        public:
            using Vector = Eigen::Matrix<double, D, 1>;
            using Box = Eigen::AlignedBox<double, D>;

            Loop(const OnlineConfig &config, const Scene &scene)
              : config_(config)
              , region_(Vector(scene.box.min.head<D>()), Vector(scene.box.max.head<D>()))
              , world_(scene.world, TreeResolution::leafSize(kLeaf))
              , map_(PointCloud{}, TreeResolution::leafSize(kLeaf), world_.domain())
              , sensor_(D == 2 ? planarBeams(720, 270) : ringBeams(hdl32Elevations(), 1024),
                        {D == 2 ? 30.0 : 50.0, 0.05, config.noise, config.seed})
              , robot_(scene.start.head<D>())
              , goal_(scene.goal.head<D>())
              , z_(scene.start.z())
            {
                MovingObstacleOptions options;
                options.count = config.obstacles;
                options.seed = config.seed;
                obstacles_ = randomObstacles(Box3{scene.box.min, Point3(scene.box.max.x(), scene.box.max.y(), 0)}, options);
                // The rays widen by half the beam spacing: 270 / 719 degrees in 2D, 41.34 / 31 in 3D.
                update_.rayAngle = 0.5 * (D == 2 ? 270.0 / 719 : 41.34 / 31) * kPi / 180;
                if (!config.sequence.empty())
                    replay_.emplace(config.sequence);
                if (!config.record.empty())
                    recorder_.emplace(config.record);
            }

            OnlineRun run(const std::function<void(int, const Image *)> &progress)
            {
                OnlineRun out;
                out.leafSize = kLeaf;
                out.staticPath = plan(world_, robot_, config_.radius + kTightMargin).found();
                const int frames = replay_ ? std::min<int>(config_.frames, static_cast<int>(replay_->size())) : config_.frames;
                for (int f = 0; f < frames && !out.reachedGoal; ++f)
                {
                    out.frames.push_back(step(f, out));
                    if (config_.panelEvery > 0 && f % config_.panelEvery == 0)
                    {
                        const Image picture = panel((f + 1) * config_.dt);
                        progress(f, &picture);
                    }
                    else
                        progress(f, nullptr);
                }
                return out;
            }

        private:
            using Clock = std::chrono::steady_clock;
            static double msSince(Clock::time_point start)
            {
                return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            }

            Point3 lift(const Vector &p) const
            {
                Point3 q(0, 0, z_);
                q.head<D>() = p;
                return q;
            }

            OnlineFrame step(int f, OnlineRun &out)
            {
                OnlineFrame row;
                row.frame = f;
                row.t = f * config_.dt;
                ScanPose pose;
                pose.frame = static_cast<std::uint64_t>(f);
                pose.t = row.t;
                pose.origin = lift(robot_);
                const Vector ahead = path_.size() > 1 ? Vector(path_[1] - robot_) : Vector(goal_ - robot_);
                // A robot that cannot plan from where it stands turns a quarter per frame: what
                // blocks it may lie in the sensor's blind sector behind it.
                spin_ = status_ == "invalid_start" ? spin_ + kPi / 2 : 0.0;
                pose.orientation =
                    Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(ahead[1], ahead[0]) + spin_, Eigen::Vector3d::UnitZ()));
                PointCloud scan, misses;
                const bool clearWithMisses = config_.clearWithMisses.value_or(D == 2);
                if (replay_)
                {
                    // A recording moves the robot: it scans where the sensor stood, plans from
                    // there and ends the frame where the sensor stands next.
                    const auto &poses = replay_->poses();
                    const auto i = static_cast<std::size_t>(f);
                    pose = poses[i];
                    scan = replay_->hits(i);
                    if (clearWithMisses)
                        misses = replay_->misses(i);
                    robot_ = pose.origin.head<D>();
                    if (!path_.empty())
                        path_.front() = robot_;
                    moveTo_ = poses[std::min(i + 1, poses.size() - 1)].origin.head<D>();
                }
                else
                    scan = sensor_.scan(world_, obstacles_, row.t, pose.origin, pose.orientation, pose.frame,
                                        clearWithMisses ? &misses : nullptr);
                if (recorder_)
                    recorder_->write(pose, scan, misses);
                row.scanPoints = scan.size();
                const auto began = Clock::now();
                std::vector<Box3> changed = clearFootprint();
                const ScanUpdateResult update = updateWithScan(map_, scan, pose.origin, update_, misses);
                inserted_ += update.inserted;
                row.updateMs = msSince(began);
                watermarks_.push_back(inserted_);
                changed.insert(changed.end(), update.changedCells.begin(), update.changedCells.end());
                if (kept_)
                {
                    const auto gridBegan = Clock::now();
                    kept_->updateMap(Span<const Box3>(changed));
                    row.gridMs = msSince(gridBegan);
                }
                if (tight_)
                {
                    tightPending_.insert(tightPending_.end(), changed.begin(), changed.end());
                    if (tightPending_.size() > kTightPendingCells)
                    {
                        tight_.reset();  // catching up would cost more than a new planner
                        tightPending_.clear();
                    }
                }
                const bool blocked = path_.empty() || !checkPath(map_, path_, config_.radius + kTightMargin, region_).valid;
                if (!blocked)
                    blockedWait_ = 0;
                else if (blockedWait_ > 0 && blockedWait_ < kBlockedWaitFrames && blockedByYoungPoints(f, false))
                    ++blockedWait_;  // still waiting for the obstacle to move off the kept path
                else
                {
                    const auto planBegan = Clock::now();
                    PlanResult<D> result = replan();
                    row.replanMs = msSince(planBegan);
                    // A moving obstacle crossing the path (points of the last few frames, none
                    // near the robot) with only a long way round: wait for it rather than take
                    // the detour, which would be kept once it has gone (a path is only replaced
                    // when blocked), e.g. out of the dead-end corridor to the goal.
                    if (blockedWait_ == 0 && result.found() && path_.size() > 1 &&
                        result.length > kDetourFactor * pathLength(path_) + kDetourSlack && blockedByYoungPoints(f, true))
                        blockedWait_ = 1;
                    else
                    {
                        blockedWait_ = 0;
                        status_ = planStatusName(result.status);
                        path_ = result.found() ? result.path : WorldPath<D>{};
                    }
                }
                row.status = status_;
                const Vector before = robot_;
                if (moveTo_)
                {
                    robot_ = *moveTo_;
                    row.moved = robot_ != before;
                }
                else if (blockedWait_ == 0 && !mustWait(f))
                    row.moved = advance(config_.speed * config_.dt);
                row.pathLength = path_.empty() ? 0 : pathLength(path_);
                row.worldClearance = world_.nearest(robot_).distance - config_.radius;
                row.obstacleClearance = obstacleClearance(robot_, row.t + config_.dt);
                row.clearance = std::min(row.worldClearance, row.obstacleClearance);
                if (row.clearance < 0)
                    ++(row.worldClearance >= 0 && obstacleClearance(before, row.t + config_.dt) < 0 ? out.obstacleHits
                                                                                                    : out.collisions);
                out.reachedGoal = (robot_ - goal_).norm() < 1e-9;
                row.mapPoints = map_.pointCount();
                row.mapBytes = map_.memoryBytes();
                return row;
            }

            /// The planner's options over `tree`, keeping `radius` from its points.
            GridPlannerOptions planOptions(const AdaptiveTree<D> &tree, double radius) const
            {
                GridPlannerOptions options;
                options.radius = radius;
                options.timeLimit = 1.0;
                // JpsPlanner's polish: on in 2D, off in 3D (its fine grid would be built again
                // after every map change).
                options.corridorCells = defaultCorridorCells<D>();
                const GridDepths depths =
                    defaultGridDepths<D>(tree, region_, options.grid.mapping, options.radius, options.grid.maxCells);
                options.grid.depth = depths.base;
                options.maxRefinements = depths.refinements;
                return options;
            }

            /// A path from `from` to the goal over `tree`, keeping `radius` from its points, by a
            /// planner made for the query.
            PlanResult<D> plan(const AdaptiveTree<D> &tree, const Vector &from, double radius) const
            {
                GridPlanner<D> planner(tree, region_, planOptions(tree, radius));
                return planner.plan(from, goal_);
            }

            /// With the margin for moving obstacles first, by the planner kept over the map (made
            /// at the first replan, its grid kept current every frame after); where that finds
            /// nothing (the robot stands closer than it to a wall, or a passage is narrower), with
            /// the robot's own radius, by a second planner made at the first such replan and
            /// brought up to date with the cells changed since its last query (a robot beside a
            /// wall needs it frame after frame).
            PlanResult<D> replan()
            {
                if (!kept_)
                    kept_.emplace(map_, region_, planOptions(map_, config_.radius + kPlanningMargin));
                PlanResult<D> result = kept_->plan(robot_, goal_);
                if (!result.found())
                {
                    if (!tight_)
                        tight_.emplace(map_, region_, planOptions(map_, config_.radius + kTightMargin));
                    else if (!tightPending_.empty())
                        tight_->updateMap(Span<const Box3>(tightPending_));
                    tightPending_.clear();
                    result = tight_->plan(robot_, goal_);
                }
                return result;
            }

            /// Drops the map points within r + kTightMargin of the robot, before the scan goes in.
            /// The robot's body holds nothing, and its paths keep that band clear, so a point there
            /// came from a moving obstacle that drove into the robot, or is the ghost one left where
            /// no ray can clear it (a ray clears nothing in its last few centimetres, and one from
            /// a robot beside a wall is that short). The scan puts back what is still there.
            /// Returns the cells of the leaves it looked at (a superset of those it changed).
            std::vector<Box3> clearFootprint()
            {
                const double reach = config_.radius + kTightMargin;
                const std::vector<typename AdaptiveTree<D>::NodeIndex> leaves =
                    map_.leavesInBox(Box(Vector(robot_.array() - reach), Vector(robot_.array() + reach)));
                std::vector<Box3> cells;
                for (const auto leaf : leaves)
                {
                    const Box cell = map_.splitBoundary(leaf);
                    cells.push_back(Box3{lift(cell.min()), lift(cell.max())});
                }
                map_.removePointsIf(Span<const typename AdaptiveTree<D>::NodeIndex>(leaves),
                                    [&](const Vector &p, std::size_t) { return (p - robot_).norm() <= reach; });
                return cells;
            }

            /// Whether the robot waits this frame: its next step passes within r + the margin of a
            /// map point that went in during the last kRecentFrames frames (a moving obstacle,
            /// most likely: an old wall beside the path does not stop it). It waits kRecentFrames
            /// frames at most, then moves on.
            bool mustWait(int f)
            {
                if (path_.size() < 2 || waited_ >= kRecentFrames)
                {
                    waited_ = 0;
                    return false;
                }
                const std::size_t since = youngSince(f);
                const Vector a = robot_, leg = path_[1] - robot_;
                const Vector b = leg.norm() > config_.speed * config_.dt
                                     ? Vector(a + leg.normalized() * config_.speed * config_.dt)
                                     : Vector(path_[1]);
                bool near = false;
                for (const std::size_t slot : map_.pointsNearSegment(a, b, config_.radius + kPlanningMargin))
                    near = near || map_.inputIndex(slot) >= since;
                waited_ = near ? waited_ + 1 : 0;
                return near;
            }

            /// The first input index of the map points that went in during the last
            /// kRecentFrames frames before frame f: points this young may be a moving obstacle.
            std::size_t youngSince(int f) const { return watermarks_[static_cast<std::size_t>(std::max(0, f - kRecentFrames))]; }

            /// Whether points block the path, none within kBlockedWaitDistance of the robot and,
            /// if `young`, all went in during the last kRecentFrames frames.
            bool blockedByYoungPoints(int f, bool young) const
            {
                const std::size_t since = youngSince(f);
                bool any = false;
                for (std::size_t i = 0; i + 1 < path_.size(); ++i)
                    for (const std::size_t slot : map_.pointsNearSegment(path_[i], path_[i + 1], config_.radius + kTightMargin))
                    {
                        if ((young && map_.inputIndex(slot) < since) ||
                            (map_.point(slot) - robot_).norm() <= kBlockedWaitDistance)
                            return false;
                        any = true;
                    }
                return any;
            }

            /// Moves the robot `distance` along its path; returns whether it moved.
            bool advance(double distance)
            {
                const Vector before = robot_;
                while (distance > 0 && path_.size() > 1)
                {
                    const Vector leg = path_[1] - robot_;
                    const double length = leg.norm();
                    if (length <= distance)
                    {
                        robot_ = path_[1];
                        distance -= length;
                        path_.erase(path_.begin());
                        continue;
                    }
                    robot_ += leg * (distance / length);
                    distance = 0;
                }
                if (!path_.empty())
                    path_.front() = robot_;
                return (robot_ - before).norm() > 0;
            }

            double obstacleClearance(const Vector &at, double t) const
            {
                double d = std::numeric_limits<double>::infinity();
                for (const MovingObstacle &o : obstacles_)
                    d = std::min(d, o.distance(lift(at), t, D) - config_.radius);
                return d;
            }

            Image panel(double t) const;

            const OnlineConfig &config_;
            Box region_;
            AdaptiveTree<D> world_, map_;
            RangeSensor<D> sensor_;
            std::vector<MovingObstacle> obstacles_;
            ScanUpdateOptions update_;
            std::optional<ScanSequence> replay_;
            std::optional<ScanSequenceWriter> recorder_;
            std::optional<Vector> moveTo_;         // replay: the next recorded sensor position
            std::size_t inserted_ = 0;             // map points inserted so far (their input indices)
            std::vector<std::size_t> watermarks_;  // inserted_ after each frame's update
            int waited_ = 0;                       // frames waited in a row
            int blockedWait_ = 0;                  // frames waited in a row on a blocked path (0: not)
            double spin_ = 0;                      // the turn of a robot that cannot plan
            Vector robot_, goal_;
            double z_;
            WorldPath<D> path_;
            std::string status_ = "none";
            std::optional<GridPlanner<D>> kept_;   // at r + kPlanningMargin over map_, kept current
            std::optional<GridPlanner<D>> tight_;  // at r + kTightMargin, brought up to date when used
            std::vector<Box3> tightPending_;       // the cells changed since tight_'s last query
        };

        /// Top view: the map's points dark grey, the obstacles red, the path blue, the robot green,
        /// the goal a red ring.
        template <int D>
        Image Loop<D>::panel(double t) const
        {
            Box3 box;
            box.extend(lift(region_.min()));
            box.extend(lift(region_.max()));
            const WorldView view(box, 400, 4);
            Image image(view.width(), view.height());
            image.fillRect(0, 0, view.width(), view.height(), Rgb{255, 255, 255});
            map_.forEachLeaf([&](auto leaf) {
                for (const Vector &p : map_.leafPoints(leaf))
                    image.fillRect(static_cast<int>(view.px(p[0])), static_cast<int>(view.py(p[1])),
                                   static_cast<int>(view.px(p[0])) + 1, static_cast<int>(view.py(p[1])) + 1, Rgb{70, 70, 70});
            });
            for (const MovingObstacle &o : obstacles_)
            {
                const Point3 c = o.centreAt(t);
                if (o.shape == MovingObstacle::Shape::Cylinder)
                    image.fillCircle(view.px(c.x()), view.py(c.y()), o.halfSize.x() * view.pixelsPerMetre(), Rgb{220, 40, 40});
                else
                    image.fillRect(static_cast<int>(view.px(c.x() - o.halfSize.x())),
                                   static_cast<int>(view.py(c.y() + o.halfSize.y())),
                                   static_cast<int>(view.px(c.x() + o.halfSize.x())),
                                   static_cast<int>(view.py(c.y() - o.halfSize.y())), Rgb{220, 40, 40});
            }
            for (std::size_t i = 0; i + 1 < path_.size(); ++i)
                image.drawLine(view.px(path_[i][0]), view.py(path_[i][1]), view.px(path_[i + 1][0]), view.py(path_[i + 1][1]),
                               Rgb{30, 90, 220}, 2);
            image.fillCircle(view.px(goal_[0]), view.py(goal_[1]), 5, Rgb{220, 40, 40});
            image.fillCircle(view.px(goal_[0]), view.py(goal_[1]), 3, Rgb{255, 255, 255});
            image.fillCircle(view.px(robot_[0]), view.py(robot_[1]), std::max(3.0, config_.radius * view.pixelsPerMetre()),
                             Rgb{20, 160, 60});
            return image;
        }
    }  // namespace

    OnlineRun runOnline(const OnlineConfig &config, const std::function<void(int, const Image *)> &progress)
    {
        if (config.frames < 1 || !(config.speed > 0) || !std::isfinite(config.speed) || config.obstacles < 0 ||
            !(config.noise >= 0) || !std::isfinite(config.noise) || !(config.radius > 0) || !(config.dt > 0))
            throw InvalidArgument("online: frames >= 1, speed > 0, obstacles >= 0, noise >= 0, radius > 0 and dt > 0 are needed");
        if (config.scene == "perlin")
            return Loop<2>(config, perlinScene(config.seed)).run(progress);
        if (config.scene == "shapes")
            return Loop<3>(config, shapesScene(config.seed)).run(progress);
        throw InvalidArgument("online: scene '" + config.scene + "' is not perlin or shapes");
    }
}  // namespace aoctomap::cli
