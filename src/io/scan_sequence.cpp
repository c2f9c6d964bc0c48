#include "aoctomap/io/scan_sequence.h"

#include "aoctomap/error.h"
#include "aoctomap/io/point_cloud_io.h"
#include "text_scanner.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace aoctomap
{
    namespace
    {
        constexpr const char *kHeader = "frame,t,x,y,z,qx,qy,qz,qw";

        /// Why a pose cannot follow `previous` (null for the first), or empty.
        std::string poseProblem(const ScanPose &pose, const ScanPose *previous)
        {
            if (!std::isfinite(pose.t) || !pose.origin.allFinite() || !pose.orientation.coeffs().allFinite())
                return "the pose is not finite";
            if (std::abs(pose.orientation.norm() - 1) > 1e-6)
                return "the orientation is not a unit quaternion (norm " + std::to_string(pose.orientation.norm()) + ")";
            if (previous && pose.frame <= previous->frame)
                return "frame " + std::to_string(pose.frame) + " does not follow frame " + std::to_string(previous->frame);
            if (previous && pose.t < previous->t)
                return "time " + std::to_string(pose.t) + " s is before the previous frame's " + std::to_string(previous->t) +
                       " s";
            return {};
        }

        void appendRow(std::string &table, const ScanPose &pose)
        {
            table += std::to_string(pose.frame);
            const Eigen::Quaterniond &q = pose.orientation;
            for (const double v : {pose.t, pose.origin.x(), pose.origin.y(), pose.origin.z(), q.x(), q.y(), q.z(), q.w()})
            {
                table += ',';
                io_detail::appendNumber(table, v);
            }
            table += '\n';
        }

        /// One row of poses.csv, or a ParseError at its line.
        ScanPose parseRow(std::string_view line, const io_detail::LineScanner &lines)
        {
            std::vector<std::string_view> fields;
            for (std::size_t start = 0;;)
            {
                const std::size_t comma = line.find(',', start);
                fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
                if (comma == std::string_view::npos)
                    break;
                start = comma + 1;
            }
            if (fields.size() != 9)
                lines.fail("expected 9 comma-separated fields (" + std::string(kHeader) + "), found " +
                           std::to_string(fields.size()));
            std::int64_t frame = 0;
            if (!io_detail::parseInt(fields[0], frame) || frame < 0)
                lines.fail("frame '" + std::string(fields[0]) + "' is not a whole number >= 0");
            double v[8];
            static const char *const names[] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};
            for (int k = 0; k < 8; ++k)
                if (!io_detail::parseDouble(fields[static_cast<std::size_t>(k) + 1], v[k]))
                    lines.fail(std::string(names[k]) + " '" + std::string(fields[static_cast<std::size_t>(k) + 1]) +
                               "' is not a number");
            ScanPose pose;
            pose.frame = static_cast<std::uint64_t>(frame);
            pose.t = v[0];
            pose.origin = Point3(v[1], v[2], v[3]);
            pose.orientation = Eigen::Quaterniond(v[7], v[4], v[5], v[6]);
            return pose;
        }
    }  // namespace

    namespace
    {
        std::string framePath(const std::string &dir, const char *folder, std::uint64_t frame)
        {
            char name[32];
            std::snprintf(name, sizeof name, "%06llu.pcd", static_cast<unsigned long long>(frame));
            return dir + "/" + folder + "/" + name;
        }
    }  // namespace

    std::string scanFramePath(const std::string &dir, std::uint64_t frame)
    {
        return framePath(dir, "frames", frame);
    }

    std::string scanMissesPath(const std::string &dir, std::uint64_t frame)
    {
        return framePath(dir, "misses", frame);
    }

    ScanSequenceWriter::ScanSequenceWriter(std::string dir)
      : dir_(std::move(dir))
      , table_(std::string(kHeader) + "\n")
    {
        std::error_code error;
        std::filesystem::create_directories(dir_ + "/frames", error);
        if (error)
            throw Error("cannot make the sequence folder " + dir_ + "/frames: " + error.message());
        if (std::filesystem::exists(dir_ + "/poses.csv"))
            throw Error(dir_ + "/poses.csv exists already: a sequence is written into a new folder");
    }

    void ScanSequenceWriter::write(const ScanPose &pose, const PointCloud &hits)
    {
        write(pose, hits, PointCloud{});
    }

    void ScanSequenceWriter::write(const ScanPose &pose, const PointCloud &hits, const PointCloud &misses)
    {
        if (const std::string problem = poseProblem(pose, poses_.empty() ? nullptr : &poses_.back()); !problem.empty())
            throw InvalidArgument("scan sequence " + dir_ + ": " + problem);
        if (!misses.empty())
        {
            std::error_code error;
            std::filesystem::create_directories(dir_ + "/misses", error);
            if (error)
                throw Error("cannot make the sequence folder " + dir_ + "/misses: " + error.message());
            writePointCloud(scanMissesPath(dir_, pose.frame), misses);
        }
        writePointCloud(scanFramePath(dir_, pose.frame), hits);
        std::string table = table_;
        appendRow(table, pose);
        io_detail::writeFile(dir_ + "/poses.csv", table);
        table_ = std::move(table);
        poses_.push_back(pose);
    }

    ScanSequence::ScanSequence(std::string dir)
      : dir_(std::move(dir))
    {
        const std::string path = dir_ + "/poses.csv";
        const std::string text = io_detail::readFile(path);
        io_detail::LineScanner lines(text, path);
        std::string_view line;
        if (!lines.next(line) || line != kHeader)
            lines.fail("the first line must be the header " + std::string(kHeader));
        while (lines.next(line))
        {
            const ScanPose pose = parseRow(line, lines);
            if (const std::string problem = poseProblem(pose, poses_.empty() ? nullptr : &poses_.back()); !problem.empty())
                lines.fail(problem);
            if (!std::filesystem::is_regular_file(scanFramePath(dir_, pose.frame)))
                lines.fail("the frame's file " + scanFramePath(dir_, pose.frame) + " is missing");
            poses_.push_back(pose);
        }
    }

    std::uint64_t ScanSequence::frameAt(std::size_t i) const
    {
        if (i >= poses_.size())
            throw InvalidArgument("scan sequence " + dir_ + ": frame index " + std::to_string(i) + " is past its " +
                                  std::to_string(poses_.size()) + " frames");
        return poses_[i].frame;
    }

    PointCloud ScanSequence::hits(std::size_t i) const
    {
        return readPointCloud(scanFramePath(dir_, frameAt(i)));
    }

    PointCloud ScanSequence::misses(std::size_t i) const
    {
        const std::string path = scanMissesPath(dir_, frameAt(i));
        return std::filesystem::is_regular_file(path) ? readPointCloud(path) : PointCloud{};
    }
}  // namespace aoctomap
