// Algorithm 3 per leaf, leaves in parallel.

#include "aoctomap/downsampling/hull_downsampling.h"

#include "aoctomap/error.h"

#include "../geometry/hull_kernels.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <string>

namespace aoctomap
{
    namespace
    {
        using geometry_detail::CgalPoint;
        using geometry_detail::ExtremalHullInterior;
        using geometry_detail::toCgal;

        template <int D>
        using Vector = Eigen::Matrix<double, D, 1>;

        /// Buffers of one worker, reused from leaf to leaf.
        template <int D>
        struct LeafScratch
        {
            std::vector<std::uint32_t> slots;
            std::vector<std::size_t> distinct;
            std::vector<CgalPoint<D>> cgalPoints, extremal;
            std::vector<std::size_t> extremalPositions;
            std::array<std::vector<CgalPoint<D>>, (1 << D)> groupPoints;
            std::array<std::vector<std::size_t>, (1 << D)> groupPositions;
            geometry_detail::HullScratch hull;
            std::vector<std::size_t> vertices, kept;
            std::vector<char> keptMark;  // by position among the distinct points
            std::vector<CgalPoint<D>> keptPoints;
            TriangleMesh leafMesh;
        };

        /// Keeps in scratch.cgalPoints the first of each set of equal points, in order, and their
        /// positions before into scratch.distinct. Scans repeat points (room_scan1 holds each
        /// twice), every later step costs per point, and a copy of a hull vertex ends each test
        /// against the faces through it in the exact predicate. An open-addressing table of ranks
        /// (linear probing, at most half full) keyed by the coordinates' bits: -0 and 0 key apart,
        /// and such a pair stays, as any pair of equal points would without this step.
        template <int D>
        void keepFirstOfEqualPoints(LeafScratch<D> &scratch)
        {
            constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
            constexpr std::array<std::uint64_t, 3> kMultipliers{0x9E3779B97F4A7C15ull, 0xC2B2AE3D27D4EB4Full,
                                                                0x165667B19E3779F9ull};
            std::vector<CgalPoint<D>> &pts = scratch.cgalPoints;
            const std::size_t n = pts.size();
            int bits = 4;
            while ((std::size_t{1} << bits) < 2 * n)
                ++bits;
            const std::size_t mask = (std::size_t{1} << bits) - 1;
            scratch.slots.assign(mask + 1, kEmpty);
            scratch.distinct.resize(n);
            std::size_t m = 0;
            for (std::size_t i = 0; i < n; ++i)
            {
                const CgalPoint<D> p = pts[i];
                std::uint64_t key = 0;
                for (int axis = 0; axis < D; ++axis)
                    key ^= std::bit_cast<std::uint64_t>(p[axis]) * kMultipliers[axis];
                std::size_t at = static_cast<std::size_t>(key >> (64 - bits));
                bool repeated = false;
                for (; scratch.slots[at] != kEmpty && !repeated; at = (at + 1) & mask)
                    repeated = pts[scratch.slots[at]] == p;
                if (repeated)
                    continue;
                scratch.slots[at] = static_cast<std::uint32_t>(m);
                scratch.distinct[m] = i;
                pts[m++] = p;
            }
            scratch.distinct.resize(m);
            pts.resize(m);
        }

        /// Algorithm 3 on one leaf: scratch.kept = the positions in points of the kept ones,
        /// ascending. Of equal points only the first takes part (step 4 keeps no other).
        template <int D>
        void keepLeafHullPoints(Span<const Vector<D>> points, const Vector<D> &centre, LeafScratch<D> &scratch)
        {
            scratch.kept.clear();
            if (points.size() <= 1)
            {
                if (points.size() == 1)
                    scratch.kept.push_back(0);
                return;
            }
            // Step 1: the extremal points along each axis, the first one on ties. Where that pass
            // sees a repeated point, the copies go: a hashing pass over every leaf cost scans
            // without copies 10-12% of the downsampling.
            scratch.cgalPoints.resize(points.size());
            for (std::size_t i = 0; i < points.size(); ++i)
                scratch.cgalPoints[i] = toCgal<D>(points[i]);
            bool repeats = false;
            geometry_detail::axisExtremalPositions<D>(scratch.cgalPoints, scratch.extremalPositions, &repeats);
            if (repeats)
            {
                // An extremal point is the first of its copies: its rank among the first ones.
                keepFirstOfEqualPoints<D>(scratch);
                for (std::size_t &position : scratch.extremalPositions)
                    position = static_cast<std::size_t>(
                        std::lower_bound(scratch.distinct.begin(), scratch.distinct.end(), position) - scratch.distinct.begin());
            }
            const std::size_t n = scratch.cgalPoints.size();
            const auto inputPosition = [&](std::size_t i) {
                return repeats ? scratch.distinct[i] : i;
            };
            scratch.extremal.clear();
            for (std::size_t position : scratch.extremalPositions)
                scratch.extremal.push_back(scratch.cgalPoints[position]);

            // Steps 2 and 3: drop the interior of conv(E), group the rest by the sides of the centre.
            // When every point is extremal (small leaves), each lies on a bound of the leaf, so
            // none is inside conv(E) and the planes need not be found.
            static const std::vector<CgalPoint<D>> kNoPoints;
            const ExtremalHullInterior<D> interior(scratch.extremalPositions.size() == n ? kNoPoints : scratch.extremal);
            for (int g = 0; g < (1 << D); ++g)
            {
                scratch.groupPoints[g].clear();
                scratch.groupPositions[g].clear();
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                if (interior.contains(scratch.cgalPoints[i]))
                    continue;
                int group = 0;
                for (int axis = 0; axis < D; ++axis)
                    group |= (points[inputPosition(i)][axis] >= centre[axis] ? 1 : 0) << axis;
                scratch.groupPoints[group].push_back(scratch.cgalPoints[i]);
                scratch.groupPositions[group].push_back(i);
            }

            // Step 4: the hull vertices of every group, marked, then read in order (a pass over
            // the leaf's points costs less than sorting what the groups keep).
            scratch.keptMark.assign(n, 0);
            for (int g = 0; g < (1 << D); ++g)
            {
                if (scratch.groupPoints[g].empty())
                    continue;
                geometry_detail::extremePositions(scratch.groupPoints[g], scratch.hull, scratch.vertices);
                for (std::size_t vertex : scratch.vertices)
                    scratch.keptMark[scratch.groupPositions[g][vertex]] = 1;
            }
            for (std::size_t i = 0; i < n; ++i)
                if (scratch.keptMark[i] != 0)
                    scratch.kept.push_back(inputPosition(i));
        }

        /// Leaves per task: enough work to amortise scheduling, and a fixed cut so that the output
        /// order is the same for any number of threads.
        constexpr std::size_t kLeavesPerChunk = 64;

        struct ChunkOutput
        {
            std::vector<std::uint32_t> kept;
            TriangleMesh mesh;
        };

        void appendMesh(const TriangleMesh &part, TriangleMesh &mesh)
        {
            const int offset = static_cast<int>(mesh.vertices.size());
            mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
            for (const auto &t : part.triangles)
                mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
        }

        /// Appends the hull surface of the leaf's kept points (scratch.kept, positions in points):
        /// a solid hull as its surface, a flat one (a wall patch) as a fan over its polygon, fewer
        /// than three non-collinear points as nothing.
        void appendLeafMesh(Span<const Eigen::Vector3d> points, LeafScratch<3> &scratch, TriangleMesh &mesh)
        {
            scratch.keptPoints.clear();
            for (std::size_t position : scratch.kept)
                scratch.keptPoints.push_back(toCgal<3>(points[position]));
            TriangleMesh &leafMesh = scratch.leafMesh;
            geometry_detail::hullSurface(scratch.keptPoints, scratch.hull, scratch.vertices, leafMesh.triangles, true);
            if (leafMesh.triangles.empty())
                return;
            leafMesh.vertices.clear();
            for (std::size_t position : scratch.vertices)
            {
                const auto &p = scratch.keptPoints[position];
                leafMesh.vertices.emplace_back(p.x(), p.y(), p.z());
            }
            appendMesh(leafMesh, mesh);
        }
    }  // namespace

    template <int D>
    std::vector<std::size_t> leafHullPoints(Span<const Vector<D>> points, const Vector<D> &centre)
    {
        for (std::size_t i = 0; i < points.size(); ++i)
            if (!points[i].allFinite())
                throw InvalidArgument("leafHullPoints: point " + std::to_string(i) + " has a non-finite coordinate");
        if (!centre.allFinite())
            throw InvalidArgument("leafHullPoints: the centre has a non-finite coordinate");
        LeafScratch<D> scratch;
        keepLeafHullPoints<D>(points, centre, scratch);
        return scratch.kept;
    }

    template <int D>
    HullDownsampleResult hullDownsample(const AdaptiveTree<D> &tree, const HullDownsampleOptions &options)
    {
        if (options.threads < 0)
            throw InvalidArgument("hullDownsample: threads " + std::to_string(options.threads) +
                                  ": expected 0 (every core) or a positive count");
        if (options.meshes && D != 3)
            throw InvalidArgument("hullDownsample: meshes are hull surfaces, which need a 3D tree");

        std::vector<typename AdaptiveTree<D>::NodeIndex> leaves;
        leaves.reserve(tree.leafCount());
        tree.forEachLeaf([&](typename AdaptiveTree<D>::NodeIndex leaf) { leaves.push_back(leaf); });
        const std::size_t chunks = (leaves.size() + kLeavesPerChunk - 1) / kLeavesPerChunk;
        std::vector<ChunkOutput> outputs(chunks);

        // One scratch per worker for the whole call: buffers grown once, not once per chunk.
        tbb::enumerable_thread_specific<LeafScratch<D>> scratches;
        const auto runChunk = [&](std::size_t chunk) {
            LeafScratch<D> &scratch = scratches.local();
            ChunkOutput &out = outputs[chunk];
            const std::size_t last = std::min(leaves.size(), (chunk + 1) * kLeavesPerChunk);
            for (std::size_t l = chunk * kLeavesPerChunk; l < last; ++l)
            {
                const auto leaf = leaves[l];
                const Span<const Vector<D>> points = tree.leafPoints(leaf);
                const Span<const std::uint32_t> inputIndex = tree.leafInputIndices(leaf);
                keepLeafHullPoints<D>(points, tree.splitBoundary(leaf).center(), scratch);
                const std::size_t first = out.kept.size();
                for (std::size_t position : scratch.kept)
                    out.kept.push_back(inputIndex[position]);
                // A tree as built holds each leaf's points in input order; updates may not.
                const auto leafKept = out.kept.begin() + static_cast<std::ptrdiff_t>(first);
                if (!std::is_sorted(leafKept, out.kept.end()))
                    std::sort(leafKept, out.kept.end());
                if constexpr (D == 3)
                    if (options.meshes)
                        appendLeafMesh(points, scratch, out.mesh);
            }
        };

        tbb::task_arena arena(options.threads == 0 ? tbb::task_arena::automatic : options.threads);
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1), [&](const tbb::blocked_range<std::size_t> &range) {
                for (std::size_t chunk = range.begin(); chunk != range.end(); ++chunk)
                    runChunk(chunk);
            });
        });

        HullDownsampleResult result;
        std::size_t total = 0;
        for (const ChunkOutput &out : outputs)
            total += out.kept.size();
        result.kept.reserve(total);
        for (const ChunkOutput &out : outputs)
        {
            result.kept.insert(result.kept.end(), out.kept.begin(), out.kept.end());
            appendMesh(out.mesh, result.mesh);
        }
        return result;
    }

    template HullDownsampleResult hullDownsample<2>(const AdaptiveTree<2> &, const HullDownsampleOptions &);
    template HullDownsampleResult hullDownsample<3>(const AdaptiveTree<3> &, const HullDownsampleOptions &);
    template std::vector<std::size_t> leafHullPoints<2>(Span<const Eigen::Vector2d>, const Eigen::Vector2d &);
    template std::vector<std::size_t> leafHullPoints<3>(Span<const Eigen::Vector3d>, const Eigen::Vector3d &);
}  // namespace aoctomap
