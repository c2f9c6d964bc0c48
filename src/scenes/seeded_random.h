#pragma once
// Seeded random numbers for the scene generators. The standard distributions
// (std::uniform_real_distribution and friends) are implementation-defined, so the same seed would
// give different scenes with different standard libraries; everything here is integer hashing
// plus exact conversions, identical on every platform.

#include <cstdint>

namespace aoctomap::scenes_detail
{
    inline constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

    /// The splitmix64 finaliser: a bijective mix of 64 bits with good avalanche.
    constexpr std::uint64_t mix64(std::uint64_t z)
    {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    /// Value number `index` of the splitmix64 stream started at `key`; stateless, so any element
    /// of a lattice can be drawn independently of the others (and in any order or thread).
    constexpr std::uint64_t hashAt(std::uint64_t key, std::uint64_t index)
    {
        return mix64(key + (index + 1) * kGolden);
    }

    /// A key for an independent stream, derived from a seed and a purpose tag.
    constexpr std::uint64_t streamKey(std::uint64_t seed, std::uint64_t tag)
    {
        return mix64(mix64(seed) ^ (tag * 0xD6E8FEB86659FD93ULL));
    }

    /// Top 53 bits as a double in [0, 1); the conversion and the scaling by 2^-53 are exact.
    constexpr double unitDouble(std::uint64_t bits)
    {
        return static_cast<double>(bits >> 11) * 0x1.0p-53;
    }

    /// The splitmix64 generator, for sequential draws (placement, shuffles).
    class SplitMix64
    {
    public:
        explicit constexpr SplitMix64(std::uint64_t key)
          : state_(key)
        {
        }

        constexpr std::uint64_t next()
        {
            state_ += kGolden;
            return mix64(state_);
        }

        /// Uniform in [0, 1).
        constexpr double uniform() { return unitDouble(next()); }

        /// Uniform in [lo, hi).
        constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

        /// Uniform integer in [0, n), n > 0. Rejection keeps it exactly uniform.
        constexpr std::uint64_t below(std::uint64_t n)
        {
            const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
            std::uint64_t x = next();
            while (x >= limit)
                x = next();
            return x % n;
        }

    private:
        std::uint64_t state_;
    };
}  // namespace aoctomap::scenes_detail
