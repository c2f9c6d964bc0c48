#include "perlin_experiment.h"

#include "cli.h"

#include "aoctomap/scenes/perlin_map.h"

#include <sstream>

namespace aoctomap::experiment
{
    namespace
    {
        Outcome outcomeOf(const PlanResult<2> &result, double gridMs)
        {
            return {result.found(), result.length, result.gridLength,  result.timeMs,
                    gridMs,         result.cells,  result.refinements, result.expanded};
        }
    }  // namespace

    const char *const kCsvHeader = "seed,cell,method,found,length,grid_length,time_ms,grid_ms,cells,refinements,expanded";

    Outcome runMethod(const cli::CellSetup<2> &setup, const Method &method, const Query &query, PlanResult<2> *keep)
    {
        GridPlannerOptions options;
        // The paper's mapping (cells from the points alone); paths are checked with the radius.
        options.radius = query.radius;
        options.grid.inflation = 0.0;
        options.grid.mapping = method.mapping;
        options.grid.depth = setup.baseDepth + method.finer;
        options.maxRefinements = method.refine;
        options.corridorCells = method.corridor;
        GridPlanner<2> planner(setup.tree, query.region, options);
        PlanResult<2> result = planner.plan(query.start, query.goal);
        const Outcome outcome = outcomeOf(result, planner.baseGridMs());
        if (keep)
            *keep = std::move(result);
        return outcome;
    }

    MapResult runPerlinMap(std::uint64_t seed, const std::vector<double> &cells, double radius)
    {
        PerlinMapOptions options;
        options.seed = seed;
        const PerlinMap map(options);
        const PointCloud cloud = map.samplePoints();
        const Query query{cli::toBox<2>(map.bounds()), cli::toVector<2>(map.start()), cli::toVector<2>(map.goal()), radius};
        MapResult result;
        result.seed = seed;
        for (const double s : cells)
        {
            const cli::CellSetup<2> setup = cli::treeForCell<2>(cloud, map.bounds(), s, kPartitionLevels);
            auto &row = result.byCell.emplace_back();
            for (std::size_t m = 0; m < kMethodCount; ++m)
                row[m] = runMethod(setup, kMethods[m], query);
        }
        const cli::CellSetup<2> fine = cli::treeForCell<2>(cloud, map.bounds(), kReferenceCell, 0);
        result.reference = runMethod(fine, {"fixed 0.25 m", GridMapping::Fixed, 0, 0}, query);
        return result;
    }

    std::string perlinCsvRows(const MapResult &map, const std::vector<double> &cells)
    {
        using cli::shortestNumber;
        std::ostringstream out;
        const auto row = [&](double cell, const char *method, const Outcome &o) {
            out << map.seed << "," << shortestNumber(cell) << "," << method << "," << (o.found ? 1 : 0) << ","
                << (o.found ? shortestNumber(o.length) : "") << "," << (o.found ? shortestNumber(o.gridLength) : "") << ","
                << shortestNumber(o.timeMs) << "," << shortestNumber(o.gridMs) << "," << o.cells << "," << o.refinements << ","
                << o.expanded << "\n";
        };
        for (std::size_t c = 0; c < cells.size() && c < map.byCell.size(); ++c)
            for (std::size_t m = 0; m < kMethodCount; ++m)
                row(cells[c], kMethods[m].name, map.byCell[c][m]);
        row(kReferenceCell, "fixed 0.25 m", map.reference);
        return out.str();
    }
}  // namespace aoctomap::experiment
