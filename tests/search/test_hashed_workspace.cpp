// The hashed search records (src/search/hashed_workspace.h) against a std::unordered_map that
// holds what each record must contain, through growth and across queries; and the 3D JPS
// successor cache (src/search/successor_cache.h) likewise.

#include "search/hashed_workspace.h"
#include "search/successor_cache.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <random>
#include <unordered_map>

using namespace aoctomap::search_detail;

namespace
{
    struct Payload
    {
        std::uint32_t tag = 0;
    };
    using Workspace = HashedSearchWorkspace<Payload>;
}  // namespace

TEST(HashedWorkspace, RecordsSurviveGrowthAndMatchAMap)
{
    Workspace ws;
    std::mt19937 rng(7);
    // Queries of changing size: each starts on a small table again, over the stale slots of
    // the larger ones before it.
    const std::array<int, 4> touches{60000, 500, 20000, 60000};
    for (int query = 0; query < 4; ++query)
    {
        ws.begin(std::size_t{1} << 30);
        std::unordered_map<std::uint32_t, std::uint32_t> expected;
        // Far more cells than the first table holds, so it doubles several times in one query;
        // neighbouring cells (the hash keeps runs of x together) and far ones alike.
        std::uniform_int_distribution<std::uint32_t> far(0, (1u << 30) - 1);
        for (int i = 0; i < touches[query]; ++i)
        {
            const std::uint32_t cell = i % 3 == 0 ? far(rng) : static_cast<std::uint32_t>(1000 * query + i / 3);
            auto &record = ws.node(cell);
            if (!ws.seen(record))
            {
                ws.open(record, cell, 0.5 * i, cell ^ 1u, 0.0);
                record.payload.tag = static_cast<std::uint32_t>(i);
                expected[cell] = static_cast<std::uint32_t>(i);
            }
            else
                ASSERT_EQ(record.payload.tag, expected.at(cell)) << "cell " << cell;
        }
        for (const auto &[cell, tag] : expected)
        {
            const auto &record = ws.node(cell);
            ASSERT_TRUE(ws.seen(record)) << "cell " << cell << " lost in query " << query;
            EXPECT_EQ(record.payload.tag, tag);
            EXPECT_EQ(record.g, 0.5 * tag);
            EXPECT_EQ(record.parent, cell ^ 1u);
            EXPECT_FALSE(ws.closed(record));
        }
    }
}

TEST(HashedWorkspace, ASmallQueryAfterALargeOneUsesASmallTable)
{
    // The records of a small query must sit together, not spread over the table a large query
    // before it grew (every lookup would be a cache miss).
    Workspace ws;
    ws.begin(std::size_t{1} << 30);
    for (std::uint32_t cell = 0; cell < 100000; ++cell)
        ws.open(ws.node(cell * 7919u), cell * 7919u, 1.0, 0, 0.0);
    EXPECT_GE(ws.capacity(), 200000u);
    ws.begin(std::size_t{1} << 30);
    for (std::uint32_t cell = 0; cell < 100; ++cell)
        ws.open(ws.node(cell), cell, 1.0, 0, 0.0);
    EXPECT_LE(ws.capacity(), 4096u);
}

TEST(HashedWorkspace, ANewQuerySeesNoRecordOfTheLast)
{
    Workspace ws;
    ws.begin(100);
    for (std::uint32_t cell = 0; cell < 100; ++cell)
    {
        auto &record = ws.node(cell);
        ws.open(record, cell, cell, cell, 0.0);
        ws.close(record);
        EXPECT_TRUE(ws.closed(ws.node(cell)));
    }
    ws.begin(100);
    for (std::uint32_t cell = 0; cell < 100; ++cell)
    {
        EXPECT_FALSE(ws.seen(ws.node(cell))) << "cell " << cell;
        EXPECT_FALSE(ws.closed(ws.node(cell)));
    }
}

TEST(HashedWorkspace, ParentChainFollowsTheRecords)
{
    struct LineGrid
    {
        std::array<int, 1> cellAt(std::uint32_t index) const { return {static_cast<int>(index)}; }
    };
    Workspace ws;
    ws.begin(1000);
    // 900 <- 600 <- 300 <- 0: the chain from the start (0) to the goal (900).
    for (std::uint32_t cell = 0; cell <= 900; cell += 300)
        ws.open(ws.node(cell), cell, cell, cell == 0 ? 0 : cell - 300, 0.0);
    std::vector<std::array<int, 1>> chain;
    ws.parentChain(LineGrid{}, 0, 900, chain);
    const std::vector<std::array<int, 1>> expected{{0}, {300}, {600}, {900}};
    EXPECT_EQ(chain, expected);
}

TEST(HashedWorkspace, TooLargeGridIsRejected)
{
    Workspace ws;
    EXPECT_THROW(ws.begin(std::size_t{1} << 32), aoctomap::InvalidArgument);
}

TEST(SuccessorCache, ComputesEachKeyOnceAndMatchesAMap)
{
    // Windows that differ in one bit or only in their direction, through several doublings.
    SuccessorCache cache;
    std::map<std::pair<std::uint64_t, int>, std::uint32_t> expected;
    std::mt19937_64 rng(11);
    int computed = 0;
    for (int i = 0; i < 50000; ++i)
    {
        const std::uint64_t window = i % 2 == 0 ? rng() : std::uint64_t{1} << (i % 64);
        const int code = static_cast<int>(rng() % 27);
        const std::uint32_t value = static_cast<std::uint32_t>(rng());
        const std::uint32_t got = cache.get(window, code, [&] {
            ++computed;
            return value;
        });
        const auto [it, inserted] = expected.try_emplace({window, code}, value);
        ASSERT_EQ(got, it->second) << "window " << window << ", direction " << code;
    }
    EXPECT_EQ(static_cast<std::size_t>(computed), expected.size());
    EXPECT_EQ(cache.size(), expected.size());
}
