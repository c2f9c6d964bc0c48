// aoctomap convert IN OUT: between xyz, ply and pcd, by extension.

#include "cli.h"

#include "aoctomap/io/point_cloud_io.h"

#include <iostream>

namespace aoctomap::cli
{
    int commandConvert(const std::vector<std::string> &args)
    {
        po::options_description options("options");
        options.add_options()("in", po::value<std::string>()->required(), "input cloud (.xyz .ply .pcd .bt ...)")(
            "out", po::value<std::string>()->required(), "output cloud (.xyz .ply .pcd)")(
            "encoding", po::value<std::string>(),
            "ascii | binary | binary_big_endian (PLY) | binary_compressed (PCD); default binary for PLY, "
            "binary_compressed for PCD")("double", "write float64 coordinates (PLY/PCD)");
        po::variables_map values;
        if (!parseOptions("convert", "IN OUT [--encoding E] [--double]", args, options, values, {"in", "out"}))
            return 0;
        CloudWriteOptions write;
        write.doublePrecision = values.count("double") > 0;
        if (values.count("encoding"))
        {
            const std::string e = values["encoding"].as<std::string>();
            if (e == "ascii")
                write.encoding = CloudEncoding::Ascii;
            else if (e == "binary")
                write.encoding = CloudEncoding::Binary;
            else if (e == "binary_big_endian")
                write.encoding = CloudEncoding::BinaryBigEndian;
            else if (e == "binary_compressed")
                write.encoding = CloudEncoding::BinaryCompressed;
            else
                throw UsageError("--encoding '" + e + "': expected ascii, binary, binary_big_endian or binary_compressed");
        }
        const std::string in = values["in"].as<std::string>(), out = values["out"].as<std::string>();
        const CloudFormat outFormat = cloudFormatFromPath(out);
        if (outFormat == CloudFormat::OctomapBt)
            throw UsageError("cannot write .bt from a cloud; build a tree with 'aoctomap tree --out FILE.bt'");
        const PointCloud cloud = readPointCloud(in);
        writePointCloud(out, cloud, write);
        std::cout << JsonObject().add("in", in).add("out", out).add("points", cloud.size()).str() << "\n";
        return 0;
    }
}  // namespace aoctomap::cli
