#pragma once
// The paper's planning experiment on one Perlin map: for every base cell s, the fixed grid at s,
// the adaptive mapping at s, adaptive + dynamic partition (3 levels), the same with the polish,
// and the fixed grid at s/2, s/4 and s/8 (the last decides whether the map counts,
// docs/design.md section 7); a fixed 0.25 m grid gives the map's reference length. Every path
// counted is one the planner checked against the raw points.
//
// `aoctomap experiment perlin` and the Python sweep (python/aoctomap/sweep.py) both run maps
// through runPerlinMap and write them with perlinCsvRows, so their CSVs agree row for row.

#include "cell_setup.h"

#include "aoctomap/planning/grid_planner.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace aoctomap::experiment
{
    struct Method
    {
        const char *name;
        GridMapping mapping;
        int finer;            ///< levels below s the grid starts at
        int refine;           ///< partition levels
        double corridor = 0;  ///< polish corridor half-width in base cells (0: the paper's method)
    };

    inline constexpr int kPartitionLevels = 3;
    inline constexpr double kReferenceCell = 0.25;
    /// The order of the table's columns; the last is the solvability reference (s/8).
    inline constexpr Method kMethods[] = {{"fixed", GridMapping::Fixed, 0, 0},
                                          {"adaptive", GridMapping::Adaptive, 0, 0},
                                          {"adaptive+partition", GridMapping::Adaptive, 0, kPartitionLevels},
                                          {"adaptive+partition+polish", GridMapping::Adaptive, 0, kPartitionLevels, 2},
                                          {"fixed s/2", GridMapping::Fixed, 1, 0},
                                          {"fixed s/4", GridMapping::Fixed, 2, 0},
                                          {"fixed s/8", GridMapping::Fixed, 3, 0}};
    inline constexpr std::size_t kMethodCount = std::size(kMethods);
    inline constexpr std::size_t kReference = kMethodCount - 1;
    inline constexpr std::size_t kPartition = 2, kPolished = 3;

    struct Outcome
    {
        bool found = false;
        double length = 0, gridLength = 0, timeMs = 0, gridMs = 0;
        std::size_t cells = 0, refinements = 0, expanded = 0;
    };

    struct MapResult
    {
        std::uint64_t seed = 0;
        std::vector<std::array<Outcome, kMethodCount>> byCell;  ///< per base cell
        Outcome reference;                                      ///< fixed 0.25 m
    };

    struct Query
    {
        Eigen::AlignedBox2d region;
        Eigen::Vector2d start, goal;
        double radius;
    };

    /// One method on a tree set up for a base cell; the planner's result is kept in `keep` if given.
    Outcome runMethod(const cli::CellSetup<2> &setup, const Method &method, const Query &query, PlanResult<2> *keep = nullptr);

    /// Every method on the map of this seed (PerlinMapOptions defaults otherwise), for each cell.
    MapResult runPerlinMap(std::uint64_t seed, const std::vector<double> &cells, double radius);

    /// The CSV's header line (no newline) and one map's rows, each ending in a newline.
    extern const char *const kCsvHeader;
    std::string perlinCsvRows(const MapResult &map, const std::vector<double> &cells);
}  // namespace aoctomap::experiment
