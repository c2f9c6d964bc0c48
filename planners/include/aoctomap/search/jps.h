#pragma once
// Jump Point Search (Harabor & Grastien 2011) on OccupancyGrid<D>, D = 2 or 3, under the move
// rules of grid_search.h. Optimal: the tests check its cost against A* on random and corridor
// grids (2D and 3D, every setting below) and against the Moving AI optimal lengths.
//
// - One implementation for both dimensions. Which successors a node keeps follows one rule
//   derived for the box rule (see planners/src/search/jps_rules.h): in 2D it reduces to the classic
//   no-corner-cutting rules (a straight move is forced to turn where the cell beside the parent is
//   blocked; diagonal moves have no forced neighbours), in 3D it gives the forced neighbours of
//   face, edge and corner moves.
// - Jumps are loops; a diagonal jump runs its sub-jumps (edge and face in 3D) at each step, with
//   the nesting bounded by D, never recursion on the path length.
// - Jumps along x test 64 cells per word (block-based jumping, Harabor & Grastien 2014); in 3D
//   the word test is a necessary condition for a forced neighbour, confirmed cell by cell. In 2D
//   vertical jumps do the same on a transposed copy of the grid, kept per searcher and rebuilt
//   when the grid's contentStamp() changes; in 3D jumps along y and z do the same on two swapped
//   copies (JumpScan).
// - In 3D, diagonal steps do not jump by default (JpsOptions::diagonalJumps).
// - A cell reached with equal cost from several directions keeps all of them and expands each, so
//   the tie between parents never loses the canonical path.
// - No allocation per node. In 2D the records (g, parent and the directions a cell was reached by,
//   24 bytes in one record so that a relaxation costs one cache miss) are an array sized to the
//   grid, reset lazily by a generation counter. In 3D they are a hash table keyed by cell that
//   grows with the cells a query touches and keeps its capacity across queries: JPS touches a few
//   thousand cells of a Warframe map's 89 million, and an array for all of them would make each
//   record a cache and TLB miss. The open list is a binary heap in a reused vector.
// - In 2D, jumps can be precomputed per grid (JumpScan::Tables, JPS+) for many queries on
//   one static grid. In 3D the successor sets are cached per occupancy pattern around a node,
//   so the cache grows with the patterns a map contains, not with the nodes searched.
//
// result.path is the full cell-by-cell path; jumpPoints() gives the turning points of the last
// path found (consecutive ones lie on one line of unit steps), and expandJumpPoints() turns such a
// list into cells.

#include "aoctomap/search/grid_search.h"

#include <memory>
#include <vector>

namespace aoctomap
{
    /// How a straight jump along y (and z in 3D) finds where it ends; jumps along x always scan
    /// the grid's rows 64 cells a word. Every choice finds a path of the same, optimal cost.
    enum class JumpScan
    {
        /// Word scans on copies of the grid with x and that axis swapped (in 3D two, each the
        /// grid's size in bits), rebuilt on the first search after the grid's contentStamp()
        /// changed. The default.
        Words,
        /// Cell by cell, no copies: cheaper for a grid redrawn before every search whose free
        /// space is narrow (the planner's polish corridor). In 3D a jump stops after 4 cells and
        /// leaves the rest to the open list: in open space most cell-by-cell jumps run to a far
        /// wall and find nothing, work the open list does only if the node's f comes up.
        Cells,
        /// 2D only (JPS+, Harabor & Grastien 2014): where every jump from every cell ends, tabled
        /// per grid contents (16 bytes a cell) on the first search of a grid whose contents
        /// changed, so a jump costs one read. For many queries on one static grid (the Moving AI
        /// benchmarks), not for grids redrawn between searches. Grids over 32767 cells a side are
        /// searched with Words instead.
        Tables
    };

    /// JPS's tuning. Both fields keep the search optimal; they trade memory and set-up for speed.
    template <int D>
    struct JpsOptions
    {
        /// Whether diagonal (edge and corner) steps jump, running their sub-jumps at every step,
        /// or stop after one step so that the cell reached becomes a node. Default true in 2D,
        /// false in 3D: in open 3D space a corner jump runs its edge jumps, each running face
        /// jumps, at every step, a cost cubic in the free extent that outweighs the nodes it saves.
        bool diagonalJumps = D == 2;
        JumpScan scan = JumpScan::Words;
    };

    /// Jump Point Search (Harabor & Grastien 2011) on `OccupancyGrid<D>`, under the move rules of
    /// grid_search.h.
    template <int D>
    class JumpPointSearch
    {
    public:
        using Cell = std::array<int, D>;

        ~JumpPointSearch();
        JumpPointSearch(JumpPointSearch &&) noexcept;
        JumpPointSearch &operator=(JumpPointSearch &&) noexcept;

        explicit JumpPointSearch(const JpsOptions<D> &options = {});
        /// Throws InvalidArgument for JumpScan::Tables in 3D. Caches built for the old settings
        /// are kept and reused when they apply again.
        void setOptions(const JpsOptions<D> &options);
        const JpsOptions<D> &options() const;

        SearchResult<D> search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                               const SearchOptions &options = {});
        /// Sizes the per-cell records (and, in 2D, the transposed copy) for grids like this one,
        /// so that the first search on them does not pay for it: for a planner's setup.
        void prepare(const OccupancyGrid<D> &grid);

        /// Start, jump points and goal of the last path found (empty when none was found).
        const std::vector<Cell> &jumpPoints() const;

    private:
        class Impl;
        std::unique_ptr<Impl> impl_;
    };

    /// One-shot JPS (allocates its workspace; use JumpPointSearch<D> for repeated queries).
    template <int D>
    SearchResult<D> jpsSearch(const OccupancyGrid<D> &grid, const std::array<int, D> &start, const std::array<int, D> &goal,
                              const SearchOptions &options = {});

    /// Cells between consecutive waypoints that lie on lines of unit steps (as jump points do),
    /// both ends included. Throws InvalidArgument when two waypoints are not on such a line.
    template <int D>
    std::vector<std::array<int, D>> expandJumpPoints(const std::vector<std::array<int, D>> &waypoints);

    extern template class JumpPointSearch<2>;
    extern template class JumpPointSearch<3>;
}  // namespace aoctomap
