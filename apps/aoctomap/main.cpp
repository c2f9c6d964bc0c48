// aoctomap: the command-line tool. `aoctomap SUBCOMMAND --flag value ...`; `--help` on each.

#include "cli.h"

#include <iostream>

namespace
{
    using aoctomap::cli::Command;

    const std::vector<Command> &commands()
    {
        static const std::vector<Command> all{
            {"info", "format, point count and bounds of a cloud file", aoctomap::cli::commandInfo},
            {"convert", "convert a cloud between xyz, ply and pcd", aoctomap::cli::commandConvert},
            {"perlin", "generate a 2D Perlin-noise map as a point cloud", aoctomap::cli::commandPerlin},
            {"shapes", "generate the 3D scene of non-convex shapes", aoctomap::cli::commandShapes},
            {"tree", "build the adaptive tree of a cloud; export .bt or a picture", aoctomap::cli::commandTree},
            {"movingai", "run a Moving AI scenario file with JPS or A*", aoctomap::cli::commandMovingAi},
            {"plan", "plan a path: adaptive grid, JPS, dynamic partition, checked", aoctomap::cli::commandPlan},
            {"experiment", "the paper's Perlin planning experiment (table, CSV, plots)", aoctomap::cli::commandExperiment},
            {"online", "map online from a moving sensor among moving obstacles, and replan", aoctomap::cli::commandOnline},
            {"downsample", "downsample a cloud: local convex hulls per leaf, voxel grid or random",
             aoctomap::cli::commandDownsample},
        };
        return all;
    }

    void printUsage(std::ostream &out)
    {
        out << "usage: aoctomap SUBCOMMAND [--help] [options]\n\nsubcommands:\n";
        for (const Command &command : commands())
            out << "  " << command.name << std::string(12 - command.name.size(), ' ') << command.summary << "\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        printUsage(std::cerr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help")
    {
        printUsage(std::cout);
        return 0;
    }
    for (const Command &command : commands())
        if (command.name == name)
            return aoctomap::cli::runGuarded(command, std::vector<std::string>(argv + 2, argv + argc));
    std::cerr << "aoctomap: unknown subcommand '" << name << "'\n";
    printUsage(std::cerr);
    return 2;
}
