#include "jump_tables.h"

#include "directions.h"

#include <algorithm>
#include <climits>

namespace aoctomap::search_detail
{
    void JumpTables::build(const OccupancyGrid<2> &grid)
    {
        const int width = grid.dims()[0];
        const int height = grid.dims()[1];
        width_ = static_cast<std::size_t>(width);
        entries_.assign(width_ * static_cast<std::size_t>(height) * 8, 0);
        // Occupancy with a one-cell blocked border, so the sweeps read neighbours without bounds tests.
        const int stride = width + 2;
        std::vector<std::uint8_t> blocked(static_cast<std::size_t>(stride) * (height + 2), 1);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                blocked[static_cast<std::size_t>(y + 1) * stride + x + 1] = grid.occupied({x, y}) ? 1 : 0;
        const auto isBlocked = [&](int x, int y) {
            return blocked[static_cast<std::size_t>(y + 1) * stride + x + 1] != 0;
        };
        const auto entry = [&](int x, int y, int code) -> std::int16_t & {
            return entries_[(static_cast<std::size_t>(y) * width_ + static_cast<std::size_t>(x)) * 8 +
                            static_cast<std::size_t>(slot(code))];
        };
        // An entry depends on the one a step further along its direction, so each direction
        // sweeps from its far end; straight tables first, since diagonal ones read them.
        const auto sweep = [&](int dx, int dy, auto &&value) {
            const int code = Directions<2>::codeOf({dx, dy});
            for (int yi = 0; yi < height; ++yi)
            {
                const int y = dy > 0 ? height - 1 - yi : yi;
                for (int xi = 0; xi < width; ++xi)
                {
                    const int x = dx > 0 ? width - 1 - xi : xi;
                    if (!isBlocked(x, y))
                        entry(x, y, code) = value(x, y, code);
                }
            }
        };
        const auto extend = [](int further) {
            return static_cast<std::int16_t>(further > 0 ? further + 1 : further - 1);
        };
        for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}})
            sweep(d[0], d[1], [&](int x, int y, int code) -> std::int16_t {
                const int nx = x + d[0], ny = y + d[1];
                if (isBlocked(nx, ny))
                    return 0;
                // Forced: a cell beside the next one is free while the one beside this
                // cell (behind it) is blocked, the 2D rule of no corner cutting.
                for (int s = -1; s <= 1; s += 2)
                {
                    const int sx = d[1] * s, sy = d[0] * s;
                    if (!isBlocked(nx + sx, ny + sy) && isBlocked(x + sx, y + sy))
                        return 1;
                }
                return extend(entry(nx, ny, code));
            });
        for (const Cell d : {Cell{1, 1}, Cell{-1, 1}, Cell{1, -1}, Cell{-1, -1}})
        {
            const int alongX = Directions<2>::codeOf({d[0], 0});
            const int alongY = Directions<2>::codeOf({0, d[1]});
            sweep(d[0], d[1], [&](int x, int y, int code) -> std::int16_t {
                const int nx = x + d[0], ny = y + d[1];
                if (isBlocked(nx, ny) || isBlocked(nx, y) || isBlocked(x, ny))
                    return 0;
                if (entry(nx, ny, alongX) > 0 || entry(nx, ny, alongY) > 0)
                    return 1;
                return extend(entry(nx, ny, code));
            });
        }
    }

    bool JumpTables::jump(Cell &n, int code, const Cell &goal, int &steps) const
    {
        const int dx = code % 3 - 1;
        const int dy = code / 3 - 1;
        const int v = at(n, code);
        const int limit = v > 0 ? v : -v;
        int end = v > 0 ? v : INT_MAX;
        // Steps to the goal's column and row along this direction (<= 0 when behind or beside).
        const int toX = dx != 0 ? (goal[0] - n[0]) * dx : 0;
        const int toY = dy != 0 ? (goal[1] - n[1]) * dy : 0;
        if (dx == 0 || dy == 0)
        {
            const bool onRay = dx != 0 ? goal[1] == n[1] : goal[0] == n[0];
            const int to = dx != 0 ? toX : toY;
            if (onRay && to >= 1 && to <= limit)
                end = std::min(end, to);
        }
        else
        {
            if (toX == toY && toX >= 1 && toX <= limit)
                end = std::min(end, toX);
            // The straight sub-jumps from the cell in the goal's row (or column) reach the goal.
            if (toY >= 1 && toY <= limit && toX > toY &&
                toX - toY <= reach({n[0] + toY * dx, n[1] + toY * dy}, Directions<2>::codeOf({dx, 0})))
                end = std::min(end, toY);
            if (toX >= 1 && toX <= limit && toY > toX &&
                toY - toX <= reach({n[0] + toX * dx, n[1] + toX * dy}, Directions<2>::codeOf({0, dy})))
                end = std::min(end, toX);
        }
        if (end == INT_MAX)
            return false;
        n[0] += end * dx;
        n[1] += end * dy;
        steps = end;
        return true;
    }
}  // namespace aoctomap::search_detail
