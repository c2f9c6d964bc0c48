#include "detour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace aoctomap::planning_detail
{
    namespace
    {
        template <int D>
        using Vec = Eigen::Matrix<double, D, 1>;

        /// The unit directions, square to the line, a waypoint may stand off in: 2 in 2D; 8 in 3D,
        /// 45 degrees apart, the first horizontal (walls stand upright, so the way round a
        /// blocked line is often sideways).
        template <int D>
        std::array<Vec<D>, D == 2 ? 2 : 8> offDirections(const Vec<D> &along)
        {
            if constexpr (D == 2)
            {
                const Vec<2> normal(-along.y(), along.x());
                return {normal, -normal};
            }
            else
            {
                Eigen::Vector3d side = along.cross(Eigen::Vector3d::UnitZ());
                if (side.norm() < 1e-6)
                    side = along.cross(Eigen::Vector3d::UnitX());
                side.normalize();
                const Eigen::Vector3d up = side.cross(along);
                std::array<Vec<3>, 8> directions;
                for (int k = 0; k < 8; ++k)
                {
                    const double angle = k * std::numbers::pi / 4;
                    directions[k] = std::cos(angle) * side + std::sin(angle) * up;
                }
                return directions;
            }
        }

        /// A waypoint s + t |g - s| along + h u, and the length of the path through it.
        struct Standoff
        {
            double t = 0, h = 0, length = 0;
        };

        /// A blocking point seen from the line: its place along it (a fraction of the span) and
        /// its offset square to it.
        template <int D>
        struct Blocker
        {
            double tp;
            Vec<D> across;
            double across2;  // its squared norm: the point's squared distance from the line
        };

        /// The line and its length budget.
        template <int D>
        struct DetourProblem
        {
            Vec<D> s, g, along;
            double span = 0, r = 0, budget = 0;

            /// Square roots, not std::hypot: nothing here can overflow, and hypot's care was a tenth
            /// of a detour's time on the desk scans.
            static double norm2(double x, double y) { return std::sqrt(x * x + y * y); }
            double lengthThrough(double t, double h) const { return norm2(t * span, h) + norm2((1 - t) * span, h); }

            Blocker<D> blocker(const Vec<D> &p) const
            {
                const Vec<D> rel = p - s;
                const double x = rel.dot(along);
                const Vec<D> across = rel - x * along;
                return {x / span, across, across.squaredNorm()};
            }

            /// The least stand-off in direction u that clears the blockers, at the best of a few
            /// places along the line, from the geometry in the plane of the line and u (the exact
            /// check decides); nothing when none fits the length budget. A point at place tp
            /// with offset a along u and distance l across both needs the path's offset there to
            /// exceed a + sqrt(r^2 - l^2) / cos(tilt of the segment over it); through a waypoint
            /// at (t, h) the offset at tp is h tp / t before it and h (1 - tp) / (1 - t) after.
            /// The points are binned along the line, each bin keeping its largest need and its
            /// extreme places, so a direction costs one pass over them.
            std::optional<Standoff> standoff(const std::vector<Blocker<D>> &blockers, const Vec<D> &u) const
            {
                constexpr int kBins = 32;
                struct Bin
                {
                    double need = -1, chord = 0, low = 1, high = 0;
                };
                std::array<Bin, kBins> bins;
                double lowest = 1, highest = 0, tipAt = 0.5, tip = -1;
                for (const Blocker<D> &b : blockers)
                {
                    const double a = b.across.dot(u), l2 = b.across2 - a * a;
                    if (l2 >= r * r)
                        continue;
                    const double c = std::sqrt(r * r - l2);
                    if (a + c <= 0)
                        continue;  // on the other side of the line
                    if (!(b.tp > 0 && b.tp < 1))
                        return std::nullopt;  // beside an endpoint: no stand-off passes it
                    Bin &bin = bins[std::min(kBins - 1, static_cast<int>(b.tp * kBins))];
                    bin.need = std::max(bin.need, a + c);
                    bin.chord = std::max(bin.chord, c);
                    bin.low = std::min(bin.low, b.tp);
                    bin.high = std::max(bin.high, b.tp);
                    lowest = std::min(lowest, b.tp);
                    highest = std::max(highest, b.tp);
                    if (a + c > tip)
                        tip = a + c, tipAt = b.tp;
                }
                if (tip < 0)
                    return std::nullopt;
                // The bins that hold a point, with the reciprocals their reach factors need: the
                // loops below run per place and round without a division.
                struct Used
                {
                    double need, chord, low, high, invLow, invRest;
                };
                std::array<Used, kBins> used;
                int count = 0;
                for (const Bin &bin : bins)
                    if (bin.need >= 0)
                        used[count++] = {bin.need, bin.chord, bin.low, bin.high, 1 / bin.low, 1 / (1 - bin.high)};
                std::optional<Standoff> best;
                for (const double t : {tipAt, 0.5 * (lowest + highest), lowest, highest})
                {
                    // Two rounds: the tilt of the segments follows from the stand-off. A bin
                    // counts at its place that the path reaches least (conservative): the need
                    // stretched by 1 / the fraction of the waypoint's offset the path has there.
                    double h = 0, secantBefore = 1, secantAfter = 1;
                    for (int round = 0; round < 2; ++round)
                    {
                        h = 0;
                        for (int k = 0; k < count; ++k)
                        {
                            const Used &bin = used[k];
                            double stretch = 1, secant = 1;
                            if (bin.low <= t)
                                stretch = std::max(stretch, t * bin.invLow), secant = secantBefore;
                            if (bin.high >= t)
                                stretch = std::max(stretch, (1 - t) * bin.invRest), secant = std::max(secant, secantAfter);
                            h = std::max(h, (bin.need + bin.chord * (secant - 1)) * stretch);
                        }
                        h = h * (1 + 1e-3) + 1e-9 * span;
                        secantBefore = norm2(t * span, h) / (t * span);
                        secantAfter = norm2((1 - t) * span, h) / ((1 - t) * span);
                    }
                    const double length = lengthThrough(t, h);
                    if (length <= budget && (!best || length < best->length))
                        best = Standoff{t, h, length};
                }
                return best;
            }
        };
    }  // namespace

    template <int D>
    std::optional<Eigen::Matrix<double, D, 1>>
    detourWaypoint(const AdaptiveTree<D> &tree, const Eigen::AlignedBox<double, D> &region, const Eigen::Matrix<double, D, 1> &s,
                   const Eigen::Matrix<double, D, 1> &g, double r, double tolerance, const std::vector<std::size_t> &onLineSlots)
    {
        DetourProblem<D> problem;
        problem.s = s;
        problem.g = g;
        problem.span = (g - s).norm();
        problem.r = r;
        problem.budget = (1 + tolerance) * problem.span;
        if (!(problem.span > 0) || !(tolerance > 0) || !(r >= 0))
            return std::nullopt;
        problem.along = (g - s) / problem.span;

        const auto appendBlockers = [&](const std::vector<std::size_t> &slots, std::vector<Blocker<D>> &blockers) {
            for (const std::size_t slot : slots)
                blockers.push_back(problem.blocker(tree.point(slot)));
            return !slots.empty();
        };
        int checks = 1;  // the straight segment's, by the caller
        const auto addBlockers = [&](const Vec<D> &a, const Vec<D> &b, std::vector<Blocker<D>> &blockers) {
            ++checks;
            return appendBlockers(tree.pointsNearSegment(a, b, r, kMaxDetourBlockers + 1), blockers);
        };
        if (onLineSlots.empty() || onLineSlots.size() > kMaxDetourBlockers)
            return std::nullopt;
        std::vector<Blocker<D>> onLine;
        appendBlockers(onLineSlots, onLine);

        struct Option
        {
            Standoff standoff;
            Vec<D> u;
        };
        std::vector<Option> options;
        for (const Vec<D> &u : offDirections<D>(problem.along))
            if (const auto standoff = problem.standoff(onLine, u))
                options.push_back({*standoff, u});
        std::sort(options.begin(), options.end(),
                  [](const Option &a, const Option &b) { return a.standoff.length < b.standoff.length; });

        std::vector<Blocker<D>> blockers;
        for (const Option &option : options)
        {
            blockers = onLine;
            Standoff standoff = option.standoff;
            while (checks < kMaxDetourChecks)
            {
                const Vec<D> w = s + standoff.t * problem.span * problem.along + standoff.h * option.u;
                if (!region.contains(w) || blockers.size() > kMaxDetourBlockers)
                    break;
                if (!addBlockers(s, w, blockers) && checks < kMaxDetourChecks && !addBlockers(w, g, blockers))
                {
                    if ((w - s).norm() + (g - w).norm() <= problem.budget)
                        return w;
                    break;
                }
                const auto next = problem.standoff(blockers, option.u);
                if (!next)
                    break;
                standoff = *next;
            }
            if (checks >= kMaxDetourChecks)
                break;
        }
        return std::nullopt;
    }

    template std::optional<Eigen::Vector2d> detourWaypoint<2>(const AdaptiveTree<2> &, const Eigen::AlignedBox2d &,
                                                              const Eigen::Vector2d &, const Eigen::Vector2d &, double, double,
                                                              const std::vector<std::size_t> &);
    template std::optional<Eigen::Vector3d> detourWaypoint<3>(const AdaptiveTree<3> &, const Eigen::AlignedBox3d &,
                                                              const Eigen::Vector3d &, const Eigen::Vector3d &, double, double,
                                                              const std::vector<std::size_t> &);
}  // namespace aoctomap::planning_detail
