#pragma once
// Readers for the Moving AI path-finding benchmarks (movingai.com/benchmarks): 2D grid maps
// (.map) with their scenario files (.map.scen), and the 3D Warframe voxel maps (.3dmap) with
// theirs (.3dmap.3dscen). The optimal lengths in the scenario files are the reference the grid
// planners are checked against.
//
// Like the point cloud readers, these never return partial data: a malformed, truncated or
// inconsistent file throws ParseError with the file name and the 1-based line, saying what was
// expected and what was found.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aoctomap
{
    /// Largest grid edge accepted on any axis (2^20 cells). Real benchmark maps are at most a few
    /// thousand cells wide; the limit keeps a corrupt header from sizing anything absurd and keeps
    /// every linear cell index inside 64 bits.
    inline constexpr int kMovingAiMaxGridSize = 1 << 20;

    /// A Moving AI 2D map. (0, 0) is the upper-left corner, x is the column and y the row, as in
    /// the .map text and the .scen coordinates.
    ///
    /// Terrain: '.', 'G' (ground) and 'S' (swamp) are passable; '@', 'O' (out of bounds), 'T'
    /// (trees) and 'W' (water) are blocked. Moving AI's format page lets an agent on ground enter
    /// swamp but not water; a binary grid has no terrain transitions, so swamp counts as passable
    /// and water as blocked, which is what a ground agent sees. The staged maps use only '.', '@'
    /// and 'T', so the choice for 'S' and 'W' does not affect them.
    struct GridMap2D
    {
        int width = 0;
        int height = 0;
        /// Row-major, index y * width + x, 1 = blocked.
        std::vector<std::uint8_t> blocked;

        bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }

        /// Cells outside the map count as blocked, so a search can ask about neighbours of border
        /// cells without a separate bounds check.
        bool isBlocked(int x, int y) const
        {
            return !inside(x, y) ||
                   blocked[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] != 0;
        }

        std::size_t passableCount() const;
    };

    /// One problem of a .map.scen file.
    struct Scenario2D
    {
        int bucket = 0;
        /// The map field as written (a bare name or a path such as "maps/dao/arena.map"); only a
        /// label, the scenario file sits next to its map.
        std::string map;
        int mapWidth = 0;
        int mapHeight = 0;
        int startX = 0;
        int startY = 0;
        int goalX = 0;
        int goalY = 0;
        double optimalLength = 0.0;
        /// How far a correct optimal cost may lie from optimalLength; see scenarioTolerance().
        double tolerance = 0.0;
    };

    /// A Moving AI 3D voxel map: a grid size and the list of blocked voxels; every voxel not
    /// listed is free. The list stays sparse (the Warframe maps block well under 1% of their
    /// volume), with a sorted index for lookups.
    struct VoxelMap3D
    {
        int sizeX = 0;
        int sizeY = 0;
        int sizeZ = 0;
        /// The blocked voxels in file order, each (x, y, z).
        std::vector<std::array<int, 3>> blockedVoxels;

        bool inside(int x, int y, int z) const { return x >= 0 && y >= 0 && z >= 0 && x < sizeX && y < sizeY && z < sizeZ; }

        /// Voxels outside the grid count as blocked, like GridMap2D::isBlocked(). O(log n).
        bool isBlocked(int x, int y, int z) const;

        /// Number of distinct blocked voxels (a voxel listed twice counts once).
        std::size_t blockedCount() const { return index_.size(); }

        /// Rebuilds the lookup index from blockedVoxels. The readers call it; call it again after
        /// changing blockedVoxels or the size by hand. Throws InvalidArgument if a voxel lies
        /// outside the grid or the size is out of range.
        void rebuildIndex();

    private:
        std::uint64_t key(int x, int y, int z) const;

        /// Sorted, distinct linear keys (z * sizeY + y) * sizeX + x of the blocked voxels.
        std::vector<std::uint64_t> index_;
    };

    /// One problem of a .3dmap.3dscen file.
    struct Scenario3D
    {
        /// The map file name from line 2 of the file.
        std::string map;
        int startX = 0;
        int startY = 0;
        int startZ = 0;
        int goalX = 0;
        int goalY = 0;
        int goalZ = 0;
        double optimalLength = 0.0;
        /// optimalLength divided by the 3D octile distance, as printed (3 decimals).
        double ratio = 0.0;
        /// How far a correct optimal cost may lie from optimalLength; see scenarioTolerance().
        double tolerance = 0.0;
    };

    GridMap2D readMovingAiMap(const std::string &path);
    /// Parse .map text already in memory; `name` is used in error messages.
    GridMap2D parseMovingAiMap(std::string_view text, const std::string &name);

    std::vector<Scenario2D> readMovingAiScenarios(const std::string &path);
    std::vector<Scenario2D> parseMovingAiScenarios(std::string_view text, const std::string &name);

    VoxelMap3D readMovingAi3dMap(const std::string &path);
    VoxelMap3D parseMovingAi3dMap(std::string_view text, const std::string &name);

    std::vector<Scenario3D> readMovingAi3dScenarios(const std::string &path);
    std::vector<Scenario3D> parseMovingAi3dScenarios(std::string_view text, const std::string &name);

    /// Tolerance for comparing a computed optimal cost with a printed optimal length:
    /// 0.6 units in the last printed digit plus 1e-8 * length.
    ///
    /// The last digit comes from the token text. With a decimal point it is the last decimal
    /// ("244.95" -> 0.006, "1012.34" -> 0.006, "3.41421356" -> 6e-9); an exponent shifts it
    /// ("1.23457e+06" -> 6). A token without a decimal point can only come from the older files,
    /// which print 6 significant digits and drop trailing zeros (the 2- and 8-decimal files print
    /// "6.00" and "6.00000000"), so "6" means 6.00000 and gets 6e-6; reading it as "0.6 units of
    /// the ones digit" would accept 1.41421 for "2", exactly the error corner cutting makes.
    /// The relative part covers the 8-decimal files, whose values run up to 3e-7 below the exact
    /// cost (computed as if sqrt(2) were 1.41421356).
    ///
    /// Throws InvalidArgument if the token is not a number.
    double scenarioTolerance(std::string_view lengthToken, double length);
}  // namespace aoctomap
