// checkPath and shortcutPath against brute force on random clouds.

#include "planning_support.h"

#include "aoctomap/planning/path_check.h"

#include <gtest/gtest.h>

using namespace aoctomap;

namespace
{
    template <int D>
    void checkAgainstBruteForce()
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        for (unsigned seed = 0; seed < 20; ++seed)
        {
            const PointCloud cloud = test::obstacleCloud<D>(seed, 20, 6, 0.4);
            const AdaptiveTree<D> tree(cloud, TreeResolution::leafSize(0.5));
            const Eigen::AlignedBox<double, D> region(Vector::Zero(), Vector::Constant(20));
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> u(0, 20);
            for (int trial = 0; trial < 20; ++trial)
            {
                std::vector<Vector> path;
                for (int i = 0; i < 6; ++i)
                {
                    Vector v;
                    for (int a = 0; a < D; ++a)
                        v[a] = u(rng);
                    path.push_back(v);
                }
                const double r = trial % 2 ? 0.3 : 0.05;
                const bool expected = test::brutePathProblem<D>(cloud, path, r, region).empty();
                EXPECT_EQ(checkPath(tree, path, r, region).valid, expected) << "seed " << seed << " trial " << trial;

                std::vector<Vector> shortened;
                const auto blocked = shortcutPath(tree, path, r, shortened);
                if (expected)
                {
                    ASSERT_FALSE(blocked);
                    EXPECT_EQ(shortened.front(), path.front());
                    EXPECT_EQ(shortened.back(), path.back());
                    EXPECT_LE(pathLength(shortened), pathLength(path) + 1e-9);
                    EXPECT_EQ(test::brutePathProblem<D>(cloud, shortened, r, region), "");

                    // Told that its ends do not see each other, where brute force agrees, the
                    // shortcut is the same path (that check only is skipped).
                    if (test::brutePathProblem<D>(cloud, {path.front(), path.back()}, r, region) != "")
                    {
                        std::vector<Vector> told;
                        ASSERT_FALSE(shortcutPath(tree, path, r, told, nullptr, true));
                        EXPECT_EQ(told, shortened) << "seed " << seed << " trial " << trial;
                    }

                    // The same path cut into thirds, each third told to see the end of its
                    // segment: the search starts there, and the result is as valid.
                    std::vector<Vector> dense{path.front()};
                    std::vector<std::size_t> seenUpTo;
                    for (std::size_t i = 0; i + 1 < path.size(); ++i)
                    {
                        for (int k = 1; k < 3; ++k)
                            dense.push_back(path[i] + (path[i + 1] - path[i]) * (k / 3.0));
                        dense.push_back(path[i + 1]);
                        seenUpTo.resize(dense.size() - 1, dense.size() - 1);
                    }
                    seenUpTo.push_back(dense.size() - 1);
                    std::vector<Vector> fromDense;
                    ASSERT_FALSE(shortcutPath(tree, dense, r, fromDense, &seenUpTo));
                    EXPECT_EQ(fromDense.front(), path.front());
                    EXPECT_EQ(fromDense.back(), path.back());
                    EXPECT_LE(pathLength(fromDense), pathLength(path) + 1e-9);
                    EXPECT_EQ(test::brutePathProblem<D>(cloud, fromDense, r, region), "") << "seed " << seed;
                }
                else if (blocked)
                {
                    // The reported segment really is blocked.
                    EXPECT_NE(test::brutePathProblem<D>(cloud, {path[*blocked], path[*blocked + 1]}, r, region), "");
                }
            }
        }
    }
}  // namespace

TEST(PathCheck, MatchesBruteForce2d)
{
    checkAgainstBruteForce<2>();
}
TEST(PathCheck, MatchesBruteForce3d)
{
    checkAgainstBruteForce<3>();
}

TEST(PathCheck, VertexOutsideRegionAndEmptyPath)
{
    PointCloud cloud;
    cloud.points.emplace_back(5, 5, 0);
    const AdaptiveTree<2> tree(cloud, TreeResolution::depth(2),
                               Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)));
    const Eigen::AlignedBox2d region(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10));
    const auto outside = checkPath<2>(tree, {Eigen::Vector2d(1, 1), Eigen::Vector2d(11, 1)}, 0.1, region);
    EXPECT_FALSE(outside.valid);
    EXPECT_EQ(outside.failure, 1u);
    EXPECT_FALSE(checkPath<2>(tree, {}, 0.1, region).valid);
    // A segment through the point fails; one past it at more than r passes.
    EXPECT_FALSE(checkPath<2>(tree, {Eigen::Vector2d(1, 5), Eigen::Vector2d(9, 5)}, 0.1, region).valid);
    EXPECT_TRUE(checkPath<2>(tree, {Eigen::Vector2d(1, 5.2), Eigen::Vector2d(9, 5.2)}, 0.1, region).valid);
    EXPECT_FALSE(checkPath<2>(tree, {Eigen::Vector2d(1, 5.1), Eigen::Vector2d(9, 5.1)}, 0.1, region).valid);
}

TEST(PathCheck, TighteningKeepsTheEndpointsExactlyAndStaysClear)
{
    for (unsigned seed = 0; seed < 10; ++seed)
    {
        const PointCloud cloud = test::obstacleCloud<2>(seed, 20, 6, 0.2);
        const Eigen::AlignedBox2d region(Eigen::Vector2d::Zero(), Eigen::Vector2d::Constant(20));
        const AdaptiveTree<2> tree(cloud, TreeResolution::leafSize(0.5), region);
        // A clear zig-zag: the vertices of a coarse free-space walk along a row of free cells.
        std::vector<Eigen::Vector2d> path;
        for (double x = 0.3; x < 19.7; x += 1.3)
        {
            const Eigen::Vector2d v(x, 0.3 + 0.01 * std::fmod(x * 7.3, 1.0));
            if (!tree.anyPointNear(v, 0.25))
                path.push_back(v);
        }
        if (path.size() < 3 || !checkPath<2>(tree, path, 0.1, region).valid)
            continue;
        const auto tight = tightenPath<2>(tree, path, 0.1, 0.37);
        EXPECT_EQ(tight.front(), path.front());
        EXPECT_EQ(tight.back(), path.back());
        EXPECT_LE(pathLength(tight), pathLength(path) + 1e-12);
        EXPECT_EQ(test::brutePathProblem<2>(cloud, tight, 0.1, region), "") << "seed " << seed;
    }
}
