// PCD v0.7 clouds (PCL's format): DATA ascii, binary (records point by point) and
// binary_compressed (LZF block, fields stored one after another). Any FIELDS with their
// SIZE/TYPE/COUNT are accepted; x, y, z become the cloud. Points with a NaN coordinate are skipped,
// as PCL does for the padding of organized (WIDTH x HEIGHT) depth images; infinities are errors.

#include "aoctomap/io/point_cloud_io.h"

#include "scalar_codec.h"
#include "text_scanner.h"

#include <lzf.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace aoctomap
{
    namespace
    {
        using io_detail::ScalarType;

        enum class PcdData
        {
            Ascii,
            Binary,
            BinaryCompressed
        };

        struct PcdField
        {
            std::string name;
            std::size_t size = 4;
            char type = 'F';
            std::size_t count = 1;
            ScalarType scalar = ScalarType::Float32;
            std::size_t offset = 0;  ///< in a binary record
        };

        struct PcdHeader
        {
            std::vector<PcdField> fields;
            std::uint64_t width = 0, height = 0, points = 0;
            PcdData data = PcdData::Ascii;
            std::size_t recordSize = 0;
            std::array<std::size_t, 3> xyz{};  ///< index of the x, y, z fields
            std::size_t bodyOffset = 0;
            std::size_t bodyLine = 0;
        };

        std::optional<ScalarType> pcdScalarType(char type, std::size_t size)
        {
            switch (type)
            {
            case 'F':
                return size == 4   ? std::optional(ScalarType::Float32)
                       : size == 8 ? std::optional(ScalarType::Float64)
                                   : std::nullopt;
            case 'I':
                return size == 1   ? std::optional(ScalarType::Int8)
                       : size == 2 ? std::optional(ScalarType::Int16)
                       : size == 4 ? std::optional(ScalarType::Int32)
                       : size == 8 ? std::optional(ScalarType::Int64)
                                   : std::nullopt;
            case 'U':
                return size == 1   ? std::optional(ScalarType::UInt8)
                       : size == 2 ? std::optional(ScalarType::UInt16)
                       : size == 4 ? std::optional(ScalarType::UInt32)
                       : size == 8 ? std::optional(ScalarType::UInt64)
                                   : std::nullopt;
            default:
                return std::nullopt;
            }
        }

        /// The header's lines as read, before their fields are checked against each other.
        struct HeaderLines
        {
            std::optional<std::uint64_t> declaredPoints;
            std::size_t sizeLine = 0, typeLine = 0, countLine = 0, dataLine = 0;
            std::vector<std::string> sizeWords, typeWords, countWords;
            bool haveWidth = false, haveHeight = false, haveFields = false;
        };

        /// Reads the keyword lines up to and including DATA into header (field names, WIDTH,
        /// HEIGHT, DATA) and lines (the rest, checked later).
        HeaderLines readKeywordLines(io_detail::LineScanner &lines, PcdHeader &header)
        {
            HeaderLines read;
            std::vector<std::string_view> words;
            std::string_view line;
            auto parseCount = [&](std::string_view word, const char *key) {
                std::int64_t value;
                if (!io_detail::parseInt(word, value) || value < 0)
                    lines.fail(std::string(key) + ": expected an integer >= 0, found " + io_detail::quote(word));
                return static_cast<std::uint64_t>(value);
            };
            while (true)
            {
                if (!lines.next(line))
                    lines.fail(lines.lineNumber() == 0 ? "empty file, expected a PCD header" : "header ends without a DATA line");
                io_detail::splitWords(line, words);
                if (words.empty() || words[0].front() == '#')
                    continue;
                const std::string_view key = words[0];
                if (key == "VERSION")
                {
                    if (words.size() != 2 || (words[1] != "0.7" && words[1] != ".7"))
                        lines.fail("unsupported PCD version, expected 'VERSION 0.7'");
                }
                else if (key == "FIELDS" || key == "COLUMNS")
                {
                    if (words.size() < 2)
                        lines.fail("FIELDS names no field");
                    header.fields.clear();
                    for (std::size_t i = 1; i < words.size(); ++i)
                        header.fields.push_back(PcdField{std::string(words[i])});
                    read.haveFields = true;
                }
                else if (key == "SIZE" || key == "TYPE" || key == "COUNT")
                {
                    std::vector<std::string> &target = key == "SIZE"   ? read.sizeWords
                                                       : key == "TYPE" ? read.typeWords
                                                                       : read.countWords;
                    (key == "SIZE" ? read.sizeLine : key == "TYPE" ? read.typeLine : read.countLine) = lines.lineNumber();
                    target.assign(words.begin() + 1, words.end());
                }
                else if (key == "WIDTH")
                {
                    if (words.size() != 2)
                        lines.fail("expected 'WIDTH <n>'");
                    header.width = parseCount(words[1], "WIDTH");
                    read.haveWidth = true;
                }
                else if (key == "HEIGHT")
                {
                    if (words.size() != 2)
                        lines.fail("expected 'HEIGHT <n>'");
                    header.height = parseCount(words[1], "HEIGHT");
                    read.haveHeight = true;
                }
                else if (key == "POINTS")
                {
                    if (words.size() != 2)
                        lines.fail("expected 'POINTS <n>'");
                    read.declaredPoints = parseCount(words[1], "POINTS");
                }
                else if (key == "VIEWPOINT")
                {
                    if (words.size() != 8)
                        lines.fail("expected 'VIEWPOINT tx ty tz qw qx qy qz'");
                }
                else if (key == "DATA")
                {
                    if (words.size() != 2)
                        lines.fail("expected 'DATA ascii|binary|binary_compressed'");
                    if (words[1] == "ascii")
                        header.data = PcdData::Ascii;
                    else if (words[1] == "binary")
                        header.data = PcdData::Binary;
                    else if (words[1] == "binary_compressed")
                        header.data = PcdData::BinaryCompressed;
                    else
                        lines.fail("unknown DATA kind " + io_detail::quote(words[1]) +
                                   ", expected ascii, binary or binary_compressed");
                    read.dataLine = lines.lineNumber();
                    return read;
                }
                else
                    lines.fail("unknown header keyword " + io_detail::quote(key));
            }
        }

        /// Each field's size, type, count and offset from the SIZE, TYPE and COUNT lines.
        void describeFields(const HeaderLines &read, PcdHeader &header, const std::string &name)
        {
            const std::size_t n = header.fields.size();
            auto checkLength = [&](const std::vector<std::string> &list, std::size_t where, const char *key) {
                if (list.size() != n)
                    throw ParseError(name, ParseError::Unit::Line, where ? where : read.dataLine,
                                     std::string(key) + " has " + std::to_string(list.size()) + " entries, FIELDS has " +
                                         std::to_string(n));
            };
            checkLength(read.sizeWords, read.sizeLine, "SIZE");
            checkLength(read.typeWords, read.typeLine, "TYPE");
            if (!read.countWords.empty())
                checkLength(read.countWords, read.countLine, "COUNT");
            for (std::size_t i = 0; i < n; ++i)
            {
                PcdField &field = header.fields[i];
                std::int64_t value;
                if (!io_detail::parseInt(read.sizeWords[i], value) || value <= 0)
                    throw ParseError(name, ParseError::Unit::Line, read.sizeLine,
                                     "SIZE of field '" + field.name + "': expected 1, 2, 4 or 8, found " +
                                         io_detail::quote(read.sizeWords[i]));
                field.size = static_cast<std::size_t>(value);
                if (read.typeWords[i].size() != 1)
                    throw ParseError(name, ParseError::Unit::Line, read.typeLine,
                                     "TYPE of field '" + field.name + "': expected F, I or U, found " +
                                         io_detail::quote(read.typeWords[i]));
                field.type = read.typeWords[i][0];
                const auto scalar = pcdScalarType(field.type, field.size);
                if (!scalar)
                    throw ParseError(name, ParseError::Unit::Line, read.typeLine,
                                     "field '" + field.name + "' has TYPE " + read.typeWords[i] + " with SIZE " +
                                         read.sizeWords[i] + ", expected F 4/8, I or U 1/2/4/8");
                field.scalar = *scalar;
                if (!read.countWords.empty())
                {
                    if (!io_detail::parseInt(read.countWords[i], value) || value <= 0 || value > (1 << 20))
                        throw ParseError(name, ParseError::Unit::Line, read.countLine,
                                         "COUNT of field '" + field.name + "': expected an integer in 1..2^20, found " +
                                             io_detail::quote(read.countWords[i]));
                    field.count = static_cast<std::size_t>(value);
                }
                field.offset = header.recordSize;
                header.recordSize += field.size * field.count;
            }
        }

        PcdHeader parseHeader(std::string_view bytes, const std::string &name)
        {
            io_detail::LineScanner lines(bytes, name);
            PcdHeader header;
            const HeaderLines read = readKeywordLines(lines, header);
            if (!read.haveFields)
                lines.fail("no FIELDS line before DATA");
            if (!read.haveWidth || !read.haveHeight)
                lines.fail("WIDTH and HEIGHT must both appear before DATA");
            describeFields(read, header, name);
            const char *axes[3] = {"x", "y", "z"};
            for (int axis = 0; axis < 3; ++axis)
            {
                std::size_t i = 0;
                while (i < header.fields.size() && header.fields[i].name != axes[axis])
                    ++i;
                if (i == header.fields.size())
                    throw ParseError(name, ParseError::Unit::Line, read.dataLine,
                                     std::string("FIELDS has no '") + axes[axis] + "' field");
                if (header.fields[i].count != 1)
                    throw ParseError(name, ParseError::Unit::Line, read.countLine,
                                     std::string("field '") + axes[axis] + "' must have COUNT 1");
                header.xyz[axis] = i;
            }
            if (header.height != 0 && header.width > std::numeric_limits<std::uint64_t>::max() / header.height)
                lines.fail("WIDTH x HEIGHT overflows");
            header.points = header.width * header.height;
            if (read.declaredPoints && *read.declaredPoints != header.points)
                lines.fail("POINTS " + std::to_string(*read.declaredPoints) +
                           " differs from WIDTH x HEIGHT = " + std::to_string(header.points));
            header.bodyOffset = lines.offset();
            header.bodyLine = lines.lineNumber();
            return header;
        }

        /// Appends p unless it is NaN padding; an infinity is an error, reported by fail().
        template <typename Fail>
        void acceptPoint(const Point3 &p, PointCloud &cloud, Fail fail)
        {
            if (p.array().isNaN().any())
                return;
            if (!p.allFinite())
                fail();
            cloud.points.push_back(p);
        }

        void readAscii(std::string_view bytes, const PcdHeader &header, const std::string &name, PointCloud &cloud)
        {
            io_detail::LineScanner lines(bytes, name, header.bodyOffset, header.bodyLine);
            std::size_t valuesPerPoint = 0;
            for (const PcdField &field : header.fields)
                valuesPerPoint += field.count;
            std::vector<std::size_t> firstValue(header.fields.size());
            for (std::size_t i = 1; i < header.fields.size(); ++i)
                firstValue[i] = firstValue[i - 1] + header.fields[i - 1].count;
            cloud.points.reserve(std::min<std::uint64_t>(header.points, (bytes.size() - header.bodyOffset) / 6));
            std::vector<std::string_view> words;
            std::string_view line;
            std::uint64_t read = 0;
            const auto fail = [&lines] {
                lines.fail("point has an infinite coordinate");
            };
            while (lines.next(line))
            {
                io_detail::splitWords(line, words);
                if (words.empty())
                    continue;
                if (read == header.points)
                    lines.fail("more points than the " + std::to_string(header.points) + " the header declares");
                if (words.size() != valuesPerPoint)
                    lines.fail("expected " + std::to_string(valuesPerPoint) + " values per point, found " +
                               std::to_string(words.size()));
                Point3 p;
                for (int axis = 0; axis < 3; ++axis)
                {
                    const std::string_view word = words[firstValue[header.xyz[axis]]];
                    if (!io_detail::parseDouble(word, p[axis]))
                        lines.fail("expected a number, found " + io_detail::quote(word));
                    // Stored as the declared type, so ascii and binary files with the same header agree.
                    if (header.fields[header.xyz[axis]].scalar == ScalarType::Float32)
                        p[axis] = static_cast<float>(p[axis]);
                }
                acceptPoint(p, cloud, fail);
                ++read;
            }
            if (read != header.points)
                lines.fail("file ends after " + std::to_string(read) + " of " + std::to_string(header.points) + " points");
        }

        /// Reads x, y, z of every point from `data`, where field f of point i sits at
        /// fieldBase(f) + i * fieldStride(f) (array of structs for binary, struct of arrays for
        /// binary_compressed). fileOffset(i) is where point i's record starts in the file.
        template <typename Base, typename Stride, typename Offset>
        void decodePoints(std::string_view data, const PcdHeader &header, Base fieldBase, Stride fieldStride, Offset fileOffset,
                          const std::string &name, PointCloud &cloud)
        {
            cloud.points.reserve(header.points);
            for (std::uint64_t i = 0; i < header.points; ++i)
            {
                Point3 p;
                for (int axis = 0; axis < 3; ++axis)
                {
                    const std::size_t f = header.xyz[axis];
                    p[axis] =
                        io_detail::decodeScalar(data.data() + fieldBase(f) + i * fieldStride(f), header.fields[f].scalar, false);
                }
                acceptPoint(p, cloud, [&] {
                    throw ParseError(name, ParseError::Unit::Byte, fileOffset(i),
                                     "point " + std::to_string(i) + " has an infinite coordinate");
                });
            }
        }

        void readBinary(std::string_view bytes, const PcdHeader &header, const std::string &name, PointCloud &cloud)
        {
            const std::size_t remaining = bytes.size() - header.bodyOffset;
            if (header.recordSize > 0 && header.points > remaining / header.recordSize)
                throw ParseError(name, ParseError::Unit::Byte, bytes.size(),
                                 "file ends inside the binary data: " + std::to_string(header.points) + " points of " +
                                     std::to_string(header.recordSize) + " bytes need " +
                                     std::to_string(header.points * header.recordSize) + " bytes from byte " +
                                     std::to_string(header.bodyOffset) + ", " + std::to_string(remaining) + " present");
            decodePoints(
                bytes.substr(header.bodyOffset), header, [&](std::size_t f) { return header.fields[f].offset; },
                [&](std::size_t) { return header.recordSize; },
                [&](std::uint64_t i) { return header.bodyOffset + i * header.recordSize; }, name, cloud);
        }

        std::uint32_t readUint32(std::string_view bytes, std::size_t pos)
        {
            return static_cast<std::uint32_t>(io_detail::decodeScalar(bytes.data() + pos, ScalarType::UInt32, false));
        }

        void readCompressed(std::string_view bytes, const PcdHeader &header, const std::string &name, PointCloud &cloud)
        {
            std::size_t pos = header.bodyOffset;
            if (bytes.size() - pos < 8)
                throw ParseError(name, ParseError::Unit::Byte, pos, "file ends before the binary_compressed sizes (two uint32)");
            const std::uint32_t compressedSize = readUint32(bytes, pos);
            const std::uint32_t uncompressedSize = readUint32(bytes, pos + 4);
            pos += 8;
            const std::uint64_t expected = header.points * header.recordSize;
            if (uncompressedSize != expected)
                throw ParseError(name, ParseError::Unit::Byte, header.bodyOffset + 4,
                                 "uncompressed size " + std::to_string(uncompressedSize) + " differs from " +
                                     std::to_string(header.points) + " points x " + std::to_string(header.recordSize) +
                                     " bytes = " + std::to_string(expected));
            if (compressedSize > bytes.size() - pos)
                throw ParseError(name, ParseError::Unit::Byte, header.bodyOffset,
                                 "compressed size " + std::to_string(compressedSize) + " exceeds the " +
                                     std::to_string(bytes.size() - pos) + " bytes after it");
            // LZF expands at most about 100-fold; a larger claim is a corrupt header, refused
            // before the buffer is allocated.
            if (uncompressedSize > 128ull * compressedSize + 64)
                throw ParseError(name, ParseError::Unit::Byte, header.bodyOffset + 4,
                                 "uncompressed size " + std::to_string(uncompressedSize) + " is impossible for LZF data of " +
                                     std::to_string(compressedSize) + " bytes");
            std::string data(uncompressedSize, '\0');
            if (uncompressedSize > 0)
            {
                const unsigned int produced = lzf_decompress(bytes.data() + pos, compressedSize, data.data(), uncompressedSize);
                if (produced != uncompressedSize)
                    throw ParseError(name, ParseError::Unit::Byte, pos,
                                     "corrupt LZF data: decompressed " + std::to_string(produced) + " of " +
                                         std::to_string(uncompressedSize) + " bytes");
            }
            // Fields lie one after another, each holding all points.
            std::vector<std::size_t> base(header.fields.size());
            for (std::size_t f = 1; f < header.fields.size(); ++f)
                base[f] = base[f - 1] + header.points * header.fields[f - 1].size * header.fields[f - 1].count;
            decodePoints(
                data, header, [&](std::size_t f) { return base[f]; },
                [&](std::size_t f) { return header.fields[f].size * header.fields[f].count; },
                // Decompressed records have no file offset of their own: name the block.
                [&](std::uint64_t) { return header.bodyOffset; }, name, cloud);
        }
    }  // namespace

    PointCloud parsePcd(std::string_view bytes, const std::string &name)
    {
        const PcdHeader header = parseHeader(bytes, name);
        PointCloud cloud;
        switch (header.data)
        {
        case PcdData::Ascii:
            readAscii(bytes, header, name, cloud);
            break;
        case PcdData::Binary:
            readBinary(bytes, header, name, cloud);
            break;
        case PcdData::BinaryCompressed:
            readCompressed(bytes, header, name, cloud);
            break;
        }
        return cloud;
    }

    std::string formatPcd(const PointCloud &cloud, CloudEncoding encoding, bool doublePrecision)
    {
        const char *data = nullptr;
        switch (encoding)
        {
        case CloudEncoding::Ascii:
            data = "ascii";
            break;
        case CloudEncoding::Binary:
            data = "binary";
            break;
        case CloudEncoding::BinaryCompressed:
            data = "binary_compressed";
            break;
        case CloudEncoding::BinaryBigEndian:
            throw InvalidArgument("PCD is little endian only; use ascii, binary or binary_compressed");
        }
        const std::size_t size = doublePrecision ? 8 : 4;
        const std::string n = std::to_string(cloud.size());
        std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE " + std::to_string(size) +
                          " " + std::to_string(size) + " " + std::to_string(size) + "\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + n +
                          "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " + data + "\n";
        if (encoding == CloudEncoding::Ascii)
            io_detail::appendAsciiPoints(out, cloud, doublePrecision);
        else if (encoding == CloudEncoding::Binary)
            io_detail::appendBinaryPoints(out, cloud, doublePrecision, false);
        else
        {
            // binary_compressed stores all x, then all y, then all z.
            std::string fields;
            fields.reserve(cloud.size() * 3 * size);
            for (int axis = 0; axis < 3; ++axis)
                for (const Point3 &p : cloud.points)
                    if (doublePrecision)
                        io_detail::appendScalar(fields, p[axis], false);
                    else
                        io_detail::appendScalar(fields, static_cast<float>(p[axis]), false);
            if (fields.size() > std::numeric_limits<std::uint32_t>::max() / 2)
                throw InvalidArgument("cloud too large for PCD binary_compressed (4 GiB limit); write binary");
            // LZF's worst case grows the input by 1/16 plus a few bytes.
            std::string compressed(fields.size() + fields.size() / 16 + 64, '\0');
            unsigned int length = fields.empty() ? 0
                                                 : lzf_compress(fields.data(), static_cast<unsigned int>(fields.size()),
                                                                compressed.data(), static_cast<unsigned int>(compressed.size()));
            if (length == 0 && !fields.empty())
                throw Error("LZF compression failed");
            io_detail::appendScalar(out, static_cast<std::uint32_t>(length), false);
            io_detail::appendScalar(out, static_cast<std::uint32_t>(fields.size()), false);
            out.append(compressed.data(), length);
        }
        return out;
    }
}  // namespace aoctomap
