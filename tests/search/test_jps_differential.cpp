// JPS (with and without diagonal jumps; in 2D also with precomputed jumps and with vertical jumps
// cell by cell instead of on the transposed copy) against A* (and A*
// against Dijkstra) on random and corridor grids, 2D and 3D: same status and cost on every query,
// and every path a valid chain of allowed steps with the reported cost. The 2D variants must also
// find the very jump points of the default JPS.

#include "aoctomap/error.h"
#include "aoctomap/search/astar.h"
#include "aoctomap/search/jps.h"

#include "search_test_grids.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <type_traits>

using namespace aoctomap;

namespace
{
    template <int D>
    void expectPathMatches(const OccupancyGrid<D> &grid, const SearchResult<D> &result, const std::array<int, D> &start,
                           const std::array<int, D> &goal, const char *name)
    {
        ASSERT_FALSE(result.path.empty()) << name;
        EXPECT_EQ(result.path.front(), start) << name;
        EXPECT_EQ(result.path.back(), goal) << name;
        std::string reason;
        EXPECT_TRUE(pathValid<D>(grid, result.path, &reason)) << name << ": " << reason;
        EXPECT_NEAR(pathCost<D>(result.path), result.cost, 1e-9) << name;
    }

    /// Runs `queries` random free start/goal pairs; returns how many had a path.
    template <int D>
    int compareOnGrid(const OccupancyGrid<D> &grid, int queries, std::mt19937 &rng, bool withDijkstra, const std::string &label)
    {
        const auto cells = test::freeCells(grid);
        if (cells.size() < 2)
            return 0;
        AStar<D> astar;
        AStar<D> dijkstra;
        dijkstra.setUseHeuristic(false);
        JumpPointSearch<D> jps;
        // The other setting of diagonal jumps than the default: it must be optimal too.
        JpsOptions<D> otherOptions;
        otherOptions.diagonalJumps = !otherOptions.diagonalJumps;
        JumpPointSearch<D> other(otherOptions);
        JumpPointSearch<D> precomputed;
        if constexpr (D == 2)
            precomputed.setOptions({true, JumpScan::Tables});
        // Jumps along y (and z) cell by cell instead of on the swapped copies: in 2D they must find
        // the very same jump points; in 3D, where they stop after 4 cells, a path of the same cost.
        JpsOptions<D> cellOptions;
        cellOptions.scan = JumpScan::Cells;
        JumpPointSearch<D> cellByCell(cellOptions);
        std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
        int found = 0;
        for (int q = 0; q < queries; ++q)
        {
            const auto start = cells[pick(rng)];
            const auto goal = cells[pick(rng)];
            SCOPED_TRACE(label + " query " + std::to_string(q));
            const SearchResult<D> reference = astar.search(grid, start, goal);
            const SearchResult<D> fast = jps.search(grid, start, goal);
            const SearchResult<D> alternative = other.search(grid, start, goal);
            EXPECT_EQ(reference.status, fast.status);
            EXPECT_EQ(reference.status, alternative.status);
            if (withDijkstra)
            {
                const SearchResult<D> exact = dijkstra.search(grid, start, goal);
                EXPECT_EQ(exact.status, reference.status);
                if (exact.found())
                {
                    EXPECT_NEAR(exact.cost, reference.cost, 1e-9);
                }
            }
            if (!reference.found() || !fast.found())
                continue;
            ++found;
            EXPECT_NEAR(fast.cost, reference.cost, 1e-9);
            EXPECT_NEAR(alternative.cost, reference.cost, 1e-9);
            expectPathMatches<D>(grid, alternative, start, goal, "JPS (other diagonal setting)");
            expectPathMatches<D>(grid, reference, start, goal, "A*");
            expectPathMatches<D>(grid, fast, start, goal, "JPS");
            EXPECT_EQ(expandJumpPoints<D>(jps.jumpPoints()), fast.path);
            if constexpr (D == 2)
            {
                const SearchResult<D> plus = precomputed.search(grid, start, goal);
                EXPECT_TRUE(plus.found());
                EXPECT_NEAR(plus.cost, reference.cost, 1e-9);
                EXPECT_EQ(plus.expanded, fast.expanded);
                EXPECT_EQ(precomputed.jumpPoints(), jps.jumpPoints());
                expectPathMatches<D>(grid, plus, start, goal, "JPS (precomputed jumps)");
            }
            const SearchResult<D> scanned = cellByCell.search(grid, start, goal);
            EXPECT_NEAR(scanned.cost, reference.cost, 1e-9);
            expectPathMatches<D>(grid, scanned, start, goal, "JPS (cell by cell)");
            if constexpr (D == 2)
            {
                EXPECT_EQ(scanned.expanded, fast.expanded);
                EXPECT_EQ(cellByCell.jumpPoints(), jps.jumpPoints());
            }
        }
        return found;
    }

    /// For the tests of searchers over grids changed between rounds: `queries` random free
    /// start/goal pairs, the searcher's status, cost and path against A*'s; returns how many had
    /// a path.
    template <int D>
    int compareAfterChange(JumpPointSearch<D> &jps, AStar<D> &astar, const OccupancyGrid<D> &grid, int queries, std::mt19937 &rng,
                           int round)
    {
        const auto cells = test::freeCells(grid);
        std::uniform_int_distribution<std::size_t> pickFree(0, cells.size() - 1);
        int compared = 0;
        for (int q = 0; q < queries; ++q)
        {
            const auto start = cells[pickFree(rng)];
            const auto goal = cells[pickFree(rng)];
            const SearchResult<D> reference = astar.search(grid, start, goal);
            const SearchResult<D> fast = jps.search(grid, start, goal);
            EXPECT_EQ(fast.status, reference.status) << "round " << round << " query " << q;
            if (fast.status != reference.status || !reference.found())
                continue;
            ++compared;
            EXPECT_NEAR(fast.cost, reference.cost, 1e-9) << "round " << round << " query " << q;
            std::string reason;
            EXPECT_TRUE(pathValid<D>(grid, fast.path, &reason)) << reason;
        }
        return compared;
    }
}  // namespace

TEST(JpsDifferential, RandomGrids2D)
{
    const std::array<std::array<int, 2>, 3> sizes{{{37, 29}, {130, 21}, {64, 64}}};
    int found = 0;
    for (int seed = 0; seed < 60; ++seed)
        for (const double density : {0.0, 0.05, 0.15, 0.25, 0.35, 0.45})
        {
            std::mt19937 rng(seed * 100 + static_cast<int>(density * 100));
            const auto &dims = sizes[seed % sizes.size()];
            const OccupancyGrid<2> grid = test::randomGrid<2>(dims, density, rng);
            found += compareOnGrid<2>(grid, 12, rng, seed % 10 == 0,
                                      "seed " + std::to_string(seed) + " density " + std::to_string(density));
        }
    EXPECT_GT(found, 2000);
}

TEST(JpsDifferential, CorridorGrids2D)
{
    int found = 0;
    for (int seed = 0; seed < 40; ++seed)
    {
        std::mt19937 rng(seed);
        const OccupancyGrid<2> grid = test::corridorGrid<2>({70 + seed, 31}, 1 + seed % 4, rng);
        found += compareOnGrid<2>(grid, 20, rng, false, "corridor seed " + std::to_string(seed));
    }
    EXPECT_GT(found, 300);
}

TEST(JpsDifferential, RandomGrids3D)
{
    const std::array<std::array<int, 3>, 3> sizes{{{13, 11, 9}, {70, 7, 6}, {16, 16, 16}}};
    int found = 0;
    for (int seed = 0; seed < 40; ++seed)
        for (const double density : {0.0, 0.05, 0.15, 0.25, 0.35, 0.45})
        {
            std::mt19937 rng(seed * 100 + static_cast<int>(density * 100) + 7);
            const auto &dims = sizes[seed % sizes.size()];
            const OccupancyGrid<3> grid = test::randomGrid<3>(dims, density, rng);
            found += compareOnGrid<3>(grid, 10, rng, seed % 10 == 0,
                                      "seed " + std::to_string(seed) + " density " + std::to_string(density));
        }
    EXPECT_GT(found, 1000);
}

TEST(JpsDifferential, CorridorGrids3D)
{
    int found = 0;
    for (int seed = 0; seed < 30; ++seed)
    {
        std::mt19937 rng(seed + 1000);
        const OccupancyGrid<3> grid = test::corridorGrid<3>({9 + seed % 7, 15, 8}, 1 + seed % 3, rng);
        found += compareOnGrid<3>(grid, 15, rng, false, "corridor seed " + std::to_string(seed));
    }
    EXPECT_GT(found, 100);
}

TEST(JpsDifferential, StructuredObstacles3D)
{
    // Boxes and slabs rather than noise: long free runs next to flat walls, where 3D forced
    // neighbours of face, edge and corner moves all occur.
    int found = 0;
    for (int seed = 0; seed < 40; ++seed)
    {
        std::mt19937 rng(seed + 5000);
        OccupancyGrid<3> grid({24, 20, 16}, 1.0, Eigen::Vector3d::Zero());
        std::uniform_int_distribution<int> coord(0, 23);
        std::uniform_int_distribution<int> extent(0, 6);
        for (int b = 0; b < 12; ++b)
        {
            std::array<int, 3> lo{coord(rng) % 24, coord(rng) % 20, coord(rng) % 16};
            std::array<int, 3> hi{lo[0] + extent(rng), lo[1] + extent(rng), lo[2] + extent(rng)};
            hi[b % 3] = lo[b % 3];
            grid.fillBox(lo, hi);
        }
        found += compareOnGrid<3>(grid, 15, rng, false, "boxes seed " + std::to_string(seed));
    }
    EXPECT_GT(found, 400);
}

TEST(JpsDifferential, PrecomputedJumpsFollowGridChanges)
{
    // One searcher over grids whose contents change between queries (and a grid of another
    // size): its tables must be rebuilt, never reused stale.
    std::mt19937 rng(7);
    JumpPointSearch<2> precomputed({true, JumpScan::Tables});
    EXPECT_EQ(precomputed.options().scan, JumpScan::Tables);
    AStar<2> astar;
    OccupancyGrid<2> grid = test::randomGrid<2>({48, 40}, 0.2, rng);
    int compared = 0;
    for (int round = 0; round < 30; ++round)
    {
        if (round == 20)
            grid = test::randomGrid<2>({33, 70}, 0.25, rng);
        // Block a few free cells (and so change the words) before each round.
        auto cells = test::freeCells(grid);
        std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
        for (int k = 0; k < 5; ++k)
            grid.setOccupied(cells[pick(rng)]);
        compared += compareAfterChange<2>(precomputed, astar, grid, 10, rng, round);
    }
    EXPECT_GT(compared, 150);
}

TEST(JpsDifferential, SwappedCopiesFollowGridChanges3D)
{
    // One 3D searcher over a grid changed between rounds (cell writes, a box, a copy assigned
    // over it, a grid of another size): the swapped copies must follow, never be reused stale.
    std::mt19937 rng(11);
    JumpPointSearch<3> jps;
    AStar<3> astar;
    OccupancyGrid<3> grid = test::randomGrid<3>({20, 17, 12}, 0.2, rng);
    const OccupancyGrid<3> other = test::randomGrid<3>({20, 17, 12}, 0.3, rng);
    int compared = 0;
    for (int round = 0; round < 24; ++round)
    {
        if (round == 8)
            grid = other;
        else if (round == 16)
            grid = test::randomGrid<3>({13, 22, 9}, 0.25, rng);
        auto cells = test::freeCells(grid);
        std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
        if (round % 4 == 3)
        {
            const auto corner = cells[pick(rng)];
            grid.fillBox(corner, {corner[0] + 2, corner[1] + 2, corner[2] + 2});
        }
        else
        {
            // Block some free cells and free as many random ones, so routes open and close.
            std::uniform_int_distribution<int> coordinate(0, 1 << 20);
            for (int k = 0; k < 60; ++k)
            {
                grid.setOccupied(cells[pick(rng)]);
                const auto dims = grid.dims();
                grid.setOccupied({coordinate(rng) % dims[0], coordinate(rng) % dims[1], coordinate(rng) % dims[2]}, false);
            }
        }
        compared += compareAfterChange<3>(jps, astar, grid, 8, rng, round);
    }
    EXPECT_GT(compared, 100);
}

TEST(JpsDifferential, PrecomputedJumpsAre2DOnly)
{
    JumpPointSearch<3> jps;
    EXPECT_THROW(jps.setOptions({false, JumpScan::Tables}), InvalidArgument);
    EXPECT_EQ(jps.options().scan, JumpScan::Words);  // unchanged by the refused setting
    EXPECT_THROW(JumpPointSearch<3>({false, JumpScan::Tables}), InvalidArgument);
    EXPECT_NO_THROW(jps.setOptions({false, JumpScan::Cells}));
}

TEST(JpsDifferential, WeightedHeuristicStaysWithinItsBound)
{
    // With weight w the searches order by g + w h: every path found is valid and costs between
    // the optimum (A* with w = 1) and w times it; one exists exactly when the optimal search finds
    // one. On open 3D grids the weighted JPS expands fewer jump points in total.
    const auto check = [](auto dimension) {
        constexpr int D = decltype(dimension)::value;
        std::mt19937 rng(D * 31 + 5);
        AStar<D> optimal, weightedAStar;
        JumpPointSearch<D> weightedJps;
        std::size_t expandedOptimal = 0, expandedWeighted = 0;
        int compared = 0;
        for (int g = 0; g < 60; ++g)
        {
            std::array<int, D> dims;
            dims.fill(D == 2 ? 48 : 14);
            const OccupancyGrid<D> grid = test::randomGrid<D>(dims, 0.05 * (g % 7), rng);
            const auto cells = test::freeCells(grid);
            if (cells.size() < 2)
                continue;
            std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
            for (int q = 0; q < 8; ++q)
            {
                const auto start = cells[pick(rng)], goal = cells[pick(rng)];
                const SearchResult<D> best = optimal.search(grid, start, goal);
                JumpPointSearch<D> plain;
                expandedOptimal += plain.search(grid, start, goal).expanded;
                for (const double w : {1.1, 1.5, 3.0})
                {
                    SearchOptions options;
                    options.heuristicWeight = w;
                    for (const SearchResult<D> &result :
                         {weightedAStar.search(grid, start, goal, options), weightedJps.search(grid, start, goal, options)})
                    {
                        ASSERT_EQ(result.found(), best.found()) << "w " << w << " grid " << g;
                        if (!best.found())
                            continue;
                        expectPathMatches<D>(grid, result, start, goal, "weighted");
                        EXPECT_GE(result.cost, best.cost - 1e-9);
                        EXPECT_LE(result.cost, w * best.cost + 1e-9) << "w " << w << " grid " << g;
                        ++compared;
                    }
                    if (w == 1.5)
                        expandedWeighted += weightedJps.search(grid, start, goal, options).expanded;
                }
            }
        }
        EXPECT_GT(compared, 1000);
        if constexpr (D == 3)
        {
            EXPECT_LT(expandedWeighted, expandedOptimal);
        }
    };
    check(std::integral_constant<int, 2>{});
    check(std::integral_constant<int, 3>{});
}

TEST(JpsDifferential, HeuristicWeightBelowOneIsRefused)
{
    const OccupancyGrid<3> grid({8, 8, 8}, 1.0, OccupancyGrid<3>::Vector::Zero());
    for (const double w : {0.99, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    {
        SearchOptions options;
        options.heuristicWeight = w;
        EXPECT_THROW(JumpPointSearch<3>().search(grid, {0, 0, 0}, {7, 7, 7}, options), InvalidArgument) << w;
        EXPECT_THROW(AStar<3>().search(grid, {0, 0, 0}, {7, 7, 7}, options), InvalidArgument) << w;
    }
}
