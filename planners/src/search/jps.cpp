#include "aoctomap/search/jps.h"

#include "aoctomap/error.h"

#include "grid_access.h"
#include "hashed_workspace.h"
#include "jps_rules.h"
#include "jump_tables.h"
#include "successor_cache.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdlib>

namespace aoctomap
{
    using search_detail::Directions;
    using search_detail::loadBits;
    using search_detail::rowOf;

    namespace
    {
        /// Transposes a 64 x 64 bit matrix in place: row i's bit j (bit 0 the lowest) becomes row
        /// j's bit i. Six rounds swap the off-diagonal halves of ever smaller blocks.
        void transposeBits(std::array<std::uint64_t, 64> &rows)
        {
            std::uint64_t mask = 0x00000000FFFFFFFFULL;
            for (int width = 32; width != 0; width >>= 1, mask ^= mask << width)
                for (int k = 0; k < 64; k = ((k | width) + 1) & ~width)
                {
                    // Row k's upper block (columns width..2 width - 1) against row k + width's lower one.
                    const std::uint64_t swap = ((rows[k] >> width) ^ rows[k | width]) & mask;
                    rows[k] ^= swap << width;
                    rows[k | width] ^= swap;
                }
        }
    }  // namespace

    template <int D>
    class JumpPointSearch<D>::Impl
    {
    public:
        using Dirs = Directions<D>;

        Impl()
        {
            if constexpr (D == 2)
                table2_.assign(static_cast<std::size_t>(Dirs::kCount) << 16, kUnknown);
            for (int code = 0; code < Dirs::kCount; ++code)
            {
                properSub_[code] = dirs_.natural[code] & ~(1u << code);
                if (dirs_.support[code] >= 2)
                    diagonals_ |= 1u << code;
            }
        }

        SearchResult<D> search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal, const SearchOptions &options);

        std::vector<Cell> jumpPoints_;
        JpsOptions<D> options_;
        /// Cell-by-cell jumps along y and z stop after this many cells in 3D (JumpScan::Cells).
        static constexpr int kMaxCellJump = D == 2 ? 0 : 4;

        void setOptions(const JpsOptions<D> &options)
        {
            if (D != 2 && options.scan == JumpScan::Tables)
                throw InvalidArgument("JPS jump tables are 2D only (in 3D they would take 52 bytes a cell)");
            options_ = options;
        }

        /// JumpPointSearch::prepare.
        void prepare(const OccupancyGrid<D> &grid)
        {
            ws_.begin(grid.cellCount());
            updateCaches(grid);
        }

    private:
        static constexpr std::uint16_t kUnknown = 0xFFFF;
        static constexpr double kEps = 1e-9;

        std::uint32_t successors(const Cell &n, int code);
        bool hasForced(const Cell &n, int code);
        bool stepAllowed(const Cell &n, int code) const;
        /// `around`, when given, is the neighbourhood of n (search_detail::neighbourhood), which a
        /// diagonal step that does not jump tests its box on.
        bool jump(Cell &n, int code, int &steps, const std::uint32_t *around = nullptr);
        bool jumpFace(Cell &n, int code, int &steps);
        bool jumpDiagonal(Cell &n, int code, int &steps);
        bool jumpRow(const OccupancyGrid<D> &grid, const Cell &goal, Cell &n, int dx, int &steps, int axis);
        void updateCaches(const OccupancyGrid<D> &grid);
        void rebuildSwapped(const OccupancyGrid<D> &grid);
        std::uint32_t crossSection(const Cell &n, int axis) const;

        bool atGoal(const Cell &n) const
        {
            bool same = true;
            for (int axis = 0; axis < D; ++axis)
                same &= n[axis] == goal_[axis];
            return same;
        }

        /// The code of the unit step +1 along each axis, less the centre's.
        static constexpr std::array<int, 3> kAxisStride{1, 3, 9};
        /// A jump's end: the cell, the direction that reached it, its g and linear index.
        struct Successor
        {
            Cell cell;
            int code;
            double g;
            std::uint32_t index;
        };
        void relax(const Successor &s, std::uint32_t parent);

        const Dirs &dirs_ = Dirs::get();
        std::array<std::uint32_t, Dirs::kCount> properSub_{};
        /// The edge and corner steps (2D: the diagonals).
        std::uint32_t diagonals_ = 0;
        /// From this many diagonal steps at a node, their boxes are read from its neighbourhood.
        static constexpr int kNeighbourhoodSteps = 4;
        const OccupancyGrid<D> *grid_ = nullptr;
        Cell goal_{};
        double weight_ = 1;  // SearchOptions::heuristicWeight of the current search
        /// Directions a cell was reached by at its best cost: still to expand, and expanded.
        struct Arrivals
        {
            std::uint32_t pending = 0;
            std::uint32_t done = 0;
        };
        /// 3D: a hash table (a Warframe map's array of records would be 2.1 GB, each record a cache and
        /// TLB miss). 2D: the array, whose 6 MB for a 512 x 512 map stay mostly in cache and which
        /// was as fast or faster (room, maze and random maps, every 8th query: hashed, the medians
        /// read 0.9-1.4x and the p95 1.2-1.6x the array's).
        std::conditional_t<D == 3, search_detail::HashedSearchWorkspace<Arrivals>, search_detail::BasicSearchWorkspace<Arrivals>>
            ws_;
        /// Successor masks by (code, window): a full table in 2D (16-bit windows), a cache in 3D.
        std::vector<std::uint16_t> table2_;
        /// swapped_[a - 1]: the grid with x and axis a swapped, so that jumps along y (and z)
        /// scan 64 cells a word as jumps along x do.
        std::array<OccupancyGrid<D>, D - 1> swapped_;
        /// A row of blocked cells, read for the rows beside a jump that lie outside the grid.
        std::vector<std::uint64_t> border_;
        /// 2D only: the jump tables, when options_.scan asks for them.
        search_detail::JumpTables tables_;
        /// Whether each cache holds the contents cachedStamp_ names (each is built only when first
        /// wanted). A stamp, not a copy of the words: comparing a Warframe map's 11 MB would cost
        /// about a query's time.
        bool swappedBuilt_ = false;
        bool tablesBuilt_ = false;
        bool useTables_ = false;
        ContentStamp cachedStamp_{};
        search_detail::SuccessorCache cache3_;
    };

    template <int D>
    std::uint32_t JumpPointSearch<D>::Impl::successors(const Cell &n, int code)
    {
        if (code == Dirs::kCentre)
            return search_detail::allowedSteps<D>(search_detail::neighbourhood<D>(*grid_, n));
        const std::uint64_t window = search_detail::jpsWindow<D>(*grid_, n, code);
        if (window == 0)
            return dirs_.natural[code];
        if constexpr (D == 2)
        {
            std::uint16_t &entry = table2_[(static_cast<std::size_t>(code) << 16) | window];
            if (entry == kUnknown)
                entry = static_cast<std::uint16_t>(search_detail::jpsSuccessors<D>(window, code));
            return entry;
        }
        else
        {
            return cache3_.get(window, code, [&] { return search_detail::jpsSuccessors<D>(window, code); });
        }
    }

    template <int D>
    bool JumpPointSearch<D>::Impl::hasForced(const Cell &n, int code)
    {
        if constexpr (D == 2)
        {
            // The classic rules, which the derived rule reduces to in 2D (a test checks every
            // window): diagonal steps force nothing; a straight step forces a turn where the cell
            // beside the node is free and the one behind it, beside the parent, is blocked.
            const Cell &d = dirs_.offset[code];
            if (dirs_.support[code] != 1)
                return false;
            const int side = d[0] != 0 ? 1 : 0;
            for (int s = -1; s <= 1; s += 2)
            {
                Cell beside = n;
                beside[side] += s;
                Cell behind = beside;
                behind[0] -= d[0];
                behind[1] -= d[1];
                if (grid_->occupied(behind) && !grid_->occupied(beside))
                    return true;
            }
            return false;
        }
        else
        {
            const std::uint64_t window = search_detail::jpsWindow<D>(*grid_, n, code);
            if (window == 0)
                return false;
            return (successors(n, code) & ~dirs_.natural[code]) != 0;
        }
    }

    template <int D>
    bool JumpPointSearch<D>::Impl::stepAllowed(const Cell &n, int code) const
    {
        for (std::uint32_t cells = dirs_.box[code]; cells != 0; cells &= cells - 1)
        {
            const int c = std::countr_zero(cells);
            Cell cell = n;
            for (int axis = 0; axis < D; ++axis)
                cell[axis] += dirs_.offset[c][axis];
            if (grid_->occupied(cell))
                return false;
        }
        return true;
    }

    template <int D>
    bool JumpPointSearch<D>::Impl::jump(Cell &n, int code, int &steps, const std::uint32_t *around)
    {
        if constexpr (D == 2)
            if (useTables_ && (options_.diagonalJumps || dirs_.support[code] == 1))
                return tables_.jump(n, code, goal_, steps);
        if (!options_.diagonalJumps && dirs_.support[code] >= 2)
        {
            // Without diagonal jumps every cell a diagonal step reaches is a node; expanding it
            // runs what the jump would have run from there, so optimality is unaffected.
            if (around ? (*around & dirs_.box[code]) != 0 : !stepAllowed(n, code))
                return false;
            for (int axis = 0; axis < D; ++axis)
                n[axis] += dirs_.offset[code][axis];
            steps = 1;
            return true;
        }
        return dirs_.support[code] == 1 ? jumpFace(n, code, steps) : jumpDiagonal(n, code, steps);
    }

    template <int D>
    bool JumpPointSearch<D>::Impl::jumpRow(const OccupancyGrid<D> &grid, const Cell &goal, Cell &n, int dx, int &steps, int axis)
    {
        // Bit j of each word is cell 64 w + j. A cell can only have a forced neighbour where a
        // cell beside the node is free and the one behind it, beside the parent, is blocked (in
        // 2D that is the rule itself, in 3D a necessary condition that hasForced() then decides),
        // so `candidate` marks every cell that needs a closer look. The first set bit of
        // blocked | candidate | goal on the ray ends the scan. The words are read aligned, one
        // load per row and word; the rows beside that lie outside the grid read as blocked.
        const long wpr = static_cast<long>(grid.wordsPerRow());
        if (border_.size() < static_cast<std::size_t>(wpr))
            border_.assign(static_cast<std::size_t>(wpr), ~std::uint64_t{0});
        const long start = n[0];
        const long first = start + dx;
        if (first < 0 || first >= grid.dims()[0])
            return false;
        constexpr int kLaterals = D == 2 ? 2 : 8;
        std::array<const std::uint64_t *, kLaterals> laterals;
        {
            int count = 0;
            Cell rowCell = n;
            const int depth = D == 3 ? 1 : 0;
            for (int dz = -depth; dz <= depth; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                {
                    if (dy == 0 && dz == 0)
                        continue;
                    rowCell[1] = n[1] + dy;
                    if constexpr (D == 3)
                        rowCell[2] = n[2] + dz;
                    const std::uint64_t *lateral = rowOf<D>(grid, rowCell);
                    laterals[count++] = lateral != nullptr ? lateral : border_.data();
                }
        }
        const std::uint64_t *row = grid.rowWords(n);
        long w = first >> 6;
        const int bit = static_cast<int>(first & 63);
        // The cells of the first word that lie ahead on the ray.
        std::uint64_t ahead = dx > 0 ? ~std::uint64_t{0} << bit : ~std::uint64_t{0} >> (63 - bit);
        // Each lateral row's cell behind the current word on the ray (east: bit 63 of the word
        // before; west: bit 0 of the word after), the predecessor of the word's first cell. It
        // matters for the first word only when the ray enters at the word's edge.
        std::array<std::uint64_t, kLaterals> carry{};
        if (bit == (dx > 0 ? 0 : 63))
        {
            const long behind = w - dx;
            for (int k = 0; k < kLaterals; ++k)
                carry[k] = behind < 0 || behind >= wpr ? 1u : dx > 0 ? laterals[k][behind] >> 63 : laterals[k][behind] & 1u;
        }
        bool goalInRow = true;
        for (int other = 1; other < D; ++other)
            goalInRow &= goal[other] == n[other];
        const long goalWord = goalInRow ? goal[0] >> 6 : -1;
        while (true)
        {
            // Past the last word lies the border (a row with a multiple of 64 cells has no padding bits).
            if (w < 0 || w >= wpr)
                return false;
            const std::uint64_t blocked = row[w];
            std::uint64_t candidate = 0;
            for (int k = 0; k < kLaterals; ++k)
            {
                const std::uint64_t cells = laterals[k][w];
                const std::uint64_t behind = dx > 0 ? (cells << 1) | carry[k] : (cells >> 1) | (carry[k] << 63);
                candidate |= behind & ~cells;
                carry[k] = dx > 0 ? cells >> 63 : cells & 1u;
            }
            const std::uint64_t goalBit = w == goalWord ? std::uint64_t{1} << (goal[0] & 63) : 0;
            for (std::uint64_t stop = (blocked | candidate | goalBit) & ahead; stop != 0;)
            {
                const int j = dx > 0 ? std::countr_zero(stop) : 63 - std::countl_zero(stop);
                const std::uint64_t at = std::uint64_t{1} << j;
                if (blocked & at)
                    return false;
                n[0] = static_cast<int>(w * 64 + j);
                // In 2D the candidate test is the forced-neighbour rule itself. In 3D hasForced()
                // decides, on the grid itself: `grid` may be a swapped copy, whose x is `axis`.
                bool stops = D == 2 || (goalBit & at) != 0;
                if (!stops)
                {
                    Cell original = n;
                    std::swap(original[0], original[axis]);
                    stops = hasForced(original, Dirs::kCentre + dx * kAxisStride[axis]);
                }
                if (stops)
                {
                    steps += static_cast<int>(std::labs(n[0] - start));
                    return true;
                }
                stop &= ~at;
            }
            ahead = ~std::uint64_t{0};
            w += dx;
        }
    }

    template <int D>
    void JumpPointSearch<D>::Impl::updateCaches(const OccupancyGrid<D> &grid)
    {
        // Rebuilding, done only when the grid changed (every partition round, every polish
        // corridor), goes a 64 x 64 block of bits at a time.
        const Cell dims = grid.dims();
        bool wantTables = false;
        if constexpr (D == 2)
            wantTables = options_.scan == JumpScan::Tables && search_detail::JumpTables::fits(dims);
        // The tables answer every jump, so the copies are needed only without them.
        const bool wantSwapped = options_.scan != JumpScan::Cells && !wantTables;  // the tables fall back on the copies
        useTables_ = wantTables;
        if (!wantTables && !wantSwapped)
            return;  // nothing cached is read
        if (cachedStamp_ != grid.contentStamp())
        {
            swappedBuilt_ = tablesBuilt_ = false;
            cachedStamp_ = grid.contentStamp();
        }
        if constexpr (D == 2)
            if (wantTables && !tablesBuilt_)
            {
                tables_.build(grid);
                tablesBuilt_ = true;
            }
        if (wantSwapped && !swappedBuilt_)
        {
            rebuildSwapped(grid);
            swappedBuilt_ = true;
        }
    }

    template <int D>
    void JumpPointSearch<D>::Impl::rebuildSwapped(const OccupancyGrid<D> &grid)
    {
        const Cell dims = grid.dims();
        for (int axis = 1; axis < D; ++axis)
        {
            OccupancyGrid<D> &swapped = swapped_[axis - 1];
            Cell swappedDims = dims;
            std::swap(swappedDims[0], swappedDims[axis]);
            // Every word is written below, so a copy of the same shape is reused: a new one would
            // be fresh pages (the fine grid of a 200 m map is 145 KB), faulted in on every query.
            if (swapped.dims() != swappedDims)
                swapped = OccupancyGrid<D>(swappedDims, 1.0, OccupancyGrid<D>::Vector::Zero());
            // In 3D the axis left alone; each of its planes is transposed on its own.
            const int other = D == 3 ? 3 - axis : 0;
            const int planes = D == 3 ? dims[other] : 1;
            std::array<std::uint64_t, 64> block;
            Cell row{};
            for (int plane = 0; plane < planes; ++plane)
            {
                if constexpr (D == 3)
                    row[other] = plane;
                for (int a0 = 0; a0 < dims[axis]; a0 += 64)
                    for (std::size_t w = 0; w < grid.wordsPerRow(); ++w)
                    {
                        // Rows past the grid give the swapped rows their padding, which reads as
                        // occupied (OccupancyGrid's convention, which stops the word scans).
                        for (int i = 0; i < 64; ++i)
                        {
                            row[axis] = a0 + i;
                            block[i] = a0 + i < dims[axis] ? grid.rowWords(row)[w] : ~std::uint64_t{0};
                        }
                        transposeBits(block);
                        // Column x of the block is word a0 / 64 of the swapped row at x.
                        for (int j = 0; j < 64; ++j)
                        {
                            const int x = static_cast<int>(w * 64) + j;
                            if (x >= dims[0])
                                break;
                            row[axis] = x;
                            swapped.setRowWord(row, static_cast<std::size_t>(a0 / 64), block[j]);
                        }
                    }
            }
        }
    }

    template <int D>
    std::uint32_t JumpPointSearch<D>::Impl::crossSection(const Cell &n, int axis) const
    {
        // Occupancy of the cells beside n across `axis` (axis >= 1), x fastest: 3 bits per row,
        // the centre bit is n itself. Called at every step of a y or z jump, so the rows are
        // addressed directly and the three bits come from one word unless they straddle two.
        const std::size_t wpr = grid_->wordsPerRow();
        const long x = n[0] - 1;
        const bool oneWord = x >= 0 && (x & 63) <= 61;
        const auto bits3 = [&](const Cell &rowCell) -> std::uint32_t {
            const std::uint64_t *row = rowOf<D>(*grid_, rowCell);
            if (row == nullptr)
                return 7u;
            if (oneWord)
                return static_cast<std::uint32_t>((row[x >> 6] >> (x & 63)) & 7u);
            return static_cast<std::uint32_t>(loadBits(row, wpr, x) & 7u);
        };
        if constexpr (D == 2)
        {
            (void)axis;
            return bits3(n);
        }
        else
        {
            const int other = axis == 1 ? 2 : 1;
            Cell rowCell = n;
            std::uint32_t bits = 0;
            for (int k = -1; k <= 1; ++k)
            {
                rowCell[other] = n[other] + k;
                bits |= bits3(rowCell) << (3 * (k + 1));
            }
            return bits;
        }
    }

    template <int D>
    bool JumpPointSearch<D>::Impl::jumpFace(Cell &n, int code, int &steps)
    {
        const Cell &d = dirs_.offset[code];
        if (d[0] != 0)
            return jumpRow(*grid_, goal_, n, d[0], steps, 0);
        const int axis = d[1] != 0 ? 1 : 2;
        if (options_.scan != JumpScan::Cells)
        {
            // Along the swapped copy's x, a word at a time like a jump along x.
            Cell t = n;
            std::swap(t[0], t[axis]);
            Cell swappedGoal = goal_;
            std::swap(swappedGoal[0], swappedGoal[axis]);
            if (!jumpRow(swapped_[axis - 1], swappedGoal, t, d[axis], steps, axis))
                return false;
            std::swap(t[0], t[axis]);
            n = t;
            return true;
        }
        // Without the copies, cell by cell:
        constexpr std::uint32_t centre = D == 2 ? 2u : 16u;
        // Same necessary condition as in jumpRow, on the cross-sections of parent and node.
        std::uint32_t previous = crossSection(n, axis);
        while (true)
        {
            Cell next = n;
            next[axis] += d[axis];
            if (next[axis] < 0 || next[axis] >= grid_->dims()[axis])
                return false;
            const std::uint32_t current = crossSection(next, axis);
            if (current & centre)
                return false;
            n = next;
            ++steps;
            if (atGoal(n) || ((previous & ~current) != 0 && hasForced(n, code)) || steps == kMaxCellJump)
                return true;
            previous = current;
        }
    }

    // Edge and corner diagonals alike: a corner's probes go along its edge and face
    // sub-directions, an edge's along its faces, so calls nest at most D deep, whatever the path.
    template <int D>
    bool JumpPointSearch<D>::Impl::jumpDiagonal(Cell &n, int code, int &steps)
    {
        const Cell &d = dirs_.offset[code];
        while (true)
        {
            if (!stepAllowed(n, code))
                return false;
            for (int axis = 0; axis < D; ++axis)
                n[axis] += d[axis];
            ++steps;
            if (atGoal(n) || hasForced(n, code))
                return true;
            for (std::uint32_t subs = properSub_[code]; subs != 0; subs &= subs - 1)
            {
                const int sub = std::countr_zero(subs);
                Cell probe = n;
                int probeSteps = 0;
                const bool found =
                    dirs_.support[sub] == 1 ? jumpFace(probe, sub, probeSteps) : jumpDiagonal(probe, sub, probeSteps);
                if (found)
                    return true;
            }
        }
    }

    template <int D>
    void JumpPointSearch<D>::Impl::relax(const Successor &s, std::uint32_t parent)
    {
        const Cell &cell = s.cell;
        const double g = s.g;
        const std::uint32_t index = s.index;
        const std::uint32_t bit = 1u << s.code;
        auto &record = ws_.node(index);
        Arrivals &arrivals = record.payload;
        if (!ws_.seen(record) || g < record.g - kEps)
        {
            ws_.open(record, index, g, parent, weight_ * octileDistance<D>(cell, goal_));
            arrivals = {bit, 0};
            return;
        }
        if (g > record.g + kEps || ((arrivals.pending | arrivals.done) & bit))
            return;
        // Reached again at the same cost from another direction: that direction has its own
        // successors, so the cell is expanded again for it.
        const bool idle = arrivals.pending == 0;
        arrivals.pending |= bit;
        if (idle)
        {
            ws_.reopen(record);
            ws_.push(search_detail::OpenEntry{record.g + weight_ * octileDistance<D>(cell, goal_), record.g, index});
        }
    }

    template <int D>
    SearchResult<D> JumpPointSearch<D>::Impl::search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                                                     const SearchOptions &options)
    {
        SearchResult<D> result;
        jumpPoints_.clear();
        weight_ = heuristicWeight(options);
        result.status = checkEndpoints<D>(grid, start, goal);
        if (result.status != SearchStatus::Found)
            return result;
        if (start == goal)
        {
            result.cost = 0.0;
            result.path = {start};
            jumpPoints_ = {start};
            return result;
        }
        grid_ = &grid;
        goal_ = goal;
        updateCaches(grid);
        ws_.begin(grid.cellCount());
        const auto startIndex = static_cast<std::uint32_t>(grid.linearIndex(start));
        const auto goalIndex = static_cast<std::uint32_t>(grid.linearIndex(goal));
        auto &startRecord = ws_.node(startIndex);
        ws_.open(startRecord, startIndex, 0.0, startIndex, weight_ * octileDistance<D>(start, goal));
        startRecord.payload = {1u << Dirs::kCentre, 0};

        const std::size_t interval = std::max<std::size_t>(1, options.stopInterval);
        bool reached = false;
        while (!ws_.empty())
        {
            const search_detail::OpenEntry top = ws_.pop();
            // Not used after the relaxations below, which may move the records (3D).
            auto &record = ws_.node(top.index);
            const double g = record.g;
            if (top.g > g + kEps || record.payload.pending == 0)
                continue;
            if (top.index == goalIndex)
            {
                reached = true;
                break;
            }
            ++result.expanded;
            if (options.stop && result.expanded % interval == 0 && options.stop())
            {
                result.status = SearchStatus::Stopped;
                return result;
            }
            const std::uint32_t arrived = record.payload.pending;
            record.payload.done |= arrived;
            record.payload.pending = 0;
            ws_.close(record);
            const Cell cell = grid.cellAt(top.index);
            std::uint32_t next = 0;
            for (std::uint32_t bits = arrived; bits != 0; bits &= bits - 1)
                next |= successors(cell, std::countr_zero(bits));
            // All jumps first, then the relaxations: the successors' records are mostly far
            // apart and out of cache, so their loads are started together instead of one by one.
            std::array<Successor, Dirs::kCount> found;
            int count = 0;
            // Diagonal steps that do not jump test their boxes on the node's neighbourhood, read
            // once (9 row loads in 3D) rather than cell by cell, where there are enough of them
            // (up to 20 at the start and after a turn; often one or two along a jump).
            const bool readAround = !options_.diagonalJumps && std::popcount(next & diagonals_) >= kNeighbourhoodSteps;
            const std::uint32_t around = readAround ? search_detail::neighbourhood<D>(grid, cell) : 0;
            for (; next != 0; next &= next - 1)
            {
                Successor &s = found[count];
                s.code = std::countr_zero(next);
                s.cell = cell;
                int steps = 0;
                if (!jump(s.cell, s.code, steps, readAround ? &around : nullptr))
                    continue;
                s.g = g + steps * dirs_.cost[s.code];
                s.index = static_cast<std::uint32_t>(grid.linearIndex(s.cell));
                ws_.prefetch(s.index);
                if constexpr (D == 2)
                    if (useTables_)
                        tables_.prefetch(s.index);
                ++count;
            }
            for (int k = 0; k < count; ++k)
                relax(found[k], top.index);
        }
        if (!reached)
        {
            result.status = SearchStatus::NoPath;
            return result;
        }
        result.status = SearchStatus::Found;
        ws_.parentChain(grid, startIndex, goalIndex, jumpPoints_);
        result.path = expandJumpPoints<D>(jumpPoints_);
        // Summed along the cells rather than per jump, so both planners round the same way.
        result.cost = pathCost<D>(result.path);
        return result;
    }

    template <int D>
    JumpPointSearch<D>::JumpPointSearch(const JpsOptions<D> &options)
      : impl_(std::make_unique<Impl>())
    {
        impl_->setOptions(options);
    }
    template <int D>
    JumpPointSearch<D>::~JumpPointSearch() = default;
    template <int D>
    JumpPointSearch<D>::JumpPointSearch(JumpPointSearch &&) noexcept = default;
    template <int D>
    JumpPointSearch<D> &JumpPointSearch<D>::operator=(JumpPointSearch &&) noexcept = default;

    template <int D>
    SearchResult<D> JumpPointSearch<D>::search(const OccupancyGrid<D> &grid, const Cell &start, const Cell &goal,
                                               const SearchOptions &options)
    {
        return impl_->search(grid, start, goal, options);
    }

    template <int D>
    void JumpPointSearch<D>::prepare(const OccupancyGrid<D> &grid)
    {
        impl_->prepare(grid);
    }

    template <int D>
    void JumpPointSearch<D>::setOptions(const JpsOptions<D> &options)
    {
        impl_->setOptions(options);
    }

    template <int D>
    const JpsOptions<D> &JumpPointSearch<D>::options() const
    {
        return impl_->options_;
    }

    template <int D>
    const std::vector<typename JumpPointSearch<D>::Cell> &JumpPointSearch<D>::jumpPoints() const
    {
        return impl_->jumpPoints_;
    }

    template <int D>
    SearchResult<D> jpsSearch(const OccupancyGrid<D> &grid, const std::array<int, D> &start, const std::array<int, D> &goal,
                              const SearchOptions &options)
    {
        JumpPointSearch<D> jps;
        return jps.search(grid, start, goal, options);
    }

    template <int D>
    std::vector<std::array<int, D>> expandJumpPoints(const std::vector<std::array<int, D>> &waypoints)
    {
        std::vector<std::array<int, D>> cells;
        if (waypoints.empty())
            return cells;
        cells.push_back(waypoints.front());
        for (std::size_t i = 1; i < waypoints.size(); ++i)
        {
            const std::array<int, D> &from = waypoints[i - 1];
            const std::array<int, D> &to = waypoints[i];
            int length = 0;
            std::array<int, D> step;
            for (int axis = 0; axis < D; ++axis)
            {
                const int delta = to[axis] - from[axis];
                step[axis] = (delta > 0) - (delta < 0);
                if (delta != 0)
                {
                    if (length != 0 && std::abs(delta) != length)
                        throw InvalidArgument("waypoints " + std::to_string(i - 1) + " and " + std::to_string(i) +
                                              " are not on a line of unit steps");
                    length = std::abs(delta);
                }
            }
            std::array<int, D> cell = from;
            for (int k = 0; k < length; ++k)
            {
                for (int axis = 0; axis < D; ++axis)
                    cell[axis] += step[axis];
                cells.push_back(cell);
            }
        }
        return cells;
    }

    template class JumpPointSearch<2>;
    template class JumpPointSearch<3>;
    template SearchResult<2> jpsSearch<2>(const OccupancyGrid<2> &, const std::array<int, 2> &, const std::array<int, 2> &,
                                          const SearchOptions &);
    template SearchResult<3> jpsSearch<3>(const OccupancyGrid<3> &, const std::array<int, 3> &, const std::array<int, 3> &,
                                          const SearchOptions &);
    template std::vector<std::array<int, 2>> expandJumpPoints<2>(const std::vector<std::array<int, 2>> &);
    template std::vector<std::array<int, 3>> expandJumpPoints<3>(const std::vector<std::array<int, 3>> &);
}  // namespace aoctomap
