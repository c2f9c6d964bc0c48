#pragma once
// A recorded scan sequence: a folder that a simulator writes and a user can fill from a log.
//
//   DIR/poses.csv        header "frame,t,x,y,z,qx,qy,qz,qw", then one row per frame in frame order:
//                        the frame number (increasing), the time in seconds (non-decreasing), the
//                        sensor's origin and its orientation as a unit quaternion, world frame
//   DIR/frames/NNNNNN.pcd  the frame's hits, world frame (the frame number in six digits or more;
//                        written PCD binary_compressed, read in any format readPointCloud takes)
//   DIR/misses/NNNNNN.pcd  optional: the frame's beams that returned nothing, as the point at the
//                        sensor's range along each (updateWithScan's misses); a frame without the
//                        file has none
//
// The reader checks the whole table first (a bad row throws ParseError naming poses.csv and the
// line) and that every frame's file exists; frames are read one at a time when asked for.

#include "aoctomap/point_cloud.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace aoctomap
{
    struct ScanPose
    {
        std::uint64_t frame = 0;
        double t = 0;
        Point3 origin = Point3::Zero();
        Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    };

    /// The file of a frame: DIR/frames/NNNNNN.pcd.
    std::string scanFramePath(const std::string &dir, std::uint64_t frame);
    /// The file of a frame's misses: DIR/misses/NNNNNN.pcd.
    std::string scanMissesPath(const std::string &dir, std::uint64_t frame);

    /// Writes a sequence as frames arrive. The folder is created if missing; poses.csv is written
    /// whole after every frame (a crash leaves the frames written so far readable).
    class ScanSequenceWriter
    {
    public:
        /// Throws Error when the folder cannot be made or already holds a poses.csv.
        explicit ScanSequenceWriter(std::string dir);
        /// Throws InvalidArgument (writing nothing) for a frame number not above the last, a time
        /// before the last, a non-finite pose or an orientation that is not unit length (within
        /// 1e-6); Error when a file cannot be written.
        void write(const ScanPose &pose, const PointCloud &hits);
        /// The same, and the frame's misses into DIR/misses/ (made at the first such frame).
        void write(const ScanPose &pose, const PointCloud &hits, const PointCloud &misses);
        const std::vector<ScanPose> &poses() const { return poses_; }

    private:
        std::string dir_;
        std::vector<ScanPose> poses_;
        std::string table_;
    };

    class ScanSequence
    {
    public:
        /// Reads and checks DIR/poses.csv and that each frame's file exists.
        explicit ScanSequence(std::string dir);
        const std::vector<ScanPose> &poses() const { return poses_; }
        std::size_t size() const { return poses_.size(); }
        /// The hits of the i-th row's frame (ParseError for a malformed file).
        PointCloud hits(std::size_t i) const;
        /// The misses of the i-th row's frame: empty when it has no misses file.
        PointCloud misses(std::size_t i) const;

    private:
        /// The i-th row's frame number; InvalidArgument past the last row.
        std::uint64_t frameAt(std::size_t i) const;

        std::string dir_;
        std::vector<ScanPose> poses_;
    };
}  // namespace aoctomap
