#include "ray_index.h"

#include <bit>

namespace aoctomap::online_detail
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;

        int floorToInt(double x, int lo, int hi)
        {
            return static_cast<int>(std::clamp(std::floor(x), double(lo), double(hi)));
        }

        /// The directions within alpha of the interval [azLo, azHi] x [elLo, elHi] (elevation 0
        /// in 2D). In 3D, directions within alpha of one at elevation el differ in azimuth by at
        /// most asin(sin alpha / cos el), while no pole is within reach; bounded here by
        /// asinAbove(alpha / cosBelow(el)), as sin alpha <= alpha.
        template <int D>
        Directions padded(double azLo, double azHi, double elLo, double elHi, double alpha)
        {
            Directions d;
            d.elLo = elLo - alpha;
            d.elHi = elHi + alpha;
            double spread = alpha;
            if constexpr (D == 3)
            {
                const double steepest = std::max(std::abs(d.elLo), std::abs(d.elHi));
                const double cosine = steepest >= kPi / 2 ? 0.0 : cosBelow(steepest);
                spread = alpha >= cosine ? kPi : asinAbove(alpha / cosine);
            }
            d.azLo = azLo - spread;
            d.azHi = azHi + spread;
            return d;
        }

        /// A strictly increasing function of atan2(s, c) on (-pi, pi], in (-2, 2], without an arc
        /// tangent: for ordering angles. (s, c) must not be (0, 0).
        double pseudoAngle(double s, double c)
        {
            const double r = s / (std::abs(s) + std::abs(c));
            if (c >= 0)
                return r;
            return s >= 0 ? 2 - r : -2 - r;
        }
    }  // namespace

    template <int D>
    RayIndex<D>::RayIndex(const Vector &origin, const ScanArray<Vector> &hits, tree_detail::ChunkRunner &runner)
      : origin_(origin)
    {
        const std::size_t n = hits.size();
        // Each hit's direction, length and angles on the threads (two arc tangents a ray: most of
        // the index's time); a hit at the origin makes no ray.
        ScanArray<Vector> unit(n);
        ScanArray<double> length(n), azimuthOf(n), elevationOf(n);
        std::vector<std::pair<double, double>> band(runner.chunks(), {kPi, -kPi});  // elevations, per chunk
        runner.forEachChunk(n, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
            {
                const Vector v = hits[i] - origin;
                length[i] = v.norm();
                if (!(length[i] > 0))
                    continue;
                unit[i] = v / length[i];
                angles(unit[i], azimuthOf[i], elevationOf[i]);
                if constexpr (D == 3)  // a 2D index has one row
                {
                    band[chunk].first = std::min(band[chunk].first, elevationOf[i]);
                    band[chunk].second = std::max(band[chunk].second, elevationOf[i]);
                }
            }
        });
        // About one ray per bin where the rays are (a 2D scan), or a few (a 3D sensor covers a
        // band of elevations only). In 3D only the rows of bins that the rays' band of
        // elevations meets are kept: a 32-ring sensor's 41 degrees leave three rows in four
        // empty, and every pass over the bins (their order, the pyramid) paid for those too.
        if constexpr (D == 2)
            azBins_ = static_cast<int>(std::bit_ceil(std::clamp<std::size_t>(n, 16, 1 << 16)));
        else
        {
            const int rows = static_cast<int>(std::bit_ceil(
                std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n) / 2))), 8, 512)));
            azBins_ = 2 * rows;
            double lo = kPi / 2, hi = -kPi / 2;
            for (const auto &[chunkLo, chunkHi] : band)
            {
                lo = std::min(lo, chunkLo);
                hi = std::max(hi, chunkHi);
            }
            const double height = kPi / rows;
            const int first = floorToInt((lo + kPi / 2) / height, 0, rows - 1);
            const int last = std::max(first, floorToInt((hi + kPi / 2) / height, 0, rows - 1));
            elBins_ = last - first + 1;
            elLo_ = -kPi / 2 + first * height;
            elScale_ = 1 / height;
        }
        const std::size_t bins = static_cast<std::size_t>(azBins_) * static_cast<std::size_t>(elBins_);
        constexpr auto kNoRay = ~std::uint32_t{0};
        ScanArray<std::uint32_t> binOfHit(n);
        for (std::size_t i = 0; i < n; ++i)
            binOfHit[i] = length[i] > 0 ? static_cast<std::uint32_t>(binOf(azimuthOf[i], elevationOf[i])) : kNoRay;
        binStart_.assign(bins + 1, 0);
        ScanArray<float> longest(bins, 0.0f);
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::uint32_t bin = binOfHit[i];
            if (bin == kNoRay)
                continue;
            ++binStart_[bin + 1];
            // Rounded up, so that the pyramid never says a ray is shorter than it is.
            longest[bin] = std::max(longest[bin], std::nextafter(static_cast<float>(length[i]), 1e30f));
        }
        for (std::size_t b = 0; b < bins; ++b)
            binStart_[b + 1] += binStart_[b];
        // The rays themselves in bin order: a query reads the rays of a few bins, now contiguous.
        direction_.resize(binStart_.back());
        length_.resize(binStart_.back());
        ScanArray<std::uint32_t> fill(binStart_.begin(), binStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (binOfHit[i] == kNoRay)
                continue;
            const std::uint32_t slot = fill[binOfHit[i]]++;
            direction_[slot] = unit[i];
            length_[slot] = length[i];
        }
        // Each bin's rays longest first, so that a query for rays of at least some length stops
        // at the first shorter one. On a surface most rays near a leaf end there, too short to
        // reach past it. Equal lengths keep the hits' order: the index stays deterministic.
        for (std::size_t b = 0; b < bins; ++b)
            sortLongestFirst(binStart_[b], binStart_[b + 1]);
        // The pyramid: each level halves both axes (elevation down to one bin).
        longest_.push_back(std::move(longest));
        for (int level = 1; (azBins_ >> (level - 1)) > 1; ++level)
        {
            const int az = azBins_ >> level, el = std::max(1, elBins_ >> level);
            const int belowAz = azBins_ >> (level - 1), belowEl = std::max(1, elBins_ >> (level - 1));
            const ScanArray<float> &below = longest_.back();
            ScanArray<float> next(static_cast<std::size_t>(az) * static_cast<std::size_t>(el), 0.0f);
            for (int e = 0; e < belowEl; ++e)
                for (int a = 0; a < belowAz; ++a)
                {
                    float &cell = next[static_cast<std::size_t>(std::min(e >> 1, el - 1)) * az + (a >> 1)];
                    cell = std::max(cell, below[static_cast<std::size_t>(e) * belowAz + a]);
                }
            longest_.push_back(std::move(next));
        }
    }

    template <int D>
    void RayIndex<D>::sortLongestFirst(std::uint32_t begin, std::uint32_t end)
    {
        if (end - begin < 2)
            return;
        // Bins hold a few rays: an insertion sort, stable, on the two arrays together. A bin
        // of many (a scan of few directions) goes through an index order instead.
        if (end - begin <= 32)
        {
            for (std::uint32_t i = begin + 1; i < end; ++i)
                for (std::uint32_t j = i; j > begin && length_[j - 1] < length_[j]; --j)
                {
                    std::swap(length_[j - 1], length_[j]);
                    std::swap(direction_[j - 1], direction_[j]);
                }
            return;
        }
        std::vector<std::uint32_t> order(end - begin);
        for (std::uint32_t i = 0; i < order.size(); ++i)
            order[i] = begin + i;
        std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return length_[a] > length_[b]; });
        std::vector<Vector> directions(order.size());
        std::vector<double> lengths(order.size());
        for (std::size_t i = 0; i < order.size(); ++i)
        {
            directions[i] = direction_[order[i]];
            lengths[i] = length_[order[i]];
        }
        std::copy(directions.begin(), directions.end(), direction_.begin() + begin);
        std::copy(lengths.begin(), lengths.end(), length_.begin() + begin);
    }

    template <int D>
    void RayIndex<D>::angles(const Vector &v, double &azimuth, double &elevation)
    {
        // The polynomial arc tangent: around() widens its bounds by its error once more for it.
        azimuth = approxAtan2(v[1], v[0]);
        if constexpr (D == 3)
            elevation = approxAtan2(v[2], std::sqrt(v[0] * v[0] + v[1] * v[1]));
        else
            elevation = 0;
    }

    template <int D>
    std::size_t RayIndex<D>::binOf(double azimuth, double elevation) const
    {
        const int a = floorToInt((azimuth + kPi) / (2 * kPi) * azBins_, 0, azBins_ - 1);
        const int e = D == 3 ? floorToInt((elevation - elLo_) * elScale_, 0, elBins_ - 1) : 0;
        return static_cast<std::size_t>(e) * static_cast<std::size_t>(azBins_) + static_cast<std::size_t>(a);
    }

    template <int D>
    Directions RayIndex<D>::around(double azimuth, double elevation, double alpha) const
    {
        if (alpha >= kPi)
            return Directions{0, 0, 0, 0, true};
        return padded<D>(azimuth, azimuth, elevation, elevation, alpha);
    }

    template <int D>
    Directions RayIndex<D>::around(const Eigen::AlignedBox<double, D> &box, double alpha) const
    {
        if (alpha >= kPi || box.contains(origin_))
            return Directions{0, 0, 0, 0, true};
        const Eigen::Vector2d lo = box.min().template head<2>() - origin_.template head<2>();
        const Eigen::Vector2d hi = box.max().template head<2>() - origin_.template head<2>();
        const Eigen::Vector2d nearest = Eigen::Vector2d::Zero().cwiseMax(lo).cwiseMin(hi);
        const double nearXY = nearest.norm();
        const double farXY = lo.cwiseAbs().cwiseMax(hi.cwiseAbs()).norm();
        // Every azimuth when the rectangle holds the vertical through the origin (a width of
        // 4 pi stays over 2 pi once padded).
        double azLo = -kPi, azHi = 3 * kPi;
        if (nearXY > 0)
        {
            // The rectangle misses the vertical through the origin: it subtends less than pi,
            // and its corners span its azimuths. Their angles from the centre's direction are
            // ordered by a pseudo-angle, and only the two extremes get an arc tangent (a node's
            // five arc tangents were most of the clearing walk's time).
            const Eigen::Vector2d centre = (lo + hi) / 2;
            const double centreAz = approxAtan2(centre[1], centre[0]);
            Eigen::Vector2d least(0, 1), most(0, 1);  // (sine, cosine) parts of the extremes
            double leastKey = 0, mostKey = 0;
            for (int corner = 0; corner < 4; ++corner)
            {
                const Eigen::Vector2d c(corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1]);
                const Eigen::Vector2d sc(centre[0] * c[1] - centre[1] * c[0], centre.dot(c));
                const double key = pseudoAngle(sc[0], sc[1]);
                if (key < leastKey)
                {
                    leastKey = key;
                    least = sc;
                }
                if (key > mostKey)
                {
                    mostKey = key;
                    most = sc;
                }
            }
            // Two errors for the two arc tangents here, one for the ray's own (angles()).
            azLo = centreAz + approxAtan2(least[0], least[1]) - 3 * kApproxAtan2Error;
            azHi = centreAz + approxAtan2(most[0], most[1]) + 3 * kApproxAtan2Error;
        }
        double elLo = 0, elHi = 0;
        if constexpr (D == 3)
        {
            // atan2(z, rho) is least at the lowest z with the nearest rho if z < 0 (else the
            // farthest), greatest at the highest z with the nearest rho if z > 0.
            const double zLo = box.min()[2] - origin_[2], zHi = box.max()[2] - origin_[2];
            elLo = approxAtan2(zLo, zLo < 0 ? nearXY : farXY) - 2 * kApproxAtan2Error;  // one for the rays' own
            elHi = approxAtan2(zHi, zHi > 0 ? nearXY : farXY) + 2 * kApproxAtan2Error;  // one for the rays' own
        }
        return padded<D>(azLo, azHi, elLo, elHi, alpha);
    }

    template <int D>
    typename RayIndex<D>::BinRange RayIndex<D>::binsOf(const Directions &d, int level) const
    {
        BinRange r;
        const int az = std::max(1, azBins_ >> level), el = std::max(1, elBins_ >> level);
        if (d.all || d.azHi - d.azLo >= 2 * kPi)
        {
            r.a0 = 0;
            r.aCount = az;
        }
        else
        {
            // Unwrapped bin numbers; the caller wraps them (the counts are powers of two).
            const int a0 = static_cast<int>(std::floor((d.azLo + kPi) / (2 * kPi) * azBins_));
            const int a1 = static_cast<int>(std::floor((d.azHi + kPi) / (2 * kPi) * azBins_));
            r.a0 = a0 >> level;
            r.aCount = std::min(az, (a1 >> level) - r.a0 + 1);
        }
        if (d.all || D == 2)
        {
            r.e0 = 0;
            r.e1 = el - 1;
        }
        else
        {
            // Rows past the band hold no ray, except one on either side that rounding may have
            // put into the band's end rows.
            const int lo = floorToInt((d.elLo - elLo_) * elScale_, -2, elBins_ + 1);
            const int hi = floorToInt((d.elHi - elLo_) * elScale_, -2, elBins_ + 1);
            if (hi < -1 || lo > elBins_)
            {
                r.e0 = 1;
                r.e1 = 0;  // no row
                return r;
            }
            r.e0 = std::min(el - 1, std::max(lo, 0) >> level);
            r.e1 = std::min(el - 1, std::min(hi, elBins_ - 1) >> level);
        }
        return r;
    }

    template <int D>
    double RayIndex<D>::longestIn(const Directions &d) const
    {
        // The finest level at which the directions span at most three blocks per axis.
        int level = 0;
        BinRange r = binsOf(d, level);
        while (level + 1 < static_cast<int>(longest_.size()) && (r.aCount > 3 || r.e1 - r.e0 > 2))
            r = binsOf(d, ++level);
        const int az = std::max(1, azBins_ >> level);
        const ScanArray<float> &cells = longest_[static_cast<std::size_t>(level)];
        float best = 0;
        for (int e = r.e0; e <= r.e1; ++e)
            for (int k = 0; k < r.aCount; ++k)
                best = std::max(best, cells[static_cast<std::size_t>(e) * az + static_cast<std::size_t>((r.a0 + k) & (az - 1))]);
        return best;
    }

    template class RayIndex<2>;
    template class RayIndex<3>;
}  // namespace aoctomap::online_detail
