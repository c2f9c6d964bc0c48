#include "aoctomap/planning/path_check.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace aoctomap
{
    template <int D>
    PathCheck<D> checkPath(const AdaptiveTree<D> &tree, const WorldPath<D> &path, double radius,
                           const Eigen::AlignedBox<double, D> &region)
    {
        PathCheck<D> check;
        const auto fail = [&](std::size_t index, std::string reason) {
            check.valid = false;
            check.failure = index;
            check.reason = std::move(reason);
            return check;
        };
        if (path.empty())
        {
            check.valid = false;
            check.reason = "the path has no vertex";
            return check;
        }
        for (std::size_t i = 0; i < path.size(); ++i)
            if (!path[i].allFinite() || !region.contains(path[i]))
                return fail(i, "vertex " + std::to_string(i) + " lies outside the map region");
        // The region is convex, so segments between vertices inside it stay inside it.
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            if (tree.anyPointNearSegment(path[i], path[i + 1], radius))
                return fail(i, "segment " + std::to_string(i) + " passes within the robot radius " + std::to_string(radius) +
                                   " of a point");
        if (path.size() == 1 && tree.anyPointNear(path[0], radius))
            return fail(0, "vertex 0 lies within the robot radius of a point");
        return check;
    }

    template <int D>
    double pathLength(const WorldPath<D> &path)
    {
        double length = 0;
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            length += (path[i + 1] - path[i]).norm();
        return length;
    }

    template <int D>
    std::optional<std::size_t> shortcutPath(const AdaptiveTree<D> &tree, const WorldPath<D> &path, double radius,
                                            WorldPath<D> &out, const std::vector<std::size_t> *seenUpTo, bool endsBlocked)
    {
        out.clear();
        if (path.empty())
            return std::nullopt;
        out.push_back(path.front());
        const auto clear = [&](std::size_t a, std::size_t b) {
            return !tree.anyPointNearSegment(path[a], path[b], radius);
        };
        const std::size_t last = path.size() - 1;
        std::size_t i = 0;
        while (i < last)
        {
            // j: the farthest vertex known to be seen from i.
            std::size_t j = seenUpTo ? std::max((*seenUpTo)[i], i) : i;
            if (j == i)
            {
                if (!clear(i, i + 1))
                    return i;
                j = i + 1;
            }
            // Farther: the last vertex if visible, else a galloping search (j + 1, j + 3, j + 7,
            // ... then bisection between the last clear and the first blocked), so a long straight
            // run costs O(log n) checks rather than one check per vertex.
            if (j < last)
            {
                if (!(endsBlocked && i == 0) && clear(i, last))
                    j = last;
                else
                {
                    std::size_t blocked = last;
                    for (std::size_t step = 2, base = j - 1; base + step < blocked; step *= 2)
                    {
                        if (!clear(i, base + step))
                        {
                            blocked = base + step;
                            break;
                        }
                        j = base + step;
                    }
                    while (blocked - j > 1)
                    {
                        const std::size_t mid = j + (blocked - j) / 2;
                        (clear(i, mid) ? j : blocked) = mid;
                    }
                }
            }
            out.push_back(path[j]);
            i = j;
        }
        return std::nullopt;
    }

    template <int D>
    WorldPath<D> tightenPath(const AdaptiveTree<D> &tree, WorldPath<D> path, double radius, double spacing, int maxPasses,
                             bool endsBlocked)
    {
        double length = pathLength(path);
        WorldPath<D> dense, shorter;
        // Each dense vertex sees the end of the checked segment it lies on.
        std::vector<std::size_t> seenUpTo;
        for (int pass = 0; pass < maxPasses && path.size() > 2; ++pass)
        {
            dense.assign(1, path.front());
            seenUpTo.clear();
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
            {
                const auto step = path[i + 1] - path[i];
                const int pieces = std::max(1, static_cast<int>(std::ceil(step.norm() / spacing)));
                for (int k = 1; k < pieces; ++k)
                    dense.push_back(path[i] + step * (static_cast<double>(k) / pieces));
                dense.push_back(path[i + 1]);  // exactly: the goal stays the goal
                seenUpTo.resize(dense.size() - 1, dense.size() - 1);
            }
            seenUpTo.push_back(dense.size() - 1);
            if (shortcutPath(tree, dense, radius, shorter, &seenUpTo, endsBlocked))
                break;  // not reached for a valid path: every dense segment lies on a checked one
            const double shorterLength = pathLength(shorter);
            const bool gain = shorterLength < length * (1 - 1e-3);
            if (shorterLength < length)
            {
                path.swap(shorter);
                length = shorterLength;
            }
            if (!gain)
                break;
        }
        return path;
    }

    template PathCheck<2> checkPath<2>(const AdaptiveTree<2> &, const WorldPath<2> &, double,
                                       const Eigen::AlignedBox<double, 2> &);
    template PathCheck<3> checkPath<3>(const AdaptiveTree<3> &, const WorldPath<3> &, double,
                                       const Eigen::AlignedBox<double, 3> &);
    template double pathLength<2>(const WorldPath<2> &);
    template double pathLength<3>(const WorldPath<3> &);
    template std::optional<std::size_t> shortcutPath<2>(const AdaptiveTree<2> &, const WorldPath<2> &, double, WorldPath<2> &,
                                                        const std::vector<std::size_t> *, bool);
    template WorldPath<2> tightenPath<2>(const AdaptiveTree<2> &, WorldPath<2>, double, double, int, bool);
    template WorldPath<3> tightenPath<3>(const AdaptiveTree<3> &, WorldPath<3>, double, double, int, bool);
    template std::optional<std::size_t> shortcutPath<3>(const AdaptiveTree<3> &, const WorldPath<3> &, double, WorldPath<3> &,
                                                        const std::vector<std::size_t> *, bool);
}  // namespace aoctomap
