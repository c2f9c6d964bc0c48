// The voxel-grid and random baselines, and cloud-to-cloud distances.

#include "aoctomap/downsampling/baselines.h"

#include "aoctomap/error.h"

#include "../scenes/seeded_random.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace aoctomap
{
    template <int D>
    PointCloud voxelGridDownsample(const AdaptiveTree<D> &tree, const PointCloud &cloud)
    {
        PointCloud out;
        out.points.reserve(tree.leafCount());
        tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) {
            Point3 sum = Point3::Zero();
            const Span<const std::uint32_t> indices = tree.leafInputIndices(leaf);
            for (std::uint32_t index : indices)
            {
                if (index >= cloud.size())
                    throw InvalidArgument("voxelGridDownsample: the tree holds input index " + std::to_string(index) +
                                          " but the cloud has " + std::to_string(cloud.size()) + " points");
                sum += cloud.points[index];
            }
            out.points.push_back(sum / static_cast<double>(indices.size()));
        });
        return out;
    }

    template <int D>
    double voxelEdgeForCount(const PointCloud &cloud, std::size_t target)
    {
        if (cloud.empty() || target == 0)
            throw InvalidArgument("voxelEdgeForCount: needs a non-empty cloud and a target above 0");
        const Box3 box = cloud.bounds();
        const double extent = std::max((box.max - box.min).head<D>().maxCoeff(), 1e-9);
        double lo = 1e-4 * extent, hi = 2 * extent;
        for (int step = 0; step < 60 && hi / lo > 1.002; ++step)
        {
            const double mid = std::sqrt(lo * hi);
            (AdaptiveTree<D>(cloud, TreeResolution::leafSize(mid)).leafCount() > target ? lo : hi) = mid;
        }
        return std::sqrt(lo * hi);
    }

    std::vector<std::uint32_t> randomSample(std::size_t n, std::size_t keep, std::uint64_t seed)
    {
        if (keep > n)
            throw InvalidArgument("randomSample: cannot keep " + std::to_string(keep) + " of " + std::to_string(n) + " points");
        // Partial Fisher-Yates: the first keep slots of a shuffle.
        std::vector<std::uint32_t> order(n);
        std::iota(order.begin(), order.end(), std::uint32_t{0});
        scenes_detail::SplitMix64 rng(scenes_detail::streamKey(seed, 0x5A3D));
        for (std::size_t i = 0; i < keep; ++i)
            std::swap(order[i], order[i + rng.below(n - i)]);
        order.resize(keep);
        std::sort(order.begin(), order.end());
        return order;
    }

    PointCloud selectPoints(const PointCloud &cloud, Span<const std::uint32_t> indices)
    {
        PointCloud out;
        out.points.reserve(indices.size());
        for (std::uint32_t index : indices)
        {
            if (index >= cloud.size())
                throw InvalidArgument("selectPoints: index " + std::to_string(index) + " is out of range (" +
                                      std::to_string(cloud.size()) + " points)");
            out.points.push_back(cloud.points[index]);
        }
        return out;
    }

    namespace
    {
        struct Directed
        {
            double mean = 0, max = 0;
        };

        /// Mean and max over from of the distance to the nearest point of to. Partial sums over a
        /// fixed cut of from are added in order, so the result does not depend on the threads.
        Directed directedDistance(const PointCloud &from, const PointCloud &to, tbb::task_arena &arena)
        {
            // A tree with about 16 points per leaf on a surface (leaves grow as 4^depth there).
            const double perLeaf = std::max(1.0, static_cast<double>(to.size()) / 16);
            const int depth = std::clamp(static_cast<int>(std::ceil(std::log2(perLeaf) / 2)), 1, 12);
            const AdaptiveTree<3> tree(to, TreeResolution::depth(depth));

            constexpr std::size_t kChunk = 4096;
            const std::size_t chunks = (from.size() + kChunk - 1) / kChunk;
            std::vector<Directed> parts(chunks);
            arena.execute([&] {
                tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                                  [&](const tbb::blocked_range<std::size_t> &range) {
                                      for (std::size_t c = range.begin(); c != range.end(); ++c)
                                      {
                                          Directed &part = parts[c];
                                          const std::size_t last = std::min(from.size(), (c + 1) * kChunk);
                                          for (std::size_t i = c * kChunk; i < last; ++i)
                                          {
                                              const double d = tree.nearest(from.points[i]).distance;
                                              part.mean += d;
                                              part.max = std::max(part.max, d);
                                          }
                                      }
                                  });
            });
            Directed total;
            for (const Directed &part : parts)
            {
                total.mean += part.mean;
                total.max = std::max(total.max, part.max);
            }
            total.mean /= static_cast<double>(from.size());
            return total;
        }
    }  // namespace

    CloudDistances cloudDistances(const PointCloud &original, const PointCloud &sample, int threads)
    {
        if (original.empty() || sample.empty())
            throw InvalidArgument("cloudDistances: the " + std::string(original.empty() ? "original" : "sample") +
                                  " cloud is empty");
        if (threads < 0)
            throw InvalidArgument("cloudDistances: threads " + std::to_string(threads) +
                                  ": expected 0 (every core) or a positive count");
        tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
        const Directed forward = directedDistance(original, sample, arena);
        const Directed backward = directedDistance(sample, original, arena);
        CloudDistances result;
        result.meanOriginalToSample = forward.mean;
        result.meanSampleToOriginal = backward.mean;
        result.chamfer = forward.mean + backward.mean;
        result.hausdorff = std::max(forward.max, backward.max);
        return result;
    }

    template double voxelEdgeForCount<2>(const PointCloud &, std::size_t);
    template double voxelEdgeForCount<3>(const PointCloud &, std::size_t);
    template PointCloud voxelGridDownsample<2>(const AdaptiveTree<2> &, const PointCloud &);
    template PointCloud voxelGridDownsample<3>(const AdaptiveTree<3> &, const PointCloud &);
}  // namespace aoctomap
