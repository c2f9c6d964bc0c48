// Lazy Theta* and its line of sight against brute force: sight against an exact segment-box test
// over every cell, paths against A* on the same grids (same connectivity, rarely and never much
// longer) and against the straight line on open ground.

#include "aoctomap/search/any_angle.h"
#include "aoctomap/search/astar.h"

#include "search_test_grids.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace aoctomap;

namespace
{
    /// A fraction num / den with den > 0, compared exactly.
    struct Fraction
    {
        long num, den;
        bool operator<=(const Fraction &o) const { return num * o.den <= o.num * den; }
    };

    /// Whether the segment between the centres of a and b (integer points) meets the closed unit
    /// box around cell c: the parameter intervals of the slabs, intersected in exact fractions.
    template <int D>
    bool segmentTouchesCell(const std::array<int, D> &a, const std::array<int, D> &b, const std::array<int, D> &c)
    {
        Fraction lo{0, 1}, hi{1, 1};
        for (int axis = 0; axis < D; ++axis)
        {
            const long d = b[axis] - a[axis], offset = c[axis] - a[axis];
            if (d == 0)
            {
                if (std::labs(offset) > 0)  // |offset| <= 1/2 only for offset 0
                    return false;
                continue;
            }
            // t where a + t d = c -+ 1/2: (2 offset -+ 1) / (2 d).
            Fraction enter{2 * offset - 1, 2 * d}, leave{2 * offset + 1, 2 * d};
            if (d < 0)
            {
                enter = {-(2 * offset + 1), -2 * d};
                leave = {-(2 * offset - 1), -2 * d};
            }
            if (lo <= enter)
                lo = enter;
            if (leave <= hi)
                hi = leave;
        }
        return lo <= hi;
    }

    template <int D>
    bool bruteSight(const OccupancyGrid<D> &grid, const std::array<int, D> &a, const std::array<int, D> &b)
    {
        for (std::size_t i = 0; i < grid.cellCount(); ++i)
        {
            const auto cell = grid.cellAt(i);
            if (grid.occupied(cell) && segmentTouchesCell<D>(a, b, cell))
                return false;
        }
        return true;
    }

    template <int D>
    double euclid(const std::array<int, D> &a, const std::array<int, D> &b)
    {
        double sum = 0;
        for (int axis = 0; axis < D; ++axis)
            sum += static_cast<double>(a[axis] - b[axis]) * (a[axis] - b[axis]);
        return std::sqrt(sum);
    }

    template <int D>
    void sightMatchesBruteForce(const std::array<int, D> &dims, int grids, int pairs)
    {
        std::mt19937 rng(7 + D);
        int blocked = 0, clear = 0;
        for (int g = 0; g < grids; ++g)
        {
            const OccupancyGrid<D> grid = test::randomGrid<D>(dims, 0.05 + 0.02 * (g % 10), rng);
            const auto free = test::freeCells<D>(grid);
            if (free.size() < 2)
                continue;
            std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
            for (int p = 0; p < pairs; ++p)
            {
                const auto a = free[pick(rng)], b = free[pick(rng)];
                const bool expected = bruteSight<D>(grid, a, b);
                ASSERT_EQ(lineOfSight<D>(grid, a, b), expected) << "grid " << g << " pair " << p;
                ASSERT_EQ(lineOfSight<D>(grid, b, a), expected) << "grid " << g << " pair " << p << " reversed";
                (expected ? clear : blocked)++;
            }
        }
        EXPECT_GT(clear, pairs) << "the cases should include clear sight";
        EXPECT_GT(blocked, pairs) << "the cases should include blocked sight";
    }

    template <int D>
    void pathsAgainstAStar(const std::array<int, D> &dims, int grids, int queries)
    {
        std::mt19937 rng(11 + D);
        AnyAngleSearch<D> anyAngle;
        AStar<D> astar;
        int found = 0, shorter = 0, longer = 0;
        for (int g = 0; g < grids; ++g)
        {
            const OccupancyGrid<D> grid = test::randomGrid<D>(dims, 0.05 * (g % 8), rng);
            const auto free = test::freeCells<D>(grid);
            if (free.size() < 2)
                continue;
            std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
            for (int q = 0; q < queries; ++q)
            {
                const auto a = free[pick(rng)], b = free[pick(rng)];
                const SearchResult<D> reference = astar.search(grid, a, b);
                const AnyAngleResult<D> result = anyAngle.search(grid, a, b);
                ASSERT_EQ(result.found(), reference.found()) << "grid " << g << " query " << q;
                if (!result.found())
                    continue;
                ++found;
                ASSERT_EQ(result.vertices.front(), a);
                ASSERT_EQ(result.vertices.back(), b);
                double length = 0;
                for (std::size_t i = 0; i + 1 < result.vertices.size(); ++i)
                {
                    ASSERT_TRUE(bruteSight<D>(grid, result.vertices[i], result.vertices[i + 1]))
                        << "grid " << g << " query " << q << " leg " << i;
                    length += euclid<D>(result.vertices[i], result.vertices[i + 1]);
                }
                EXPECT_NEAR(result.cost, length, 1e-9);
                // Not always below the octile optimum (see any_angle.h), but never far above it.
                EXPECT_LE(result.cost, 1.1 * reference.cost + 1e-9) << "grid " << g << " query " << q;
                longer += result.cost > reference.cost + 1e-9;
                EXPECT_GE(result.cost, euclid<D>(a, b) - 1e-9);
                shorter += result.cost < reference.cost - 1e-6;
            }
        }
        EXPECT_GT(found, queries);
        EXPECT_GT(shorter, found / 4) << "any-angle paths should beat the octile ones often";
        EXPECT_LT(longer, found / 20) << "and lose to them rarely";
    }
}  // namespace

TEST(AnyAngle, LineOfSightMatchesBruteForce2D)
{
    sightMatchesBruteForce<2>({17, 13}, 60, 60);
}

TEST(AnyAngle, LineOfSightMatchesBruteForce3D)
{
    sightMatchesBruteForce<3>({7, 6, 5}, 40, 60);
}

TEST(AnyAngle, CornersAreNotCut)
{
    // Two blocked cells touching at a corner: the diagonal through that corner is blocked, the
    // grid's own rule for diagonal steps.
    OccupancyGrid<2> grid({4, 4}, 1.0, Eigen::Vector2d::Zero());
    grid.setOccupied({1, 2});
    grid.setOccupied({2, 1});
    EXPECT_FALSE(lineOfSight<2>(grid, {0, 0}, {3, 3}));
    EXPECT_FALSE(lineOfSight<2>(grid, {0, 3}, {3, 0}));  // through both blocked cells
    EXPECT_TRUE(lineOfSight<2>(grid, {0, 0}, {3, 0}));
}

TEST(AnyAngle, PathsAgainstAStar2D)
{
    pathsAgainstAStar<2>({24, 18}, 40, 25);
}

TEST(AnyAngle, PathsAgainstAStar3D)
{
    pathsAgainstAStar<3>({9, 8, 7}, 24, 20);
}

TEST(AnyAngle, OpenGroundIsTheStraightLine)
{
    OccupancyGrid<2> grid({50, 40}, 1.0, Eigen::Vector2d::Zero());
    const AnyAngleResult<2> result = AnyAngleSearch<2>().search(grid, {1, 2}, {45, 30});
    ASSERT_TRUE(result.found());
    EXPECT_EQ(result.vertices.size(), 2u);
    EXPECT_NEAR(result.cost, std::hypot(44.0, 28.0), 1e-12);
    OccupancyGrid<3> cube({12, 12, 12}, 1.0, Eigen::Vector3d::Zero());
    EXPECT_NEAR(AnyAngleSearch<3>().search(cube, {0, 1, 2}, {11, 7, 9}).cost, std::sqrt(121.0 + 36 + 49), 1e-12);
}

TEST(AnyAngle, BadEndpoints)
{
    OccupancyGrid<2> grid({5, 5}, 1.0, Eigen::Vector2d::Zero());
    grid.setOccupied({2, 2});
    AnyAngleSearch<2> search;
    EXPECT_EQ(search.search(grid, {2, 2}, {0, 0}).status, SearchStatus::StartBlocked);
    EXPECT_EQ(search.search(grid, {0, 0}, {2, 2}).status, SearchStatus::GoalBlocked);
    EXPECT_EQ(search.search(grid, {0, 0}, {7, 0}).status, SearchStatus::OutOfBounds);
    EXPECT_TRUE(search.search(grid, {0, 0}, {0, 0}).found());
}
