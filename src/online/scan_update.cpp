#include "aoctomap/online/scan_update.h"

#include "../tree/chunk_runner.h"
#include "../tree/radix_sort.h"
#include "aoctomap/downsampling/hull_downsampling.h"
#include "aoctomap/error.h"
#include "ray_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <tuple>

namespace aoctomap
{
    namespace
    {
        using online_detail::Directions;
        using online_detail::RayIndex;
        using online_detail::ScanArray;
        constexpr double kPi = 3.14159265358979323846;
        /// Below this many rays (or hits) a pass runs on the calling thread: starting workers
        /// would cost more than the pass.
        constexpr std::size_t kParallelRays = 4096;

        /// The options with the tree's defaults filled in, after the range checks.
        struct Settings
        {
            double rayRadius, tanAngle, margin, grazing, spacing;  // grazing = 1 / tan(grazingAngle)
            std::size_t leafBudget;
        };

        template <int D>
        Settings settle(const AdaptiveTree<D> &tree, const ScanUpdateOptions &o)
        {
            const auto finiteOrDefault = [](double v, const char *name, const char *what) {
                if (!(v == -1 || (v >= 0 && std::isfinite(v))))
                    throw InvalidArgument(std::string("scan update: ") + name + " " + std::to_string(v) + " must be " + what);
            };
            finiteOrDefault(o.rayRadius, "rayRadius", "-1 (half the leaf size) or finite and >= 0");
            finiteOrDefault(o.margin, "margin", "-1 (half the leaf size) or finite and >= 0");
            if (!(o.grazingAngle > 0 && o.grazingAngle <= kPi / 2))
                throw InvalidArgument("scan update: grazingAngle " + std::to_string(o.grazingAngle) +
                                      " must be in (0, pi/2] radians");
            finiteOrDefault(o.minSpacing, "minSpacing", "-1 (a quarter of the leaf size) or finite and >= 0");
            if (!(o.rayAngle >= 0 && o.rayAngle < kPi / 4))
                throw InvalidArgument("scan update: rayAngle " + std::to_string(o.rayAngle) + " must be in [0, pi/4) radians");
            const double leaf = tree.leafSize();
            return {o.rayRadius < 0 ? leaf / 2 : o.rayRadius,   std::tan(o.rayAngle),
                    o.margin < 0 ? leaf / 2 : o.margin,         o.grazingAngle >= kPi / 2 ? 0.0 : 1 / std::tan(o.grazingAngle),
                    o.minSpacing < 0 ? leaf / 4 : o.minSpacing, o.leafBudget};
        }

        template <int D>
        Box3 toBox3(const Eigen::AlignedBox<double, D> &box)
        {
            Box3 out;
            if (box.isEmpty())
                return out;
            Point3 lo = Point3::Zero(), hi = Point3::Zero();
            lo.head<D>() = box.min();
            hi.head<D>() = box.max();
            out.extend(lo);
            out.extend(hi);
            return out;
        }

        void merge(Box3 &into, const Box3 &box)
        {
            if (box.empty())
                return;
            into.extend(box.min);
            into.extend(box.max);
        }

        /// Sorts boxes by corner and drops repeats.
        void sortUniqueBoxes(std::vector<Box3> &boxes)
        {
            const auto key = [](const Box3 &b) {
                return std::make_tuple(b.min.x(), b.min.y(), b.min.z(), b.max.x(), b.max.y(), b.max.z());
            };
            std::sort(boxes.begin(), boxes.end(), [&](const Box3 &a, const Box3 &b) { return key(a) < key(b); });
            boxes.erase(std::unique(boxes.begin(), boxes.end(), [&](const Box3 &a, const Box3 &b) { return key(a) == key(b); }),
                        boxes.end());
        }

        /// The same for cells of the tree (SplitBoundary boxes), by an integer key: the corner's
        /// coordinates among the cells of the deepest depth present, packed x first, then the
        /// depth reversed (of two cells with one corner the smaller sorts first, as by the box).
        /// A radix sort of the keys: the comparisons of six doubles took 5% of a scan update.
        template <int D>
        void sortUniqueCells(std::vector<Box3> &cells, const AdaptiveTree<D> &tree)
        {
            constexpr int kDepthBits = 5;
            using Box = typename AdaptiveTree<D>::Box;
            if (cells.size() < 2)
                return;
            ScanArray<typename AdaptiveTree<D>::CellAddress> addresses(cells.size());
            int deepest = 0;
            for (std::size_t i = 0; i < cells.size(); ++i)
            {
                addresses[i] = tree.cellOfBox(Box(cells[i].min.head<D>(), cells[i].max.head<D>()));
                deepest = std::max(deepest, addresses[i].depth);
            }
            if (D * deepest + kDepthBits > 64 || deepest >= (1 << kDepthBits))
            {
                sortUniqueBoxes(cells);
                return;
            }
            tree_detail::PrefixRecords<std::uint64_t> order(cells.size()), buffer;
            const tree_detail::RadixDigits digits(D * deepest + kDepthBits);
            tree_detail::RadixHistograms histograms(digits);
            for (std::size_t i = 0; i < cells.size(); ++i)
            {
                const auto &address = addresses[i];
                std::uint64_t key = 0;
                for (int a = 0; a < D; ++a)
                    key = key << deepest | std::uint64_t{address.cell[static_cast<std::size_t>(a)]} << (deepest - address.depth);
                key = key << kDepthBits | static_cast<std::uint64_t>((1 << kDepthBits) - 1 - address.depth);
                order[i] = {key, static_cast<std::uint32_t>(i)};
                histograms.add(digits, key);
            }
            tree_detail::radixSort(order, buffer, digits, histograms);
            std::vector<Box3> sorted;
            sorted.reserve(cells.size());
            for (std::size_t k = 0; k < order.size(); ++k)
                if (k == 0 || order[k].prefix != order[k - 1].prefix)
                    sorted.push_back(cells[order[k].index]);
            cells.swap(sorted);
        }

        /// Where ray i's free part ends (t beyond it never clears), by the header's rule.
        double freeEnd(const Settings &s, double length)
        {
            return length - s.margin - (s.rayRadius + length * s.tanAngle) * s.grazing;
        }

        template <int D>
        double freeEnd(const RayIndex<D> &rays, const Settings &s, std::uint32_t ray)
        {
            return freeEnd(s, rays.length(ray));
        }

        /// The farthest free end of the rays no longer than `longest`: the free end grows with
        /// the length while tan(rayAngle) / tan(grazingAngle) < 1, and is negative otherwise.
        double farthestFreeEnd(const Settings &s, double longest)
        {
            return s.tanAngle * s.grazing < 1 ? freeEnd(s, longest) : -1;
        }

        /// The length below which a ray's free part ends before t = `nearest` (the free end grows
        /// with the length while tan(rayAngle) / tan(grazingAngle) < 1), less a margin for rounding;
        /// infinite when no free part reaches that far.
        double shortestReaching(const Settings &s, double nearest)
        {
            const double slope = 1 - s.tanAngle * s.grazing;
            if (!(slope > 0))
                return std::numeric_limits<double>::infinity();
            return (nearest + s.margin + s.rayRadius * s.grazing) / slope * (1 - 1e-9) - 1e-12;
        }

        /// The rays that may clear a point of the box: those among the directions around it whose
        /// free part passes within the ray's widest radius of the box's circumscribed ball (a
        /// point of the box within w(t) <= w(end) of the free part puts the centre within w(end)
        /// + the ball's radius of it). Only the bins whose longest ray's free part reaches
        /// `nearest` are read: a free part that ends before it holds no point of the box, and on a
        /// surface most bins' rays end there (a shapes-scene loop's frames: 59% fewer rays read).
        template <int D>
        void raysNearBox(const RayIndex<D> &rays, const Settings &s, const Eigen::AlignedBox<double, D> &box,
                         const Directions &around, double nearest, std::vector<std::uint32_t> &candidates)
        {
            candidates.clear();
            const Eigen::Matrix<double, D, 1> c = box.center() - rays.origin();
            const double ball = box.diagonal().norm() / 2, c2 = c.squaredNorm();
            rays.anyRayIn(around, shortestReaching(s, nearest), [&](std::uint32_t ray) {
                const double end = freeEnd(rays, s, ray);
                if (end <= 0)
                    return false;
                const double along = c.dot(rays.direction(ray)), t = std::clamp(along, 0.0, end);
                const double reach = s.rayRadius + end * s.tanAngle + ball;
                // |c - t u|^2, with a little slack so that rounding never drops a ray.
                if (c2 - 2 * t * along + t * t <= reach * reach * (1 + 1e-9) + 1e-12)
                    candidates.push_back(ray);
                return false;
            });
        }

        /// The free-space rule of the header for one map point against the candidate rays.
        template <int D>
        bool shownFree(const RayIndex<D> &rays, const Settings &s, const std::vector<std::uint32_t> &candidates,
                       const Eigen::Matrix<double, D, 1> &p)
        {
            const Eigen::Matrix<double, D, 1> v = p - rays.origin();
            const double rho2 = v.squaredNorm();
            for (const std::uint32_t ray : candidates)
            {
                const double t = v.dot(rays.direction(ray));
                if (t < 0 || t > freeEnd(rays, s, ray))
                    continue;
                const double w = s.rayRadius + t * s.tanAngle;
                if (rho2 - t * t <= w * w)
                    return true;
            }
            return false;
        }

        /// What the rays clear: the slots of the map points shown free, their leaves and the
        /// leaves' box.
        template <int D>
        struct Cleared
        {
            std::vector<std::size_t> slots;
            std::vector<typename AdaptiveTree<D>::NodeIndex> leaves;
            Eigen::AlignedBox<double, D> box;

            Cleared() { box.setEmpty(); }
        };

        /// Whether a ray's free part may reach a point of the node's box; `around` gets the
        /// directions the rays must have to do so, `nearest` the least t at which a free part can
        /// hold a point of the box.
        template <int D>
        bool raysMayReach(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex index, const RayIndex<D> &rays,
                          const Settings &s, Directions &around, double &nearest)
        {
            const auto &bounds = tree.node(index).nodeBoundary;
            const Eigen::Matrix<double, D, 1> &o = rays.origin();
            const double near = bounds.exteriorDistance(o);
            const double far = (bounds.min() - o).cwiseAbs().cwiseMax((bounds.max() - o).cwiseAbs()).norm();
            const double widest = s.rayRadius + far * s.tanAngle;
            const double alpha = near > widest ? online_detail::asinAbove(widest / near) : kPi;  // >= the angle
            // A point of the box on a ray's free part has t >= sqrt(near^2 - widest^2).
            around = rays.around(bounds, alpha);
            nearest = near > widest ? std::sqrt(near * near - widest * widest) : 0.0;
            const double reach = farthestFreeEnd(s, rays.longestIn(around));
            return reach > 0 && !(near > widest && near * near - widest * widest > reach * reach);
        }

        /// The walk below one node: it skips a node when no ray in the directions of its box has
        /// its free part reach it, and tests a leaf's points against the rays near its box.
        template <int D>
        void clearBelow(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex top, const RayIndex<D> &rays,
                        const Settings &s, Cleared<D> &out)
        {
            using Tree = AdaptiveTree<D>;
            std::vector<typename Tree::NodeIndex> stack{top};
            std::vector<std::uint32_t> candidates;
            Directions around;
            double nearest = 0;
            while (!stack.empty())
            {
                const auto index = stack.back();
                stack.pop_back();
                if (!raysMayReach(tree, index, rays, s, around, nearest))
                    continue;
                const auto &node = tree.node(index);
                if (!node.isLeaf())
                {
                    // The children's loads started together: they are tested one after the other
                    // next, and on a map the caches no longer hold (between a loop's frames the
                    // sensor and the planner run) each was a miss of its own.
                    for (const auto child : node.children)
                        if (child != Tree::kNone)
                        {
                            const char *record = reinterpret_cast<const char *>(&tree.node(child));
                            __builtin_prefetch(record);
                            __builtin_prefetch(record + sizeof(typename Tree::Node) - 1);
                            stack.push_back(child);
                        }
                    continue;
                }
                raysNearBox(rays, s, node.nodeBoundary, around, nearest, candidates);
                if (candidates.empty())
                    continue;
                const std::size_t before = out.slots.size();
                for (std::uint32_t slot = node.begin; slot < node.end; ++slot)
                    if (shownFree(rays, s, candidates, tree.point(slot)))
                        out.slots.push_back(slot);
                if (out.slots.size() > before)
                {
                    out.leaves.push_back(index);
                    out.box.extend(tree.splitBoundary(index));
                }
            }
        }

        /// The walk from the root, the subtrees a few levels down shared among the threads. The
        /// subtrees come in a fixed order, and so do the results, for any thread count.
        template <int D>
        Cleared<D> freeSlots(const AdaptiveTree<D> &tree, const RayIndex<D> &rays, const Settings &s,
                             tree_detail::ChunkRunner &runner)
        {
            using Tree = AdaptiveTree<D>;
            constexpr std::size_t kSubtrees = 256, kWalkChunks = 64;
            Cleared<D> all;
            if (tree.empty() || rays.rayCount() == 0)
                return all;
            // Breadth first from the root to about kSubtrees reachable nodes.
            std::vector<typename Tree::NodeIndex> level{tree.root()}, next;
            Directions around;
            while (level.size() < kSubtrees)
            {
                next.clear();
                bool deeper = false;
                for (const auto index : level)
                {
                    const auto &node = tree.node(index);
                    if (node.isLeaf())
                    {
                        next.push_back(index);  // for clearBelow
                        continue;
                    }
                    double nearest;
                    if (!raysMayReach(tree, index, rays, s, around, nearest))
                        continue;
                    deeper = true;
                    for (const auto child : node.children)
                        if (child != Tree::kNone)
                            next.push_back(child);
                }
                level.swap(next);
                if (!deeper)
                    break;
            }
            // Subtrees near the sensor cost far more than the others: many small chunks.
            const std::size_t chunks = runner.chunks() == 1 ? 1 : std::min<std::size_t>(level.size(), kWalkChunks);
            std::vector<Cleared<D>> parts(chunks);
            runner.forEachChunk(level.size(), chunks, [&](std::size_t chunk, std::size_t begin, std::size_t end) {
                for (std::size_t k = begin; k < end; ++k)
                    clearBelow(tree, level[k], rays, s, parts[chunk]);
            });
            for (Cleared<D> &part : parts)
            {
                all.slots.insert(all.slots.end(), part.slots.begin(), part.slots.end());
                all.leaves.insert(all.leaves.end(), part.leaves.begin(), part.leaves.end());
                if (!part.box.isEmpty())
                    all.box.extend(part.box);
            }
            return all;
        }

        /// Hashes the cell of edge 2 spacing at integer coordinates `cell`, for the scan's own
        /// near-duplicates: the points within `spacing` of a point lie in at most 2^D such cells.
        template <int D>
        std::uint64_t hashCell(const Eigen::Matrix<long long, D, 1> &cell)
        {
            std::uint64_t h = 0;
            for (int a = 0; a < D; ++a)
                h = h * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(cell[a]);
            return h;
        }

        /// The first kept hit of each cell, by cell hash: an open-addressing table (linear probing,
        /// at most half full) sized for the scan. std::unordered_map, a node allocation and a
        /// cache miss per cell, made the scan's own spacing test 1.4-1.7x slower. Cells whose hashes
        /// collide share a chain, which costs distance tests but never changes a verdict.
        class CellHeads
        {
        public:
            static constexpr std::uint32_t kEnd = ~0u;

            explicit CellHeads(std::size_t cells)
            {
                int bits = 4;
                while ((std::size_t{1} << bits) < 2 * cells)
                    ++bits;
                shift_ = 64 - bits;
                keys_.resize(std::size_t{1} << bits);
                heads_.assign(std::size_t{1} << bits, kEnd);
            }

            /// The head of the cell's chain, kEnd if none.
            std::uint32_t find(std::uint64_t key) const
            {
                for (std::size_t at = home(key);; at = (at + 1) & (heads_.size() - 1))
                    if (heads_[at] == kEnd || keys_[at] == key)
                        return heads_[at];
            }

            /// The head of the cell's chain, to be set (kEnd for a new cell).
            std::uint32_t &head(std::uint64_t key)
            {
                std::size_t at = home(key);
                while (heads_[at] != kEnd && keys_[at] != key)
                    at = (at + 1) & (heads_.size() - 1);
                keys_[at] = key;
                return heads_[at];
            }

        private:
            std::size_t home(std::uint64_t key) const
            {
                return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
            }

            ScanArray<std::uint64_t> keys_;
            ScanArray<std::uint32_t> heads_;
            int shift_ = 60;
        };

        constexpr std::uint32_t kNoSlot = ~std::uint32_t{0};

        /// Tree slots as bits, one word per 64 slots up to the last: membership at one load. A
        /// binary search among a scan's cleared slots, for each hit held back by a map point and
        /// each point of the cleared leaves, cost 5-8% of an update.
        class SlotSet
        {
        public:
            SlotSet() = default;
            explicit SlotSet(const std::vector<std::size_t> &slots)
            {
                if (slots.empty())
                    return;
                words_.assign((*std::max_element(slots.begin(), slots.end()) >> 6) + 1, 0);
                for (const std::size_t slot : slots)
                    words_[slot >> 6] |= std::uint64_t{1} << (slot & 63);
            }

            bool contains(std::size_t slot) const
            {
                return (slot >> 6) < words_.size() && (words_[slot >> 6] >> (slot & 63) & 1) != 0;
            }

        private:
            ScanArray<std::uint64_t> words_;
        };

        /// The slot of a point of `leaf` (kNone: none) within `spacing` of p, kNoSlot if none;
        /// the slots in `ignored` do not count.
        template <int D>
        std::uint32_t nearLeafPoint(const AdaptiveTree<D> &tree, typename AdaptiveTree<D>::NodeIndex leaf,
                                    const Eigen::Matrix<double, D, 1> &p, double spacing2, const SlotSet &ignored = SlotSet())
        {
            if (leaf == AdaptiveTree<D>::kNone)
                return kNoSlot;
            const auto &node = tree.node(leaf);
            for (std::uint32_t slot = node.begin; slot < node.end; ++slot)
                if ((tree.point(slot) - p).squaredNorm() <= spacing2 && !ignored.contains(slot))
                    return slot;
            return kNoSlot;
        }

        /// Each hit against the map: outside the domain, near a map point of its leaf (with that
        /// point's slot), or neither. It reads the tree only, so it runs beside the clearing, on
        /// the map before the removal; retestHeldBack then tests again the few hits whose witness
        /// was cleared.
        template <int D>
        struct MapVerdicts
        {
            enum : std::uint8_t
            {
                kKeep,
                kOutside,
                kNearMap
            };
            ScanArray<std::uint8_t> verdict;
            ScanArray<std::uint32_t> witness;  // kNearMap: the slot of a map point within spacing
            /// The hit's leaf before the removal (kNone if none was looked up), a hint for the
            /// insertion: the tree checks it.
            ScanArray<typename AdaptiveTree<D>::NodeIndex> leaf;
        };

        template <int D>
        MapVerdicts<D> testAgainstMap(const AdaptiveTree<D> &tree, const ScanArray<Eigen::Matrix<double, D, 1>> &hits,
                                      double spacing, tree_detail::ChunkRunner &runner)
        {
            const auto domain = tree.domain();
            MapVerdicts<D> out;
            out.verdict.assign(hits.size(), MapVerdicts<D>::kKeep);
            out.witness.assign(hits.size(), kNoSlot);
            out.leaf.assign(hits.size(), AdaptiveTree<D>::kNone);
            runner.forEachChunk(hits.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
                // Every hit's leaf by descents side by side, their cache misses overlapping. This
                // replaced a walk hit by hit that skipped the descent while a hit lay strictly
                // inside the leaf of the hit before (64% of them on a shapes-scene loop's
                // frames): the descents that remained, one after the other, cost more.
                if (spacing > 0)
                    tree.leavesAt(Span<const Eigen::Matrix<double, D, 1>>(hits.data() + begin, end - begin),
                                  Span<typename AdaptiveTree<D>::NodeIndex>(out.leaf.data() + begin, end - begin));
                for (std::size_t i = begin; i < end; ++i)
                {
                    // The leaves are known ahead: the first points of a leaf kLookahead hits on
                    // are on their way while this hit's leaf is read.
                    constexpr std::size_t kLookahead = 8;
                    if (i + kLookahead < end && out.leaf[i + kLookahead] != AdaptiveTree<D>::kNone)
                    {
                        const auto at = reinterpret_cast<std::uintptr_t>(&tree.point(tree.node(out.leaf[i + kLookahead]).begin));
                        __builtin_prefetch(reinterpret_cast<const void *>(at));
                        // The next line too, as an address only: the leaf may end before it.
                        __builtin_prefetch(reinterpret_cast<const void *>(at + 64));
                    }
                    if (!domain.contains(hits[i]))
                        out.verdict[i] = MapVerdicts<D>::kOutside;
                    else if (spacing > 0)
                    {
                        out.witness[i] = nearLeafPoint(tree, out.leaf[i], hits[i], spacing * spacing);
                        out.verdict[i] = out.witness[i] != kNoSlot ? MapVerdicts<D>::kNearMap : MapVerdicts<D>::kKeep;
                    }
                }
            });
            return out;
        }

        /// The hits held back by a map point that the rays clear (`cleared`) only: tested again
        /// against the other points of their leaf (the one the first test found), still before
        /// the removal, so that the verdicts are those of the cleared map.
        template <int D>
        void retestHeldBack(const AdaptiveTree<D> &tree, const ScanArray<Eigen::Matrix<double, D, 1>> &hits, double spacing,
                            const SlotSet &cleared, MapVerdicts<D> &verdicts)
        {
            for (std::size_t i = 0; i < hits.size(); ++i)
                if (verdicts.verdict[i] == MapVerdicts<D>::kNearMap && cleared.contains(verdicts.witness[i]))
                    verdicts.verdict[i] = nearLeafPoint(tree, verdicts.leaf[i], hits[i], spacing * spacing, cleared) != kNoSlot
                                              ? MapVerdicts<D>::kNearMap
                                              : MapVerdicts<D>::kKeep;
        }

        /// The hits to insert and a guess of each one's leaf.
        template <int D>
        struct HitBatch
        {
            ScanArray<Point3> points;
            ScanArray<typename AdaptiveTree<D>::NodeIndex> leafHints;
        };

        /// The hits to insert: inside the domain, and (with a spacing) not within it of a map point
        /// of their leaf (`verdicts`) or of a hit kept before them, in scan order. It reads no
        /// tree, so it runs beside the removal.
        template <int D>
        HitBatch<D> hitsToInsert(const ScanArray<Eigen::Matrix<double, D, 1>> &hits, double spacing,
                                 const MapVerdicts<D> &verdicts, ScanUpdateResult &result)
        {
            using Vector = Eigen::Matrix<double, D, 1>;
            const double spacing2 = spacing * spacing;
            constexpr auto kKeep = MapVerdicts<D>::kKeep, kOutside = MapVerdicts<D>::kOutside,
                           kNearMap = MapVerdicts<D>::kNearMap;
            const ScanArray<std::uint8_t> &verdict = verdicts.verdict;
            // From the block cache, not std::vector: a fresh mapping of a scan's worth of points
            // (over malloc's 128 KiB threshold) faulted in some 80 pages a frame, 1 ms of a
            // 5 ms update on the shapes scene.
            HitBatch<D> batch;
            batch.points.reserve(hits.size());
            batch.leafHints.reserve(hits.size());
            ScanArray<Vector> kept;
            ScanArray<std::uint32_t> next;  // kept hits by cell: a chain from cells' head
            std::size_t candidates = 0;
            for (const std::uint8_t v : verdict)
                candidates += v == kKeep ? 1 : 0;
            CellHeads cells(spacing > 0 ? candidates : 0);
            constexpr std::uint32_t kEnd = CellHeads::kEnd;
            for (std::size_t i = 0; i < hits.size(); ++i)
            {
                const Vector &h = hits[i];
                if (verdict[i] == kOutside)
                {
                    ++result.outsideDomain;
                    continue;
                }
                bool near = verdict[i] == kNearMap;
                if (spacing > 0)
                {
                    // Earlier hits in the cells that [h - spacing, h + spacing] meets.
                    Eigen::Matrix<long long, D, 1> lo, hi, own;
                    for (int a = 0; a < D; ++a)
                    {
                        lo[a] = static_cast<long long>(std::floor((h[a] - spacing) / (2 * spacing)));
                        hi[a] = static_cast<long long>(std::floor((h[a] + spacing) / (2 * spacing)));
                        own[a] = static_cast<long long>(std::floor(h[a] / (2 * spacing)));
                    }
                    for (int n = 0; !near && n < (1 << D); ++n)
                    {
                        Eigen::Matrix<long long, D, 1> cell;
                        bool repeat = false;
                        for (int a = 0; a < D; ++a)
                        {
                            cell[a] = (n >> a) & 1 ? hi[a] : lo[a];
                            repeat = repeat || ((n >> a) & 1 && hi[a] == lo[a]);
                        }
                        if (repeat)
                            continue;
                        for (std::uint32_t k = cells.find(hashCell<D>(cell)); !near && k != kEnd; k = next[k])
                            near = (kept[k] - h).squaredNorm() <= spacing2;
                    }
                    if (near)
                    {
                        ++result.nearMap;
                        continue;
                    }
                    std::uint32_t &head = cells.head(hashCell<D>(own));
                    next.push_back(head);
                    head = static_cast<std::uint32_t>(kept.size());
                    kept.push_back(h);
                }
                Point3 p = Point3::Zero();
                p.head<D>() = h;
                batch.points.push_back(p);
                batch.leafHints.push_back(verdicts.leaf[i]);
            }
            return batch;
        }

        /// Hull downsampling of every leaf of `gained` (the leaves holding an inserted point, sorted,
        /// each once) holding more than the budget.
        template <int D>
        void compactLeaves(AdaptiveTree<D> &tree, const std::vector<typename AdaptiveTree<D>::NodeIndex> &gained,
                           std::size_t budget, ScanUpdateResult &result)
        {
            using Tree = AdaptiveTree<D>;
            std::vector<typename Tree::NodeIndex> full;
            for (const auto leaf : gained)
                if (tree.node(leaf).end - tree.node(leaf).begin > budget)
                    full.push_back(leaf);
            std::vector<std::size_t> drop;
            typename Tree::Box box;
            box.setEmpty();
            for (const auto leaf : full)
            {
                const auto points = tree.leafPoints(leaf);
                std::vector<bool> keep(points.size(), false);
                for (const std::size_t k : leafHullPoints<D>(points, tree.splitBoundary(leaf).center()))
                    keep[k] = true;
                for (std::size_t k = 0; k < points.size(); ++k)
                    if (!keep[k])
                        drop.push_back(tree.node(leaf).begin + k);
                box.extend(tree.splitBoundary(leaf));
            }
            if (drop.empty())
                return;
            std::sort(drop.begin(), drop.end());
            result.compactedLeaves = full.size();
            result.compactedPoints = tree.removePointsIf(Span<const typename Tree::NodeIndex>(full),
                                                         [&](const typename Tree::Vector &, std::size_t slot) {
                                                             return std::binary_search(drop.begin(), drop.end(), slot);
                                                         });
            merge(result.changed, toBox3<D>(box));
        }
    }  // namespace

    template <int D>
    ScanUpdateResult updateWithScan(AdaptiveTree<D> &tree, const PointCloud &scan, const Point3 &origin,
                                    const ScanUpdateOptions &options)
    {
        return updateWithScan(tree, scan, origin, options, PointCloud{});
    }

    template <int D>
    ScanUpdateResult updateWithScan(AdaptiveTree<D> &tree, const PointCloud &scan, const Point3 &origin,
                                    const ScanUpdateOptions &options, const PointCloud &misses)
    {
        using Vector = Eigen::Matrix<double, D, 1>;
        const Settings settings = settle(tree, options);
        // One runner for the update's two parallel passes; it also checks the thread count.
        tree_detail::ChunkRunner runner(options.threads, scan.size() + misses.size(), kParallelRays, "scan update");
        if (!origin.allFinite())
            throw InvalidArgument("scan update: the sensor origin is not finite");
        // The rays' ends: the hits, then the misses (rays only).
        ScanArray<Vector> hits, rayEnds;
        hits.reserve(scan.size());
        for (std::size_t i = 0; i < scan.size(); ++i)
        {
            if (!scan.points[i].allFinite())
                throw InvalidArgument("scan update: hit " + std::to_string(i) + " has a non-finite coordinate");
            hits.push_back(scan.points[i].template head<D>());
        }
        if (!misses.empty())
        {
            rayEnds.reserve(hits.size() + misses.size());
            rayEnds.assign(hits.begin(), hits.end());
            for (std::size_t i = 0; i < misses.size(); ++i)
            {
                if (!misses.points[i].allFinite())
                    throw InvalidArgument("scan update: miss " + std::to_string(i) + " has a non-finite coordinate");
                rayEnds.push_back(misses.points[i].template head<D>());
            }
        }
        ScanUpdateResult result;
        // The clearing and the hits' test against the map read the tree only: side by side.
        std::optional<RayIndex<D>> rays;
        Cleared<D> free;
        MapVerdicts<D> verdicts;
        runner.both(
            [&] {
                rays.emplace(origin.template head<D>(), misses.empty() ? hits : rayEnds, runner);
                free = freeSlots(tree, *rays, settings, runner);
            },
            [&] { verdicts = testAgainstMap(tree, hits, settings.spacing, runner); });
        const SlotSet cleared(free.slots);
        if (!free.slots.empty())
            retestHeldBack(tree, hits, settings.spacing, cleared, verdicts);
        // The removal, and beside it the hits' spacing among themselves (no tree read).
        HitBatch<D> batch;
        runner.both(
            [&] {
                if (free.slots.empty())
                    return;
                // The cells of the cleared leaves, before the removal renumbers the nodes.
                for (const auto leaf : free.leaves)
                    result.changedCells.push_back(toBox3<D>(tree.splitBoundary(leaf)));
                result.cleared = tree.removePointsIf(Span<const typename AdaptiveTree<D>::NodeIndex>(free.leaves),
                                                     [&](const Vector &, std::size_t slot) { return cleared.contains(slot); });
                merge(result.changed, toBox3<D>(free.box));
            },
            [&] { batch = hitsToInsert(hits, settings.spacing, verdicts, result); });
        // The hits' leaves from their test against the map spare most descents from the root;
        // a leaf the removal took or renumbered fails the tree's check.
        const std::vector<typename AdaptiveTree<D>::NodeIndex> gained =
            tree.insert(Span<const Point3>(batch.points), Span<const typename AdaptiveTree<D>::NodeIndex>(batch.leafHints));
        result.inserted = batch.points.size();
        for (const Point3 &p : batch.points)
            result.changed.extend(p);
        for (const auto leaf : gained)
            result.changedCells.push_back(toBox3<D>(tree.splitBoundary(leaf)));
        // Compaction only touches leaves that took hits: their cells are listed already.
        if (settings.leafBudget > 0)
            compactLeaves(tree, gained, settings.leafBudget, result);
        sortUniqueCells(result.changedCells, tree);
        return result;
    }

    template ScanUpdateResult updateWithScan<2>(AdaptiveTree<2> &, const PointCloud &, const Point3 &, const ScanUpdateOptions &);
    template ScanUpdateResult updateWithScan<3>(AdaptiveTree<3> &, const PointCloud &, const Point3 &, const ScanUpdateOptions &);
    template ScanUpdateResult updateWithScan<2>(AdaptiveTree<2> &, const PointCloud &, const Point3 &, const ScanUpdateOptions &,
                                                const PointCloud &);
    template ScanUpdateResult updateWithScan<3>(AdaptiveTree<3> &, const PointCloud &, const Point3 &, const ScanUpdateOptions &,
                                                const PointCloud &);
}  // namespace aoctomap
