// The voxel-grid and random baselines and the cloud distances, against brute force.

#include "aoctomap/downsampling/baselines.h"

#include "aoctomap/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace aoctomap;

namespace
{
    PointCloud randomCloud(std::uint64_t seed, std::size_t n, double extent)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-extent, extent);
        PointCloud cloud;
        for (std::size_t i = 0; i < n; ++i)
            cloud.points.emplace_back(u(rng), u(rng), u(rng));
        return cloud;
    }

    double bruteNearest(const Point3 &p, const PointCloud &cloud)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const Point3 &q : cloud.points)
            best = std::min(best, (p - q).norm());
        return best;
    }
}  // namespace

TEST(VoxelGridDownsample, CentroidPerVoxelOnTheWorldGrid)
{
    const PointCloud cloud = randomCloud(1, 4000, 3);
    const double s = 0.5;
    const AdaptiveTree<3> tree(cloud, TreeResolution::leafSize(s));
    const PointCloud out = voxelGridDownsample(tree, cloud);

    // Brute force: voxels floor(p / s), as PCL's VoxelGrid computes them.
    std::map<std::array<long, 3>, std::pair<Point3, int>> voxels;
    for (const Point3 &p : cloud.points)
    {
        auto &[sum, count] = voxels[{static_cast<long>(std::floor(p.x() / s)), static_cast<long>(std::floor(p.y() / s)),
                                     static_cast<long>(std::floor(p.z() / s))}];
        if (count == 0)
            sum = Point3::Zero();
        sum += p;
        ++count;
    }
    ASSERT_EQ(out.size(), voxels.size());
    std::vector<Point3> expected;
    for (const auto &[key, entry] : voxels)
        expected.push_back(entry.first / entry.second);
    const auto lexLess = [](const Point3 &a, const Point3 &b) {
        return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    };
    std::vector<Point3> got = out.points;
    std::sort(expected.begin(), expected.end(), lexLess);
    std::sort(got.begin(), got.end(), lexLess);
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_LT((got[i] - expected[i]).norm(), 1e-12) << i;

    // A 2D tree averages the full 3D coordinates too.
    const AdaptiveTree<2> flat(cloud, TreeResolution::depth(3));
    const PointCloud out2 = voxelGridDownsample(flat, cloud);
    EXPECT_EQ(out2.size(), flat.leafCount());
    const PointCloud other = randomCloud(2, 10, 1);
    EXPECT_THROW(voxelGridDownsample(tree, other), InvalidArgument);
}

TEST(VoxelEdgeForCount, MatchesTheTargetCount)
{
    const PointCloud cloud = randomCloud(6, 20000, 5);
    for (std::size_t target : {200u, 2000u, 12000u})
    {
        const double edge = voxelEdgeForCount<3>(cloud, target);
        const std::size_t count = AdaptiveTree<3>(cloud, TreeResolution::leafSize(edge)).leafCount();
        EXPECT_NEAR(static_cast<double>(count), static_cast<double>(target), 0.05 * static_cast<double>(target)) << target;
    }
    EXPECT_THROW(voxelEdgeForCount<3>(PointCloud{}, 10), InvalidArgument);
    EXPECT_THROW(voxelEdgeForCount<2>(cloud, 0), InvalidArgument);
}

TEST(RandomSample, DistinctAscendingSeeded)
{
    const std::vector<std::uint32_t> a = randomSample(1000, 300, 42);
    ASSERT_EQ(a.size(), 300u);
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
    EXPECT_EQ(std::set<std::uint32_t>(a.begin(), a.end()).size(), 300u);
    EXPECT_LT(a.back(), 1000u);
    EXPECT_EQ(a, randomSample(1000, 300, 42));
    EXPECT_NE(a, randomSample(1000, 300, 43));
    EXPECT_EQ(randomSample(5, 5, 0), (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
    EXPECT_TRUE(randomSample(5, 0, 0).empty());
    EXPECT_THROW(randomSample(5, 6, 0), InvalidArgument);
    // Roughly uniform: each half of the range gets about half of the sample.
    const std::vector<std::uint32_t> big = randomSample(100000, 20000, 7);
    const auto low = std::count_if(big.begin(), big.end(), [](std::uint32_t i) { return i < 50000; });
    EXPECT_NEAR(static_cast<double>(low), 10000.0, 400.0);
}

TEST(SelectPoints, InOrderAndChecked)
{
    const PointCloud cloud = randomCloud(3, 10, 1);
    const std::vector<std::uint32_t> indices{7, 2, 2};
    const PointCloud out = selectPoints(cloud, indices);
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out.points[0], cloud.points[7]);
    EXPECT_EQ(out.points[2], cloud.points[2]);
    const std::vector<std::uint32_t> bad{10};
    EXPECT_THROW(selectPoints(cloud, bad), InvalidArgument);
}

TEST(CloudDistances, MatchBruteForce)
{
    const PointCloud original = randomCloud(4, 3000, 2);
    const PointCloud sample = selectPoints(original, randomSample(original.size(), 400, 1));
    const PointCloud shifted = randomCloud(5, 500, 2.5);
    for (const PointCloud *b : {&sample, &shifted})
    {
        double forward = 0, backward = 0, hausdorff = 0;
        for (const Point3 &p : original.points)
        {
            const double d = bruteNearest(p, *b);
            forward += d;
            hausdorff = std::max(hausdorff, d);
        }
        for (const Point3 &p : b->points)
        {
            const double d = bruteNearest(p, original);
            backward += d;
            hausdorff = std::max(hausdorff, d);
        }
        forward /= static_cast<double>(original.size());
        backward /= static_cast<double>(b->size());
        const CloudDistances one = cloudDistances(original, *b, 1);
        EXPECT_NEAR(one.meanOriginalToSample, forward, 1e-12);
        EXPECT_NEAR(one.meanSampleToOriginal, backward, 1e-12);
        EXPECT_NEAR(one.chamfer, forward + backward, 1e-12);
        EXPECT_DOUBLE_EQ(one.hausdorff, hausdorff);
        const CloudDistances two = cloudDistances(original, *b, 2);
        EXPECT_EQ(one.chamfer, two.chamfer);
        EXPECT_EQ(one.hausdorff, two.hausdorff);
    }
    EXPECT_EQ(cloudDistances(sample, sample).chamfer, 0.0);
    EXPECT_THROW(cloudDistances(original, PointCloud{}), InvalidArgument);
    EXPECT_THROW(cloudDistances(original, sample, -2), InvalidArgument);
}
