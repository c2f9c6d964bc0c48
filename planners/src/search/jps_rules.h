#pragma once
// Which successors Jump Point Search keeps at a node, derived from first principles so that the
// same rule serves 2D and 3D under the box rule (no corner cutting).
//
// A node n reached by the step a from p = n - a keeps the successor step b (to m = n + b) unless
// a path from p to m that skips n beats p -> n -> m:
//   - a single allowed step p -> m (always cheaper than two steps), or m == p;
//   - two allowed steps p -> p + a' -> m with a' != a that are cheaper, or equally cheap with a'
//     changing more axes than a (the tie-break: larger steps first, "diagonal first").
// b is natural when it changes a subset of a's axes with the same signs; otherwise, when kept, it
// is forced. Why this is enough: take, among the optimal paths from s to g, the one whose
// sequence of step sizes is lexicographically largest. Any of its triples that the rule prunes
// could be replaced by a cheaper path (contradicting optimality) or by an equal one with a larger
// step earlier (contradicting the choice), so every triple of that path is kept, and JPS, which
// visits every kept triple through its jumps, finds its cost.
//
// All cells the rule reads lie in the box around p and n: 3 + |a_i| cells on axis i, starting at
// min(p_i, n_i) - 1. That box is packed into a "window" word, bit w_0 + 4 w_1 + 16 w_2.

#include "aoctomap/grid/occupancy_grid.h"

#include <array>
#include <cstdint>

namespace aoctomap::search_detail
{
    /// The occupancy window around n for a node reached by the step with direction code `code`.
    template <int D>
    std::uint64_t jpsWindow(const OccupancyGrid<D> &grid, const std::array<int, D> &n, int code);

    /// Mask of the successor codes kept at n (the rule above), given its window. Only steps
    /// allowed from n are included.
    template <int D>
    std::uint32_t jpsSuccessors(std::uint64_t window, int code);
}  // namespace aoctomap::search_detail
