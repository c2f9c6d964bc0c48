// Seeded Perlin maps (docs/design.md section 7). The noise is improved Perlin noise (quintic fade,
// gradients picked by a seeded permutation table) summed over octaves; the rest is a jittered
// lattice, a quantile threshold and a nearest-free-spot search.

#include "aoctomap/scenes/perlin_map.h"

#include "aoctomap/error.h"

#include "option_check.h"
#include "seeded_random.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>

namespace aoctomap
{
    namespace
    {
        using scenes_detail::hashAt;
        using scenes_detail::SplitMix64;
        using scenes_detail::streamKey;

        // Candidate spots for start and goal lie on a grid of this step around the target. A power
        // of two keeps "target + i * step" a single rounding whatever the compiler fuses.
        constexpr double kSpotStep = 1.0 / 16.0;
        constexpr long long kStepsPerBand = 16;
        // Targets farther than this from the map are refused: the search works in integer steps.
        constexpr double kSpotReach = 1e6;

        // Beyond this, floor() of the scaled coordinates no longer fits the integer lattice math.
        constexpr double kMaxCoordinate = 1e15;

        // The gradient set of improved Perlin noise (the twelve edge directions of a cube, padded to
        // sixteen so a 4-bit hash picks one) seen in the plane z = 0: eight diagonals and eight
        // axis directions. Keeping the standard set keeps the maps comparable with other
        // implementations of the protocol.
        constexpr double kGradX[16] = {1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0};
        constexpr double kGradY[16] = {1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1};

        double fade(double t)
        {
            return t * t * t * (t * (t * 6 - 15) + 10);
        }

        double lerp(double t, double a, double b)
        {
            return a + t * (b - a);
        }

        double gradient(unsigned hash, double dx, double dy)
        {
            return kGradX[hash & 15] * dx + kGradY[hash & 15] * dy;
        }

        using scenes_detail::str;

        void check(bool ok, const std::string &name, const std::string &value, const std::string &expected)
        {
            scenes_detail::checkOption(ok, "PerlinMapOptions", name, value, expected);
        }

        void validate(const PerlinMapOptions &o)
        {
            check(std::isfinite(o.width) && o.width > 0, "width", str(o.width), "a finite value > 0 (metres)");
            check(std::isfinite(o.height) && o.height > 0, "height", str(o.height), "a finite value > 0 (metres)");
            check(o.width < kMaxCoordinate && o.height < kMaxCoordinate, "width/height", str(std::max(o.width, o.height)),
                  "less than 1e15 metres");
            check(o.points > 0 && o.points <= 100'000'000, "points", std::to_string(o.points), "1 <= points <= 100000000");
            check(std::isfinite(o.obstacleFraction) && o.obstacleFraction > 0 && o.obstacleFraction < 1, "obstacleFraction",
                  str(o.obstacleFraction), "0 < obstacleFraction < 1");
            // The lattice holds points / obstacleFraction sites; bound it so memory stays sane.
            check(static_cast<double>(o.points) / o.obstacleFraction <= 4e8, "points / obstacleFraction",
                  str(static_cast<double>(o.points) / o.obstacleFraction), "at most 4e8 lattice sites");
            check(std::isfinite(o.firstPeriod) && o.firstPeriod > 0, "firstPeriod", str(o.firstPeriod),
                  "a finite value > 0 (metres)");
            check(o.octaves >= 1 && o.octaves <= 16, "octaves", std::to_string(o.octaves), "1 <= octaves <= 16");
            check(std::isfinite(o.lacunarity) && o.lacunarity > 0, "lacunarity", str(o.lacunarity), "a finite value > 0");
            check(std::isfinite(o.persistence) && o.persistence > 0, "persistence", str(o.persistence), "a finite value > 0");
            check(std::isfinite(o.clearance) && o.clearance >= 0, "clearance", str(o.clearance), "a finite value >= 0 (metres)");
        }

        // Largest r >= 0 with r * r <= v.
        long long isqrtFloor(long long v)
        {
            if (v <= 0)
                return 0;
            auto r = static_cast<long long>(std::sqrt(static_cast<double>(v)));
            while (r * r > v)
                --r;
            while ((r + 1) * (r + 1) <= v)
                ++r;
            return r;
        }
    }  // namespace

    PerlinMap::PerlinMap(const PerlinMapOptions &options)
      : options_(options)
    {
        validate(options_);

        SplitMix64 rng(streamKey(options_.seed, 1));
        for (unsigned i = 0; i < 256; ++i)
            permutation_[i] = static_cast<std::uint8_t>(i);
        for (unsigned i = 255; i > 0; --i)
            std::swap(permutation_[i], permutation_[rng.below(i + 1)]);
        for (unsigned i = 0; i < 256; ++i)
            permutation_[256 + i] = permutation_[i];

        // Offsets up to the table's period put every octave on an unrelated patch of the noise.
        double period = options_.firstPeriod;
        double amplitude = 1;
        double amplitudeSum = 0;
        double finestPeriod = period;
        for (int o = 0; o < options_.octaves; ++o)
        {
            offsetX_.push_back(rng.uniform() * 256);
            offsetY_.push_back(rng.uniform() * 256);
            finestPeriod = std::min(finestPeriod, period);
            frequency_.push_back(1 / period);
            amplitude_.push_back(amplitude);
            amplitudeSum += amplitude;
            period /= options_.lacunarity;
            amplitude *= options_.persistence;
        }
        normalisation_ = 1 / amplitudeSum;
        // Offsets are below 256, so coordinates below this keep every octave's lattice coordinate
        // well inside the range where floor() and the integer conversion are exact.
        coordinateLimit_ = (kMaxCoordinate - 256) * std::min(1.0, finestPeriod);
        if (!(options_.width < coordinateLimit_ && options_.height < coordinateLimit_))
            throw InvalidArgument("PerlinMapOptions: width/height = " + str(std::max(options_.width, options_.height)) +
                                  " is out of range for a finest noise period of " + str(finestPeriod) +
                                  " m: expected less than " + str(coordinateLimit_));
        jitterKey_ = streamKey(options_.seed, 2);

        const double spacing =
            std::sqrt(options_.width * options_.height * options_.obstacleFraction / static_cast<double>(options_.points));
        columns_ = static_cast<std::size_t>(std::max(1.0, std::round(options_.width / spacing)));
        rows_ = static_cast<std::size_t>(std::max(1.0, std::round(options_.height / spacing)));
        cellWidth_ = options_.width / static_cast<double>(columns_);
        cellHeight_ = options_.height / static_cast<double>(rows_);

        const std::size_t sites = columns_ * rows_;
        std::vector<double> magnitude(sites);
        // Every site is independent of the others, so rows run in parallel with the same result.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows_), [&](const tbb::blocked_range<std::size_t> &range) {
            for (std::size_t row = range.begin(); row != range.end(); ++row)
                for (std::size_t column = 0; column < columns_; ++column)
                {
                    const Point3 p = site(column, row);
                    magnitude[row * columns_ + column] = std::abs(fractal(p.x(), p.y()));
                }
        });

        // k sites must end up strictly above the threshold: put it halfway between the largest
        // value that stays free and the smallest that becomes obstacle.
        const auto wanted = static_cast<std::size_t>(
            std::clamp(std::round(options_.obstacleFraction * static_cast<double>(sites)), 0.0, static_cast<double>(sites)));
        if (wanted == 0)
            threshold_ = *std::max_element(magnitude.begin(), magnitude.end());
        else if (wanted == sites)
            threshold_ = -1;
        else
        {
            std::vector<double> sorted = magnitude;
            const auto split = sorted.begin() + static_cast<std::ptrdiff_t>(sites - wanted);
            std::nth_element(sorted.begin(), split, sorted.end());
            const double lowestObstacle = *split;
            const double highestFree = *std::max_element(sorted.begin(), split);
            threshold_ = highestFree + (lowestObstacle - highestFree) / 2;
        }

        obstacleBits_.assign((sites + 63) / 64, 0);
        for (std::size_t i = 0; i < sites; ++i)
            if (magnitude[i] > threshold_)
            {
                obstacleBits_[i / 64] |= std::uint64_t{1} << (i % 64);
                ++obstacleSites_;
            }
    }

    double PerlinMap::perlin(double x, double y) const
    {
        const double fx = std::floor(x);
        const double fy = std::floor(y);
        const unsigned ix = static_cast<unsigned>(static_cast<long long>(fx) & 255);
        const unsigned iy = static_cast<unsigned>(static_cast<long long>(fy) & 255);
        const double dx = x - fx;
        const double dy = y - fy;
        const double u = fade(dx);
        const double v = fade(dy);

        const unsigned a = permutation_[ix] + iy;
        const unsigned b = permutation_[ix + 1] + iy;
        const double n00 = gradient(permutation_[a], dx, dy);
        const double n10 = gradient(permutation_[b], dx - 1, dy);
        const double n01 = gradient(permutation_[a + 1], dx, dy - 1);
        const double n11 = gradient(permutation_[b + 1], dx - 1, dy - 1);
        return lerp(v, lerp(u, n00, n10), lerp(u, n01, n11));
    }

    double PerlinMap::fractal(double x, double y) const
    {
        double sum = 0;
        for (std::size_t o = 0; o < frequency_.size(); ++o)
            sum += amplitude_[o] * perlin(x * frequency_[o] + offsetX_[o], y * frequency_[o] + offsetY_[o]);
        return sum * normalisation_;
    }

    double PerlinMap::noise(double x, double y) const
    {
        if (!(std::abs(x) < coordinateLimit_ && std::abs(y) < coordinateLimit_))
            throw InvalidArgument("PerlinMap::noise: (" + str(x) + ", " + str(y) +
                                  ") is out of range: expected finite coordinates with |x|, |y| < " + str(coordinateLimit_));
        return fractal(x, y);
    }

    bool PerlinMap::isObstacle(double x, double y) const
    {
        return std::abs(noise(x, y)) > threshold_;
    }

    Box3 PerlinMap::bounds() const
    {
        Box3 box;
        box.extend(Point3::Zero());
        box.extend(Point3(options_.width, options_.height, 0));
        return box;
    }

    Point3 PerlinMap::site(std::size_t column, std::size_t row) const
    {
        // One hash gives both jitters, 32 bits each: (column + u) is exact, so each coordinate is
        // a single rounded product and strictly inside its cell.
        const std::uint64_t h = hashAt(jitterKey_, row * columns_ + column);
        const double u = static_cast<double>(h >> 32) * 0x1.0p-32;
        const double v = static_cast<double>(h & 0xFFFFFFFFULL) * 0x1.0p-32;
        return Point3((static_cast<double>(column) + u) * cellWidth_, (static_cast<double>(row) + v) * cellHeight_, 0);
    }

    bool PerlinMap::siteIsObstacle(std::size_t column, std::size_t row) const
    {
        if (column >= columns_ || row >= rows_)
            return false;
        const std::size_t i = row * columns_ + column;
        return (obstacleBits_[i / 64] >> (i % 64)) & 1;
    }

    PointCloud PerlinMap::samplePoints() const
    {
        PointCloud cloud;
        cloud.points.reserve(obstacleSites_);
        for (std::size_t row = 0; row < rows_; ++row)
            for (std::size_t column = 0; column < columns_; ++column)
                if (siteIsObstacle(column, row))
                    cloud.points.push_back(site(column, row));
        return cloud;
    }

    double PerlinMap::nearestSiteDistanceSquared(double x, double y, double radius) const
    {
        // A site within `radius` sits in a cell that overlaps the square around (x, y); one extra
        // cell on each side absorbs the rounding of the divisions.
        const auto clampIndex = [](double v, std::size_t n) {
            return static_cast<std::size_t>(std::clamp(std::floor(v), 0.0, static_cast<double>(n - 1)));
        };
        const std::size_t c0 = clampIndex((x - radius) / cellWidth_ - 1, columns_);
        const std::size_t c1 = clampIndex((x + radius) / cellWidth_ + 1, columns_);
        const std::size_t r0 = clampIndex((y - radius) / cellHeight_ - 1, rows_);
        const std::size_t r1 = clampIndex((y + radius) / cellHeight_ + 1, rows_);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t row = r0; row <= r1; ++row)
            for (std::size_t column = c0; column <= c1; ++column)
                if (siteIsObstacle(column, row))
                {
                    const Point3 p = site(column, row);
                    const double dx = p.x() - x;
                    const double dy = p.y() - y;
                    best = std::min(best, dx * dx + dy * dy);
                }
        return best;
    }

    Point3 PerlinMap::freeSpotNear(double x, double y, double clearance) const
    {
        const double w = options_.width;
        const double h = options_.height;
        if (!(x > -kSpotReach && x < w + kSpotReach && y > -kSpotReach && y < h + kSpotReach))
            throw InvalidArgument("PerlinMap::freeSpotNear: target (" + str(x) + ", " + str(y) +
                                  ") is out of range: expected finite coordinates within 1e6 m of the map");
        if (!(std::isfinite(clearance) && clearance >= 0))
            throw InvalidArgument("PerlinMap::freeSpotNear: clearance = " + str(clearance) +
                                  " is out of range: expected a finite value >= 0 (metres)");

        const double clearanceSquared = clearance * clearance;
        // Offsets (in steps) that keep the candidate inside the box shrunk by the clearance.
        const auto lowSteps = [](double v) {
            return static_cast<long long>(std::ceil(v / kSpotStep));
        };
        const auto highSteps = [](double v) {
            return static_cast<long long>(std::floor(v / kSpotStep));
        };
        const long long iLo = lowSteps(clearance - x), iHi = highSteps(w - clearance - x);
        const long long jLo = lowSteps(clearance - y), jHi = highSteps(h - clearance - y);
        if (iLo > iHi || jLo > jHi)
            throw Error("PerlinMap::freeSpotNear: a clearance of " + str(clearance) + " m leaves no room in the " + str(w) +
                        " x " + str(h) + " m map");
        const auto nearest = [](long long lo, long long hi) {
            return std::clamp(0LL, lo, hi);
        };
        const auto farthest = [](long long lo, long long hi) {
            return std::max(std::abs(lo), std::abs(hi));
        };
        const long long minSteps = isqrtFloor(nearest(iLo, iHi) * nearest(iLo, iHi) + nearest(jLo, jHi) * nearest(jLo, jHi));
        const long long maxSteps =
            isqrtFloor(farthest(iLo, iHi) * farthest(iLo, iHi) + farthest(jLo, jHi) * farthest(jLo, jHi)) + 1;

        // Rings one metre wide, each sorted by exact integer distance, so the candidates are
        // visited in order of distance overall.
        std::vector<std::tuple<long long, long long, long long>> ring;
        for (long long inner = minSteps / kStepsPerBand * kStepsPerBand; inner <= maxSteps; inner += kStepsPerBand)
        {
            const long long outer = inner + kStepsPerBand;
            const long long inner2 = inner * inner;
            const long long outer2 = outer * outer;
            ring.clear();
            for (long long j = std::max(jLo, -(outer - 1)); j <= std::min(jHi, outer - 1); ++j)
            {
                const long long iMax = isqrtFloor(outer2 - 1 - j * j);
                const long long rest = inner2 - j * j;
                const long long iMin = rest <= 0 ? 0 : isqrtFloor(rest - 1) + 1;
                for (long long i = std::max(iLo, -iMax); i <= std::min(iHi, -std::max(iMin, 1LL)); ++i)
                    ring.emplace_back(i * i + j * j, j, i);
                for (long long i = std::max(iLo, iMin); i <= std::min(iHi, iMax); ++i)
                    ring.emplace_back(i * i + j * j, j, i);
            }
            std::sort(ring.begin(), ring.end());
            for (const auto &[distance2, j, i] : ring)
            {
                const double cx = x + static_cast<double>(i) * kSpotStep;
                const double cy = y + static_cast<double>(j) * kSpotStep;
                if (cx < clearance || cx > w - clearance || cy < clearance || cy > h - clearance)
                    continue;
                if (isObstacle(cx, cy))
                    continue;
                if (nearestSiteDistanceSquared(cx, cy, clearance) > clearanceSquared)
                    return Point3(cx, cy, 0);
            }
        }
        throw Error("PerlinMap::freeSpotNear: no spot of the map is free with clearance " + str(clearance) +
                    " m (searched from (" + str(x) + ", " + str(y) + "), seed " + std::to_string(options_.seed) + ")");
    }

    Point3 PerlinMap::start() const
    {
        return freeSpotNear(options_.width * 0.025, options_.height / 2, options_.clearance);
    }

    Point3 PerlinMap::goal() const
    {
        return freeSpotNear(options_.width * 0.975, options_.height / 2, options_.clearance);
    }

    PerlinMapOptions PerlinMap::small(std::uint64_t seed)
    {
        PerlinMapOptions options;
        options.seed = seed;
        options.points = 35'000;
        return options;
    }
}  // namespace aoctomap
