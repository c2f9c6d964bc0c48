#pragma once
// Seeded 2D Perlin-noise maps: the paper's first scenario (200 x 150 m, about 1.2M points, or 35k
// in the small variant), generated as docs/design.md section 7 prescribes.
//
// Recipe:
//  - noise(x, y) is "ridged" fractal Perlin noise: the sum over `octaves` of improved Perlin
//    noise with period firstPeriod / lacunarity^o and amplitude persistence^o, each octave
//    shifted by its own seeded offset, normalised into [-1, 1].
//  - The map is sampled on a jittered lattice: columns x rows cells of about
//    spacing = sqrt(width * height * obstacleFraction / points) metres, one site per cell at a
//    seeded uniform position inside it.
//  - The threshold t is a quantile of |noise| over the lattice sites, chosen so that exactly
//    round(obstacleFraction * sites) sites have |noise| > t (t lies halfway between the two
//    order statistics that separate free from obstacle sites). Obstacle is |noise| > t, so free
//    space is the band around the zero set of the noise: a network of channels with narrow necks.
//  - The sample points are the obstacle sites, z = 0; their number is within a fraction of a
//    percent of `points`.
//
// The same options give the same points bit for bit on every IEEE-754 platform: random numbers
// come from integer hashing (no standard distributions) and a point's coordinates are one exact
// sum and one rounded product. The noise uses only +, -, *, / and floor; a compiler that fuses
// multiply-adds may change its last bits, which moves a site across the threshold only if the
// site lies within rounding of it (the threshold sits halfway between two lattice values).

#include "aoctomap/point_cloud.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace aoctomap
{
    struct PerlinMapOptions
    {
        std::uint64_t seed = 0;
        /// Map extent in metres: the box [0, width] x [0, height].
        double width = 200;
        double height = 150;
        /// Desired number of sample points (obstacle lattice sites).
        std::size_t points = 1'200'000;
        /// Fraction of the area (of the lattice sites, exactly) that is obstacle, in (0, 1).
        double obstacleFraction = 0.45;
        /// Period of the first octave in metres; later octaves are lacunarity times finer.
        double firstPeriod = 48;
        int octaves = 3;
        double lacunarity = 2;
        double persistence = 0.5;
        /// Distance in metres that start() and goal() keep from every sample point.
        double clearance = 1.0;
    };

    /// Immutable once constructed: every member is const and safe to call from several threads.
    class PerlinMap
    {
    public:
        /// Evaluates the noise on the lattice and fixes the threshold; throws InvalidArgument for
        /// options out of range (the message names the value and the valid range).
        explicit PerlinMap(const PerlinMapOptions &options);

        /// Fractal noise, of order 1 (the octaves' amplitudes are normalised to sum to 1; improved
        /// Perlin noise itself stays within about +-1). Defined everywhere, not only inside the
        /// box, for |x|, |y| below 1e15 times the finest period (capped at 1 m); throws
        /// InvalidArgument beyond that or for NaN.
        double noise(double x, double y) const;
        /// |noise(x, y)| > threshold().
        bool isObstacle(double x, double y) const;
        double threshold() const { return threshold_; }
        const PerlinMapOptions &options() const { return options_; }
        /// [0, width] x [0, height] x [0, 0].
        Box3 bounds() const;

        /// The obstacle lattice sites, row by row (row 0 at y = 0), z = 0.
        PointCloud samplePoints() const;
        std::size_t pointCount() const { return obstacleSites_; }

        /// The free spot nearest to (0.025 width, height / 2), see freeSpotNear().
        Point3 start() const;
        /// The free spot nearest to (0.975 width, height / 2), see freeSpotNear().
        Point3 goal() const;

        /// The spot nearest to (x, y) among the candidates x + i/16, y + j/16 (i, j integers; ties
        /// go to the smaller j, then the smaller i) that
        ///  - lies in [clearance, width - clearance] x [clearance, height - clearance],
        ///  - is not obstacle (isObstacle() is false), and
        ///  - is farther than `clearance` from every sample point (an exact test against the
        ///    lattice sites near the spot).
        /// Throws Error when no candidate in the box qualifies, InvalidArgument for a negative
        /// clearance or a target not within 1e6 m of the map.
        Point3 freeSpotNear(double x, double y, double clearance) const;

        /// Lattice geometry: site (column, row) lies in the cell
        /// [column * cellWidth, (column + 1) * cellWidth) x [row * cellHeight, (row + 1) * cellHeight).
        std::size_t columns() const { return columns_; }
        std::size_t rows() const { return rows_; }
        double cellWidth() const { return cellWidth_; }
        double cellHeight() const { return cellHeight_; }
        /// The jittered position of a lattice site (whether obstacle or not).
        Point3 site(std::size_t column, std::size_t row) const;
        bool siteIsObstacle(std::size_t column, std::size_t row) const;

        /// The 35k-point variant of the paper's Table 1 map (same area, noise and fraction).
        static PerlinMapOptions small(std::uint64_t seed);

    private:
        double perlin(double x, double y) const;
        double fractal(double x, double y) const;
        double nearestSiteDistanceSquared(double x, double y, double radius) const;

        PerlinMapOptions options_;
        std::array<std::uint8_t, 512> permutation_{};
        std::vector<double> offsetX_, offsetY_, frequency_, amplitude_;
        double normalisation_ = 1;
        double coordinateLimit_ = 0;
        std::uint64_t jitterKey_ = 0;
        std::size_t columns_ = 0, rows_ = 0;
        double cellWidth_ = 0, cellHeight_ = 0;
        double threshold_ = 0;
        std::vector<std::uint64_t> obstacleBits_;
        std::size_t obstacleSites_ = 0;
    };
}  // namespace aoctomap
