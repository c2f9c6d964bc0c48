// aoctomap info FILE [--json]: what a cloud file holds.

#include "cli.h"

#include "aoctomap/io/point_cloud_io.h"

#include <iostream>

namespace aoctomap::cli
{
    int commandInfo(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("file", po::value<std::string>()->required(),
                              "cloud file (.xyz .txt .dat .pts .ply .pcd .bt)")("json", "print one JSON object instead of text");
        po::variables_map values;
        if (!parseOptions("info", "FILE [--json]", args, options, values, {"file"}))
            return 0;
        const std::string path = values["file"].as<std::string>();
        const CloudFormat format = cloudFormatFromPath(path);
        const PointCloud cloud = readPointCloud(path);
        const Box3 box = cloud.bounds();
        if (values.count("json"))
        {
            JsonObject json;
            json.add("format", std::string(cloudFormatName(format))).add("points", cloud.size());
            if (cloud.empty())
                json.addNull("min").addNull("max");
            else
                json.add("min", std::vector<double>{box.min.x(), box.min.y(), box.min.z()})
                    .add("max", std::vector<double>{box.max.x(), box.max.y(), box.max.z()});
            std::cout << json.str() << "\n";
            return 0;
        }
        std::cout << "file:   " << path << "\nformat: " << cloudFormatName(format) << "\npoints: " << cloud.size() << "\n";
        if (!cloud.empty())
        {
            std::cout << "min:    " << box.min.x() << " " << box.min.y() << " " << box.min.z() << "\n"
                      << "max:    " << box.max.x() << " " << box.max.y() << " " << box.max.z() << "\n"
                      << "size:   " << box.max.x() - box.min.x() << " x " << box.max.y() - box.min.y() << " x "
                      << box.max.z() - box.min.z() << " m\n";
        }
        return 0;
    }
}  // namespace aoctomap::cli
