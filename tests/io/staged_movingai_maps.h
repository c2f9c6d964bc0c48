#pragma once
// The staged Moving AI maps, with the numbers their SOURCES.md gives (dimensions, passable cells,
// problem counts), and which of them tests/data holds a copy of.

#include <cctype>
#include <cstddef>
#include <ostream>
#include <string>

namespace aoctomap::test
{
    struct Map2dCase
    {
        const char *family;
        const char *file;
        int width;
        int height;
        std::size_t passable;
        std::size_t problems;
        int minBucket;
        int maxBucket;
        int decimals;         ///< most decimals printed in the optimal lengths
        bool fixedPoint;      ///< every length has exactly `decimals` decimals (2- and 8-decimal files)
        bool inRepo = false;  ///< tests/data has a copy
    };

    inline const Map2dCase kMaps2d[] = {
        {"bg512", "AR0011SR.map", 512, 512, 120458, 1280, 0, 127, 2, true},
        {"bg512", "AR0012SR.map", 512, 512, 78614, 1280, 0, 127, 2, true},
        {"dao", "arena.map", 49, 49, 2054, 160, 0, 15, 5, false, true},
        {"dao", "arena2.map", 281, 209, 24311, 910, 0, 90, 8, true},
        {"dao", "den312d.map", 65, 81, 2445, 320, 0, 31, 5, false, true},
        {"dao", "lak303d.map", 194, 194, 14784, 1060, 0, 105, 5, false},
        {"dao", "ost003d.map", 194, 194, 13214, 846, 0, 84, 5, false},
        {"maze", "maze512-1-0.map", 512, 512, 131071, 12120, 0, 1211, 8, true},
        {"maze", "maze512-16-0.map", 512, 512, 246016, 8980, 1, 898, 5, false},
        {"maze", "maze512-32-9.map", 512, 512, 253792, 8010, 0, 800, 8, true, true},
        {"random", "random512-10-0.map", 512, 512, 235900, 1780, 0, 177, 8, true},
        {"random", "random512-25-0.map", 512, 512, 195313, 1840, 1, 184, 5, false},
        {"room", "32room_000.map", 512, 512, 240671, 1900, 1, 190, 5, false},
        {"room", "8room_000.map", 512, 512, 206642, 2140, 0, 213, 8, true},
        {"street", "Berlin_0_512.map", 512, 512, 196667, 1870, 0, 186, 8, true, true},
        {"street", "Boston_0_256.map", 256, 256, 47768, 950, 0, 94, 8, true, true},
        {"street", "Paris_1_256.map", 256, 256, 47240, 1090, 0, 108, 8, true},
    };

    struct Map3dCase
    {
        const char *file;
        int sizeX;
        int sizeY;
        int sizeZ;
        std::size_t blocked;
        bool inRepo = false;  ///< tests/data has a copy
    };

    inline const Map3dCase kMaps3d[] = {
        {"A1.3dmap", 896, 390, 255, 123236},  {"A2.3dmap", 896, 390, 255, 122818},  {"BC1.3dmap", 853, 245, 321, 222663},
        {"DA1.3dmap", 389, 313, 511, 140501}, {"EB1.3dmap", 445, 306, 617, 163948}, {"Simple.3dmap", 105, 132, 105, 512, true},
    };
    inline constexpr std::size_t kProblems3d = 10000;

    /// A map's file name as a test name: up to its first '.', other characters but letters and
    /// digits as '_'.
    inline std::string caseName(const char *file)
    {
        std::string name = file;
        name = name.substr(0, name.find('.'));
        for (char &c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)))
                c = '_';
        return name;
    }

    inline void PrintTo(const Map2dCase &c, std::ostream *os)
    {
        *os << c.family << "/" << c.file;
    }
    inline void PrintTo(const Map3dCase &c, std::ostream *os)
    {
        *os << c.file;
    }
}  // namespace aoctomap::test
