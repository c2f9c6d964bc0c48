#pragma once
// The closed loop of `aoctomap online`: a robot with a range sensor in a simulated scene among
// moving obstacles, or a recorded scan sequence, mapping online and replanning.
//
// Per frame (every dt seconds): scan (the simulator at time t, or the recorded frame), drop the map
// points within r + 0.02 m of the robot (its body and the band its paths keep clear: a point there
// is a moving obstacle that drove into it, or the ghost one left where the short rays of a robot
// beside a wall cannot clear it), update the map (updateWithScan: free space cleared along the hits
// and, in 2D, the beams without a return; hits added, so what is still there comes back), replan
// from the robot's position when the robot has no path or its remaining path comes within the
// planning radius of a map point, then move the robot along its path by speed * dt. The planner is
// a GridPlanner over the map with radius r + 0.25 m (an obstacle and the robot close up to 0.25 m
// per frame), made at the first replan and kept: after each update its grid is redrawn where the
// map changed (updateMap, timed apart as the frame's grid time). Where it finds no path (the robot
// stands nearer a wall, or a passage is narrower), a second planner tries r + 0.02 m, made at the
// first such replan and brought up to date with the cells changed since its last query. Both polish
// as JpsPlanner does by default: in 2D, not in 3D. A path is blocked when it comes within r + 0.02
// m of a map point. A blocked path is kept, and the robot waits on it facing along it (so its scans
// clear the points once they have moved on), when the replan's path is more than 1.5 times the
// blocked one plus 5 m and every point on the blocked path went in during the last 5 frames (a
// moving obstacle crossing it), none within 1 m of the robot; it waits while that holds, up to 30
// frames, then takes the replan. Otherwise the detour would be kept after the obstacle has gone, as
// a path is replaced only when blocked, and the obstacle's points, left behind the robot, would
// stay. The robot waits (up to 5 frames) while its next step passes within r + 0.25 m of a map
// point inserted in the last 5 frames: most likely a moving obstacle. A robot that cannot plan from
// where it stands turns a quarter turn per frame, so its sensor also sees what lies in its blind
// sector. A frame's clearance is the robot's true distance to the world's points and the obstacles
// (at the end of the frame) less r; below 0 is a collision, counted apart (obstacleHits) when the
// robot would have been hit where it stood before the frame's move too: an obstacle drove into it.

#include "aoctomap/io/scan_sequence.h"
#include "aoctomap/point_cloud.h"
#include "aoctomap/render/image.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace aoctomap::cli
{
    struct OnlineConfig
    {
        std::string scene = "perlin";  ///< "perlin" (2D) or "shapes" (3D)
        std::uint64_t seed = 1;
        int frames = 600;
        double speed = 1.0;
        int obstacles = 5;
        double noise = 0.01;
        double radius = 0.2;
        double dt = 0.1;
        /// Clear along the beams that returned nothing (updateWithScan's misses), unset: in 2D,
        /// not in 3D. A planar scan's beams past the last wall return nothing, and without them
        /// a ghost there (an obstacle that drove by) is never cleared; a 3D scan's beams without
        /// a return point at the sky, about 2.3 per hit, and would double the update's time.
        /// A recording holds the misses used (DIR/misses/), and a replay clears along those it
        /// finds.
        std::optional<bool> clearWithMisses;
        /// Replay this recorded folder instead of the simulator: in each frame the robot scans
        /// where the recorded sensor stood, plans from there and moves to where it stands next
        /// (the scene still gives the world for the clearance, the start and the goal).
        std::string sequence;
        /// Record each frame's scan and pose here (empty: no recording).
        std::string record;
        /// Draw a top-view panel every this many frames (0: none), handed to the progress callback.
        int panelEvery = 0;
    };

    struct OnlineFrame
    {
        int frame = 0;
        double t = 0;
        std::size_t scanPoints = 0;
        double updateMs = 0;
        double replanMs = -1;          ///< -1: no replan this frame
        double gridMs = 0;             ///< keeping the planner's grid current (GridPlanner::updateMap)
        std::string status;            ///< the last plan's status, or "none" before the first
        double pathLength = 0;         ///< of the remaining path
        double clearance = 0;          ///< min of the two below
        double worldClearance = 0;     ///< to the static world's points, less r
        double obstacleClearance = 0;  ///< to the moving obstacles, less r (inf without any)
        bool moved = false;
        std::size_t mapPoints = 0, mapBytes = 0;
    };

    struct OnlineRun
    {
        std::vector<OnlineFrame> frames;
        bool reachedGoal = false;
        /// Whether the planner finds a path from start to goal on the whole static world (the
        /// runs without one cannot reach the goal).
        bool staticPath = false;
        int collisions = 0, obstacleHits = 0;
        double leafSize = 0;
    };

    /// Runs the loop; `progress(frame, panel)` is called after every frame, with the frame's
    /// top-view panel every panelEvery frames (else null). Throws InvalidArgument for a bad
    /// configuration and ParseError for a bad sequence.
    OnlineRun runOnline(const OnlineConfig &config, const std::function<void(int, const Image *)> &progress);
}  // namespace aoctomap::cli
