// Format dispatch by file extension for the point-cloud readers and writers.

#include "aoctomap/io/point_cloud_io.h"

#include "text_scanner.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace aoctomap
{
    namespace
    {
        std::string lowerExtension(const std::string &path)
        {
            std::string ext = std::filesystem::path(path).extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return ext;
        }
    }  // namespace

    CloudFormat cloudFormatFromPath(const std::string &path)
    {
        const std::string ext = lowerExtension(path);
        if (ext == ".xyz" || ext == ".txt" || ext == ".dat" || ext == ".pts")
            return CloudFormat::Xyz;
        if (ext == ".ply")
            return CloudFormat::Ply;
        if (ext == ".pcd")
            return CloudFormat::Pcd;
        if (ext == ".bt")
            return CloudFormat::OctomapBt;
        throw Error(path + ": unknown point-cloud extension '" + ext + "', expected .xyz/.txt/.dat/.pts, .ply, .pcd or .bt");
    }

    std::string_view cloudFormatName(CloudFormat format)
    {
        switch (format)
        {
        case CloudFormat::Xyz:
            return "xyz";
        case CloudFormat::Ply:
            return "ply";
        case CloudFormat::Pcd:
            return "pcd";
        case CloudFormat::OctomapBt:
            return "bt";
        }
        return "unknown";
    }

    PointCloud parsePointCloud(std::string_view bytes, CloudFormat format, const std::string &name)
    {
        switch (format)
        {
        case CloudFormat::Xyz:
            return parseXyz(bytes, name);
        case CloudFormat::Ply:
            return parsePly(bytes, name);
        case CloudFormat::Pcd:
            return parsePcd(bytes, name);
        case CloudFormat::OctomapBt:
            return parseOctomapBt(bytes, name);
        }
        throw Error(name + ": unknown format");
    }

    PointCloud readPointCloud(const std::string &path)
    {
        const CloudFormat format = cloudFormatFromPath(path);
        return parsePointCloud(io_detail::readFile(path), format, path);
    }

    std::string formatPointCloud(const PointCloud &cloud, CloudFormat format, const CloudWriteOptions &options)
    {
        switch (format)
        {
        case CloudFormat::Xyz:
            return formatXyz(cloud);
        case CloudFormat::Ply:
            return formatPly(cloud, options.encoding.value_or(CloudEncoding::Binary), options.doublePrecision);
        case CloudFormat::Pcd:
            return formatPcd(cloud, options.encoding.value_or(CloudEncoding::BinaryCompressed), options.doublePrecision);
        case CloudFormat::OctomapBt:
            break;
        }
        throw Error("writing point clouds as OctoMap .bt is done from a tree, not from a cloud");
    }

    void writePointCloud(const std::string &path, const PointCloud &cloud, const CloudWriteOptions &options)
    {
        io_detail::writeFile(path, formatPointCloud(cloud, cloudFormatFromPath(path), options));
    }
}  // namespace aoctomap
