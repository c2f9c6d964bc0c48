// OctoMap binary trees (.bt) as input clouds: every occupied voxel at the file's resolution becomes
// one point at its centre (pruned leaves, which stand for 2^k voxels per axis, are expanded, so the
// cloud covers exactly the occupied volume). octomap's own reader walks the node stream without
// bounds or depth checks, so the stream is validated here first (explicit stack, no recursion) and
// only a well-formed stream reaches octomap.

#include "aoctomap/io/point_cloud_io.h"

#include "text_scanner.h"

#include <octomap/OcTree.h>

#include <array>
#include <cmath>
#include <sstream>

namespace aoctomap
{
    namespace
    {
        constexpr int treeDepth = 16;  // octomap's fixed key depth

        struct BtHeader
        {
            double resolution = 0;
            std::uint64_t size = 0;
            std::size_t dataOffset = 0;
        };

        BtHeader parseHeader(std::string_view bytes, const std::string &name)
        {
            io_detail::LineScanner lines(bytes, name);
            std::string_view line;
            if (!lines.next(line) || line.rfind("# Octomap OcTree binary file", 0) != 0)
                throw ParseError(name, ParseError::Unit::Line, 1,
                                 "not an OctoMap .bt file: expected '# Octomap OcTree binary file' on the first line");
            BtHeader header;
            bool haveId = false, haveSize = false, haveRes = false;
            std::vector<std::string_view> words;
            while (true)
            {
                if (!lines.next(line))
                    lines.fail("header ends without a 'data' line");
                io_detail::splitWords(line, words);
                if (words.empty() || words[0].front() == '#')
                    continue;
                if (words[0] == "data")
                    break;
                if (words.size() != 2)
                    lines.fail("expected 'id', 'size', 'res' or 'data', found " + io_detail::quote(line));
                if (words[0] == "id")
                {
                    if (words[1] != "OcTree")
                        lines.fail("tree type " + io_detail::quote(words[1]) + " is not supported, expected OcTree");
                    haveId = true;
                }
                else if (words[0] == "size")
                {
                    std::int64_t size;
                    if (!io_detail::parseInt(words[1], size) || size < 0)
                        lines.fail("size: expected an integer >= 0, found " + io_detail::quote(words[1]));
                    header.size = static_cast<std::uint64_t>(size);
                    haveSize = true;
                }
                else if (words[0] == "res")
                {
                    if (!io_detail::parseDouble(words[1], header.resolution) || !std::isfinite(header.resolution) ||
                        header.resolution <= 0)
                        lines.fail("res: expected a resolution > 0 in metres, found " + io_detail::quote(words[1]));
                    haveRes = true;
                }
                else
                    lines.fail("unknown header keyword " + io_detail::quote(words[0]));
            }
            if (!haveId || !haveSize || !haveRes)
                lines.fail("the header needs 'id', 'size' and 'res' before 'data'");
            header.dataOffset = lines.offset();
            return header;
        }

        /// 2-bit code of child i in a node's two stream bytes (bit 2i + 1 high, bit 2i low, as
        /// octomap's writeBinaryNode sets them): 0 none, 1 free leaf, 2 occupied leaf, 3 inner node
        /// whose own bytes follow in the stream.
        int childCode(const unsigned char node[2], int i)
        {
            return (node[i / 4] >> (2 * (i % 4))) & 3;
        }

        /// Walks the node stream as octomap's reader does; returns the number of nodes and the
        /// number of voxels in occupied leaves, or throws at the first inconsistency.
        std::pair<std::uint64_t, std::uint64_t> validateStream(std::string_view bytes, std::size_t offset,
                                                               const std::string &name, std::uint64_t maxPoints)
        {
            struct Frame
            {
                unsigned char node[2];
                int depth;
                int next;
            };
            std::vector<Frame> stack;
            std::uint64_t nodes = 0, occupiedVoxels = 0;
            std::size_t pos = offset;
            auto push = [&](int depth) {
                if (bytes.size() - pos < 2)
                    throw ParseError(name, ParseError::Unit::Byte, pos,
                                     "file ends inside the node stream after " + std::to_string(nodes) + " nodes");
                stack.push_back(
                    Frame{{static_cast<unsigned char>(bytes[pos]), static_cast<unsigned char>(bytes[pos + 1])}, depth, 0});
                pos += 2;
                ++nodes;
            };
            push(0);
            // octomap reads a root without children as one occupied leaf (its binary format keeps
            // no occupancy for the root itself): the whole tree, 2^48 voxels.
            if (stack.back().node[0] == 0 && stack.back().node[1] == 0)
                throw ParseError(name, ParseError::Unit::Byte, offset,
                                 "the root has no children, which octomap reads as one occupied leaf: it expands to "
                                 "more than " +
                                     std::to_string(maxPoints) + " voxels, the limit of points read from a .bt");
            while (!stack.empty())
            {
                Frame &frame = stack.back();
                if (frame.next == 8)
                {
                    stack.pop_back();
                    continue;
                }
                const int i = frame.next++;
                const int code = childCode(frame.node, i);
                if (code == 0)
                    continue;
                const int childDepth = frame.depth + 1;
                if (code == 3)
                {
                    if (childDepth >= treeDepth)
                        throw ParseError(name, ParseError::Unit::Byte, pos,
                                         "node at depth " + std::to_string(childDepth) +
                                             " has children, but depth 16 is the finest");
                    push(childDepth);
                    continue;
                }
                ++nodes;
                if (code == 2)
                {
                    const std::uint64_t edge = std::uint64_t{1} << (treeDepth - childDepth);
                    occupiedVoxels += edge * edge * edge;
                    if (occupiedVoxels > maxPoints)
                        throw ParseError(name, ParseError::Unit::Byte, pos,
                                         "the occupied leaves expand to more than " + std::to_string(maxPoints) +
                                             " voxels, the limit of points read from a .bt");
                }
            }
            return {nodes, occupiedVoxels};
        }
    }  // namespace

    PointCloud parseOctomapBt(std::string_view bytes, const std::string &name, std::uint64_t maxPoints)
    {
        const BtHeader header = parseHeader(bytes, name);
        PointCloud cloud;
        if (header.size == 0)
            return cloud;
        const auto [nodes, occupiedVoxels] = validateStream(bytes, header.dataOffset, name, maxPoints);
        if (nodes != header.size)
            throw ParseError(name, ParseError::Unit::Byte, header.dataOffset,
                             "header says size " + std::to_string(header.size) + " but the stream holds " +
                                 std::to_string(nodes) + " nodes");

        octomap::OcTree tree(header.resolution);
        std::istringstream stream(std::string(bytes.substr(header.dataOffset)));
        tree.readBinaryData(stream);
        cloud.points.reserve(occupiedVoxels);
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            if (!tree.isNodeOccupied(*it))
                continue;
            // A leaf at depth d covers 2^(16-d) keys per axis, centred on its key.
            const int span = 1 << (treeDepth - static_cast<int>(it.getDepth()));
            const octomap::OcTreeKey key = it.getKey();
            const int lo = span / 2;
            octomap::OcTreeKey voxel;
            for (int dx = 0; dx < span; ++dx)
                for (int dy = 0; dy < span; ++dy)
                    for (int dz = 0; dz < span; ++dz)
                    {
                        voxel[0] = static_cast<octomap::key_type>(key[0] - lo + dx);
                        voxel[1] = static_cast<octomap::key_type>(key[1] - lo + dy);
                        voxel[2] = static_cast<octomap::key_type>(key[2] - lo + dz);
                        const octomap::point3d c = tree.keyToCoord(voxel);
                        cloud.points.emplace_back(c.x(), c.y(), c.z());
                    }
        }
        return cloud;
    }
}  // namespace aoctomap
