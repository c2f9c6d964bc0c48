#include "aoctomap/io/movingai.h"

#include "aoctomap/error.h"
#include "text_scanner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace aoctomap
{
    namespace
    {
        using io_detail::LineScanner;
        using io_detail::quote;

        constexpr std::int64_t kMaxSize = kMovingAiMaxGridSize;

        /// For errors found at the end of the text, where no line is current: the last line read,
        /// or line 1 for an empty text.
        [[noreturn]] void failAtEnd(const LineScanner &lines, const std::string &message)
        {
            throw ParseError(lines.file(), ParseError::Unit::Line, std::max<std::size_t>(lines.lineNumber(), 1), message);
        }

        std::int64_t intField(const LineScanner &lines, std::string_view token, const std::string &what)
        {
            std::int64_t value = 0;
            if (!io_detail::parseInt(token, value))
                lines.fail(what + ": expected an integer, found " + quote(token));
            return value;
        }

        std::int64_t intFieldInRange(const LineScanner &lines, std::string_view token, const std::string &what, std::int64_t lo,
                                     std::int64_t hi)
        {
            const std::int64_t value = intField(lines, token, what);
            if (value < lo || value > hi)
                lines.fail(what + ": expected an integer between " + std::to_string(lo) + " and " + std::to_string(hi) +
                           ", found " + quote(token));
            return value;
        }

        /// Optimal lengths and ratios: finite and not negative (from_chars accepts "nan" and "inf").
        double nonNegativeField(const LineScanner &lines, std::string_view token, const std::string &what)
        {
            double value = 0.0;
            if (!io_detail::parseDouble(token, value))
                lines.fail(what + ": expected a number, found " + quote(token));
            if (!std::isfinite(value) || value < 0.0)
                lines.fail(what + ": expected a finite number >= 0, found " + quote(token));
            return value;
        }

        std::string describeChar(char c)
        {
            const auto byte = static_cast<unsigned char>(c);
            if (byte >= 32 && byte < 127)
                return quote(std::string_view(&c, 1));
            char hex[8];
            std::snprintf(hex, sizeof(hex), "0x%02X", static_cast<unsigned>(byte));
            return std::string("byte ") + hex;
        }

        /// Cell value for a terrain character: 0 passable, 1 blocked, -1 not a terrain.
        int terrain(char c)
        {
            switch (c)
            {
            case '.':
            case 'G':
            case 'S':
                return 0;
            case '@':
            case 'O':
            case 'T':
            case 'W':
                return 1;
            default:
                return -1;
            }
        }

        const char *const kMapHeaderHint = "'type octile', 'height <H>', 'width <W>' or 'map'";
    }  // namespace

    std::size_t GridMap2D::passableCount() const
    {
        return static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), std::uint8_t{0}));
    }

    std::uint64_t VoxelMap3D::key(int x, int y, int z) const
    {
        return (static_cast<std::uint64_t>(z) * static_cast<std::uint64_t>(sizeY) + static_cast<std::uint64_t>(y)) *
                   static_cast<std::uint64_t>(sizeX) +
               static_cast<std::uint64_t>(x);
    }

    bool VoxelMap3D::isBlocked(int x, int y, int z) const
    {
        if (!inside(x, y, z))
            return true;
        return std::binary_search(index_.begin(), index_.end(), key(x, y, z));
    }

    void VoxelMap3D::rebuildIndex()
    {
        for (int size : {sizeX, sizeY, sizeZ})
            if (size < 1 || size > kMovingAiMaxGridSize)
                throw InvalidArgument("VoxelMap3D: grid size " + std::to_string(sizeX) + " x " + std::to_string(sizeY) + " x " +
                                      std::to_string(sizeZ) + " is outside 1.." + std::to_string(kMovingAiMaxGridSize) +
                                      " per axis");
        std::vector<std::uint64_t> keys;
        keys.reserve(blockedVoxels.size());
        for (const auto &v : blockedVoxels)
        {
            if (!inside(v[0], v[1], v[2]))
                throw InvalidArgument("VoxelMap3D: voxel (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
                                      std::to_string(v[2]) + ") outside the grid");
            keys.push_back(key(v[0], v[1], v[2]));
        }
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        index_ = std::move(keys);
    }

    double scenarioTolerance(std::string_view lengthToken, double length)
    {
        double value = 0.0;
        if (!io_detail::parseDouble(lengthToken, value) || !std::isfinite(value))
            throw InvalidArgument("scenarioTolerance: " + quote(lengthToken) + " is not a finite number");

        const std::size_t e = lengthToken.find_first_of("eE");
        const std::string_view mantissa = lengthToken.substr(0, e);
        std::int64_t exponent = 0;
        if (e != std::string_view::npos && !io_detail::parseInt(lengthToken.substr(e + 1), exponent))
            throw InvalidArgument("scenarioTolerance: " + quote(lengthToken) + " has a malformed exponent");

        // Power of ten of the last printed digit.
        std::int64_t last = 0;
        const std::size_t dot = mantissa.find('.');
        if (dot != std::string_view::npos)
        {
            last = exponent - static_cast<std::int64_t>(mantissa.size() - dot - 1);
        }
        else if (e != std::string_view::npos)
        {
            // "%g" drops the point together with the trailing zeros: "1e+06" is 1.00000e+06.
            last = exponent - 5;
        }
        else
        {
            // Only the 6-significant-digit files print integers without a point ("6" = 6.00000);
            // an integer of more than 6 digits would be exact to its last digit.
            std::int64_t digits = 0;
            bool leading = true;
            for (char c : mantissa)
            {
                if (c < '0' || c > '9' || (leading && c == '0'))
                    continue;
                leading = false;
                ++digits;
            }
            last = std::min<std::int64_t>(0, std::max<std::int64_t>(digits, 1) - 6);
        }
        return 0.6 * std::pow(10.0, static_cast<double>(last)) + 1e-8 * std::abs(length);
    }

    GridMap2D parseMovingAiMap(std::string_view text, const std::string &name)
    {
        LineScanner lines(text, name);
        std::string_view line;
        std::vector<std::string_view> words;

        bool haveType = false;
        std::int64_t height = 0;
        std::int64_t width = 0;
        bool haveGrid = false;
        while (lines.next(line))
        {
            io_detail::splitWords(line, words);
            if (words.empty())
                continue;
            const std::string_view keyword = words[0];
            if (keyword == "map")
            {
                if (words.size() != 1)
                    lines.fail("expected 'map' alone on its line, found " + quote(line));
                if (!haveType)
                    lines.fail("header has no 'type octile' line before 'map'");
                if (height == 0)
                    lines.fail("header has no 'height <H>' line before 'map'");
                if (width == 0)
                    lines.fail("header has no 'width <W>' line before 'map'");
                haveGrid = true;
                break;
            }
            if (keyword == "type")
            {
                if (haveType)
                    lines.fail("second 'type' line in the header");
                if (words.size() != 2 || words[1] != "octile")
                    lines.fail("expected 'type octile', found " + quote(line));
                haveType = true;
            }
            else if (keyword == "height" || keyword == "width")
            {
                const std::string key(keyword);
                std::int64_t &value = keyword == "height" ? height : width;
                if (value != 0)
                    lines.fail("second '" + key + "' line in the header");
                if (words.size() != 2)
                    lines.fail("expected '" + key + " <number>', found " + quote(line));
                value = intFieldInRange(lines, words[1], key, 1, kMaxSize);
            }
            else
            {
                lines.fail(std::string("expected a header line (") + kMapHeaderHint + "), found " + quote(line));
            }
        }
        if (!haveGrid)
            failAtEnd(lines, lines.lineNumber() == 0
                                 ? std::string("file is empty, expected a Moving AI map starting with 'type octile'")
                                 : std::string("file ends before the 'map' line that starts the grid"));

        GridMap2D map;
        map.width = static_cast<int>(width);
        map.height = static_cast<int>(height);
        const auto cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        // A header may claim far more cells than the text holds; such a file fails below, and
        // capping the reservation at the text size keeps it from allocating for cells it lacks.
        map.blocked.reserve(std::min(cells, text.size()));
        for (std::int64_t row = 1; row <= height; ++row)
        {
            if (!lines.next(line))
                failAtEnd(lines, "file ends after " + std::to_string(row - 1) + " of " + std::to_string(height) + " rows");
            if (static_cast<std::int64_t>(line.size()) != width)
                lines.fail("row " + std::to_string(row) + " has " + std::to_string(line.size()) + " cells, expected width " +
                           std::to_string(width));
            for (std::size_t x = 0; x < line.size(); ++x)
            {
                const int cell = terrain(line[x]);
                if (cell < 0)
                    lines.fail("row " + std::to_string(row) + ", column " + std::to_string(x + 1) + ": unexpected character " +
                               describeChar(line[x]) + ", expected '.', 'G' or 'S' (passable) or '@', 'O', 'T' or 'W' (blocked)");
                map.blocked.push_back(static_cast<std::uint8_t>(cell));
            }
        }
        while (lines.next(line))
        {
            io_detail::splitWords(line, words);
            if (!words.empty())
                lines.fail("expected the end of the file after row " + std::to_string(height) + " (the map's height), found " +
                           quote(line));
        }
        return map;
    }

    GridMap2D readMovingAiMap(const std::string &path)
    {
        return parseMovingAiMap(io_detail::readFile(path), path);
    }

    std::vector<Scenario2D> parseMovingAiScenarios(std::string_view text, const std::string &name)
    {
        LineScanner lines(text, name);
        std::string_view line;
        std::vector<std::string_view> words;
        std::vector<Scenario2D> scenarios;

        bool first = true;
        while (lines.next(line))
        {
            io_detail::splitWords(line, words);
            if (words.empty())
                continue;
            if (first)
            {
                first = false;
                if (words[0] == "version")
                {
                    if (words.size() != 2 || (words[1] != "1" && words[1] != "1.0"))
                        lines.fail("expected 'version 1' or 'version 1.0', found " + quote(line));
                    continue;
                }
                // Files from before the version line start directly with a problem; anything
                // else is not a scenario file.
                if (words.size() != 9)
                    lines.fail("expected the header 'version 1', found " + quote(line));
            }
            if (words.size() != 9)
                lines.fail("expected 9 fields, found " + std::to_string(words.size()) +
                           " (bucket, map, map width, map height, start x, start y, goal x, goal y, "
                           "optimal length)");

            Scenario2D s;
            s.bucket = static_cast<int>(intFieldInRange(lines, words[0], "bucket", 0, std::numeric_limits<int>::max()));
            s.map = std::string(words[1]);
            s.mapWidth = static_cast<int>(intFieldInRange(lines, words[2], "map width", 1, kMaxSize));
            s.mapHeight = static_cast<int>(intFieldInRange(lines, words[3], "map height", 1, kMaxSize));
            const std::int64_t sx = intField(lines, words[4], "start x");
            const std::int64_t sy = intField(lines, words[5], "start y");
            const std::int64_t gx = intField(lines, words[6], "goal x");
            const std::int64_t gy = intField(lines, words[7], "goal y");
            const auto checkInside = [&](const char *what, std::int64_t x, std::int64_t y) {
                if (x < 0 || y < 0 || x >= s.mapWidth || y >= s.mapHeight)
                    lines.fail(std::string(what) + " (" + std::to_string(x) + ", " + std::to_string(y) + ") lies outside the " +
                               std::to_string(s.mapWidth) + " x " + std::to_string(s.mapHeight) + " map");
            };
            checkInside("start", sx, sy);
            checkInside("goal", gx, gy);
            s.startX = static_cast<int>(sx);
            s.startY = static_cast<int>(sy);
            s.goalX = static_cast<int>(gx);
            s.goalY = static_cast<int>(gy);
            s.optimalLength = nonNegativeField(lines, words[8], "optimal length");
            s.tolerance = scenarioTolerance(words[8], s.optimalLength);
            scenarios.push_back(std::move(s));
        }
        if (first)
            failAtEnd(lines, "file is empty, expected 'version 1' followed by problems");
        return scenarios;
    }

    std::vector<Scenario2D> readMovingAiScenarios(const std::string &path)
    {
        return parseMovingAiScenarios(io_detail::readFile(path), path);
    }

    VoxelMap3D parseMovingAi3dMap(std::string_view text, const std::string &name)
    {
        LineScanner lines(text, name);
        std::string_view line;
        std::vector<std::string_view> words;
        VoxelMap3D map;

        bool haveHeader = false;
        while (lines.next(line))
        {
            io_detail::splitWords(line, words);
            if (words.empty())
                continue;
            if (!haveHeader)
            {
                if (words.size() != 4 || words[0] != "voxel")
                    lines.fail("expected the header 'voxel <X> <Y> <Z>', found " + quote(line));
                const std::int64_t x = intField(lines, words[1], "grid size x");
                const std::int64_t y = intField(lines, words[2], "grid size y");
                const std::int64_t z = intField(lines, words[3], "grid size z");
                for (std::int64_t size : {x, y, z})
                    if (size < 1 || size > kMaxSize)
                        lines.fail("grid size must be between 1 and " + std::to_string(kMaxSize) + " voxels per axis, found " +
                                   std::to_string(x) + " x " + std::to_string(y) + " x " + std::to_string(z));
                map.sizeX = static_cast<int>(x);
                map.sizeY = static_cast<int>(y);
                map.sizeZ = static_cast<int>(z);
                haveHeader = true;
                continue;
            }
            if (words.size() != 3)
                lines.fail("expected a blocked voxel 'x y z', found " + std::to_string(words.size()) + " fields in " +
                           quote(line));
            const std::int64_t x = intField(lines, words[0], "voxel x");
            const std::int64_t y = intField(lines, words[1], "voxel y");
            const std::int64_t z = intField(lines, words[2], "voxel z");
            if (x < 0 || y < 0 || z < 0 || x >= map.sizeX || y >= map.sizeY || z >= map.sizeZ)
                lines.fail("voxel (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
                           ") outside the " + std::to_string(map.sizeX) + " x " + std::to_string(map.sizeY) + " x " +
                           std::to_string(map.sizeZ) + " grid");
            map.blockedVoxels.push_back({static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)});
        }
        if (!haveHeader)
            failAtEnd(lines, "file is empty, expected the header 'voxel <X> <Y> <Z>'");
        map.rebuildIndex();
        return map;
    }

    VoxelMap3D readMovingAi3dMap(const std::string &path)
    {
        return parseMovingAi3dMap(io_detail::readFile(path), path);
    }

    std::vector<Scenario3D> parseMovingAi3dScenarios(std::string_view text, const std::string &name)
    {
        LineScanner lines(text, name);
        std::string_view line;
        std::vector<std::string_view> words;
        std::vector<Scenario3D> scenarios;

        enum class Expect
        {
            Version,
            MapName,
            Problem
        } expect = Expect::Version;
        std::string mapName;
        while (lines.next(line))
        {
            io_detail::splitWords(line, words);
            if (words.empty())
                continue;
            if (expect == Expect::Version)
            {
                if (words.size() != 2 || words[0] != "version" || (words[1] != "1" && words[1] != "1.0"))
                    lines.fail("expected 'version 1', found " + quote(line));
                expect = Expect::MapName;
                continue;
            }
            if (expect == Expect::MapName)
            {
                // A problem line here means the name line is missing; taking it as the name would
                // silently drop that problem.
                if (words.size() != 1)
                    lines.fail("expected the map file name after the version line, found " + std::to_string(words.size()) +
                               " fields in " + quote(line));
                mapName = std::string(words[0]);
                expect = Expect::Problem;
                continue;
            }
            if (words.size() != 8)
                lines.fail("expected 8 fields, found " + std::to_string(words.size()) +
                           " (start x, start y, start z, goal x, goal y, goal z, optimal length, ratio)");

            static const char *const kCoordinateNames[6] = {"start x", "start y", "start z", "goal x", "goal y", "goal z"};
            int coordinates[6];
            for (int i = 0; i < 6; ++i)
                coordinates[i] = static_cast<int>(
                    intFieldInRange(lines, words[static_cast<std::size_t>(i)], kCoordinateNames[i], 0, kMaxSize - 1));

            Scenario3D s;
            s.map = mapName;
            s.startX = coordinates[0];
            s.startY = coordinates[1];
            s.startZ = coordinates[2];
            s.goalX = coordinates[3];
            s.goalY = coordinates[4];
            s.goalZ = coordinates[5];
            s.optimalLength = nonNegativeField(lines, words[6], "optimal length");
            s.ratio = nonNegativeField(lines, words[7], "ratio");
            s.tolerance = scenarioTolerance(words[6], s.optimalLength);
            scenarios.push_back(std::move(s));
        }
        if (expect == Expect::Version)
            failAtEnd(lines, "file is empty, expected 'version 1'");
        if (expect == Expect::MapName)
            failAtEnd(lines, "file ends before the map file name line");
        return scenarios;
    }

    std::vector<Scenario3D> readMovingAi3dScenarios(const std::string &path)
    {
        return parseMovingAi3dScenarios(io_detail::readFile(path), path);
    }
}  // namespace aoctomap
