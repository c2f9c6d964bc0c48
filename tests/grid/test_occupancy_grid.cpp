#include "aoctomap/grid/occupancy_grid.h"

#include "aoctomap/error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace aoctomap;

TEST(OccupancyGrid, SetGetAgainstASetOfCells3D)
{
    const OccupancyGrid<3>::Cell dims{70, 5, 3};
    OccupancyGrid<3> grid(dims, 0.5, Eigen::Vector3d(-1, 2, 0));
    std::set<std::array<int, 3>> reference;
    std::mt19937 rng(3);
    for (int i = 0; i < 400; ++i)
    {
        const std::array<int, 3> c{int(rng() % 70), int(rng() % 5), int(rng() % 3)};
        const bool value = rng() % 3 != 0;
        grid.setOccupied(c, value);
        if (value)
            reference.insert(c);
        else
            reference.erase(c);
    }
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 70; ++x)
                ASSERT_EQ(grid.occupied({x, y, z}), reference.count({x, y, z}) > 0);
    EXPECT_EQ(grid.occupiedCount(), reference.size());
    EXPECT_TRUE(grid.occupied({-1, 0, 0}));
    EXPECT_TRUE(grid.occupied({70, 0, 0}));
    EXPECT_TRUE(grid.occupied({0, 0, 3}));
}

TEST(OccupancyGrid, RowsArePaddedWithOccupiedBits)
{
    OccupancyGrid<2> grid({70, 2}, 1.0, Eigen::Vector2d::Zero());
    EXPECT_EQ(grid.wordsPerRow(), 2u);
    const std::uint64_t *row = grid.rowWords({0, 1});
    EXPECT_EQ(row[0], 0u);
    EXPECT_EQ(row[1], ~std::uint64_t{0} << 6);
    EXPECT_EQ(grid.occupiedCount(), 0u);
}

TEST(OccupancyGrid, CoordinatesAndIndices)
{
    OccupancyGrid<2> grid({10, 4}, 0.25, Eigen::Vector2d(1, -1));
    EXPECT_EQ(grid.cellOf(Eigen::Vector2d(1.0, -1.0)), (OccupancyGrid<2>::Cell{0, 0}));
    EXPECT_EQ(grid.cellOf(Eigen::Vector2d(1.99, -0.01)), (OccupancyGrid<2>::Cell{3, 3}));
    EXPECT_EQ(grid.cellOf(Eigen::Vector2d(0.9, 0)), (OccupancyGrid<2>::Cell{-1, 4}));
    EXPECT_TRUE(grid.cellCentre({1, 2}).isApprox(Eigen::Vector2d(1.375, -0.375)));
    for (std::size_t i = 0; i < grid.cellCount(); ++i)
        ASSERT_EQ(grid.linearIndex(grid.cellAt(i)), i);
    grid.fillBox({-3, 1}, {2, 2});
    EXPECT_EQ(grid.occupiedCount(), 6u);
}

TEST(OccupancyGrid, RejectsBadSizes)
{
    EXPECT_THROW(OccupancyGrid<2>({0, 3}, 1.0, Eigen::Vector2d::Zero()), InvalidArgument);
    EXPECT_THROW(OccupancyGrid<2>({3, 3}, 0.0, Eigen::Vector2d::Zero()), InvalidArgument);
    EXPECT_THROW(OccupancyGrid<2>({3, 3}, std::nan(""), Eigen::Vector2d::Zero()), InvalidArgument);
    EXPECT_THROW(OccupancyGrid<3>({100000, 100000, 100000}, 1.0, Eigen::Vector3d::Zero()), InvalidArgument);
}

TEST(OccupancyGrid, ContentStampChangesWithTheContents)
{
    OccupancyGrid<3> grid({70, 5, 4}, 1.0, Eigen::Vector3d::Zero());
    const OccupancyGrid<3> untouched({70, 5, 4}, 1.0, Eigen::Vector3d::Zero());
    // Each grid names its own contents, even when they are equal.
    EXPECT_NE(grid.contentStamp(), untouched.contentStamp());
    ContentStamp last = grid.contentStamp();
    const auto expectChanged = [&](const char *what) {
        EXPECT_NE(grid.contentStamp(), last) << what;
        last = grid.contentStamp();
    };
    EXPECT_TRUE(grid.occupied({-1, 0, 0}));  // reads change nothing
    (void)grid.anyOccupiedIn({0, 0, 0}, {69, 4, 3});
    EXPECT_EQ(grid.contentStamp(), last);
    grid.setOccupied({3, 2, 1});
    expectChanged("setOccupied");
    grid.setOccupied({3, 2, 1}, false);
    expectChanged("setOccupied(false)");
    grid.fillBox({0, 0, 0}, {2, 2, 2});
    expectChanged("fillBox");
    grid.markCellsWithin(Eigen::Vector3d(10.5, 2.5, 2.5), 0.3);
    expectChanged("markCellsWithin");
    grid |= untouched;
    expectChanged("|=");
    grid.setRowWord({0, 1, 1}, 0, 0);
    expectChanged("setRowWord");

    // A copy has equal contents but a stamp of its own, so a change to one never leaves the
    // other's stamp naming stale contents.
    OccupancyGrid<3> copy = grid;
    EXPECT_TRUE(copy == grid);
    EXPECT_NE(copy.contentStamp(), grid.contentStamp());
    const ContentStamp copyStamp = copy.contentStamp();
    copy = untouched;
    EXPECT_NE(copy.contentStamp(), copyStamp);
    // Moves: neither side keeps the stamp of the contents before.
    const ContentStamp before = grid.contentStamp();
    OccupancyGrid<3> moved = std::move(grid);
    EXPECT_NE(moved.contentStamp(), before);
    EXPECT_NE(grid.contentStamp(), before);
    OccupancyGrid<3> target({2, 2, 2}, 1.0, Eigen::Vector3d::Zero());
    const ContentStamp targetBefore = target.contentStamp();
    const ContentStamp movedBefore = moved.contentStamp();
    target = std::move(moved);
    EXPECT_NE(target.contentStamp(), targetBefore);
    EXPECT_NE(target.contentStamp(), movedBefore);
    EXPECT_NE(moved.contentStamp(), movedBefore);
}

namespace
{
    /// markCellsNearBox against every cell's box distance, boxes inside, across and beyond the grid.
    template <int D>
    void nearBoxAgainstBruteForce()
    {
        using Grid = OccupancyGrid<D>;
        using Vector = typename Grid::Vector;
        typename Grid::Cell dims;
        dims.fill(9);
        dims[0] = 130;  // rows of several words
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(-2, 9), size(0, 1.5), radius(0, 2.5);
        for (int trial = 0; trial < 60; ++trial)
        {
            Grid grid(dims, 0.37, Vector::Constant(-0.4));
            Vector lo, hi;
            for (int a = 0; a < D; ++a)
            {
                lo[a] = u(rng) * (a == 0 ? 6 : 0.5);
                hi[a] = lo[a] + (trial % 5 == 0 ? 0.0 : size(rng));
            }
            const double r = trial % 7 == 0 ? 0.0 : radius(rng);
            grid.markCellsNearBox(lo, hi, r);
            const Eigen::AlignedBox<double, D> box(lo, hi);
            std::size_t mismatches = 0;
            for (std::size_t i = 0; i < grid.cellCount(); ++i)
            {
                const auto cell = grid.cellAt(i);
                const Vector min = grid.cellMin(cell);
                const Eigen::AlignedBox<double, D> cellBox(min, Vector(min.array() + grid.cellSize()));
                // r = 0: the cells holding a point of the box (half-open cells, as cellOf).
                bool expected = box.squaredExteriorDistance(cellBox) <= r * r;
                if (r == 0)
                    for (int a = 0; a < D; ++a)
                        expected = expected && lo[a] < cellBox.max()[a] && hi[a] >= cellBox.min()[a];
                mismatches += grid.occupied(cell) != expected ? 1 : 0;
            }
            EXPECT_EQ(mismatches, 0u) << "trial " << trial << " r " << r;
        }
    }
}  // namespace

TEST(OccupancyGrid, MarkCellsNearBoxMatchesBruteForce2D)
{
    nearBoxAgainstBruteForce<2>();
}
TEST(OccupancyGrid, MarkCellsNearBoxMatchesBruteForce3D)
{
    nearBoxAgainstBruteForce<3>();
}

TEST(OccupancyGrid, RowWordWritesKeepThePaddingOccupied)
{
    // 70 columns: the second word of a row holds cells 64..69 and 58 padding bits.
    OccupancyGrid<2> grid({70, 3}, 1.0, Eigen::Vector2d::Zero());
    ASSERT_EQ(grid.wordsPerRow(), 2u);
    grid.setRowWord({0, 1}, 1, 0);                      // all free, padding included as written
    grid.setRowWord({0, 2}, 0, std::uint64_t{1} << 5);  // cell (5, 2) only
    EXPECT_EQ(grid.rowWords({0, 1})[1], ~std::uint64_t{0} << 6) << "padding bits past column 69 stay set";
    for (int x = 0; x < 70; ++x)
    {
        EXPECT_EQ(grid.occupied({x, 2}), x == 5) << x;
        EXPECT_FALSE(grid.occupied({x, 1})) << x;
    }
    EXPECT_EQ(grid.occupiedCount(), 1u);
}
