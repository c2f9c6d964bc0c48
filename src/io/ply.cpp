// PLY clouds: ascii, binary_little_endian and binary_big_endian. The vertex element's x, y, z (any
// scalar type) become the cloud; every other property and element (normals, colours, faces) is
// read past and dropped. Declared counts are checked against the bytes present before anything is
// allocated, so a header that claims billions of vertices fails fast instead of exhausting memory.

#include "aoctomap/io/point_cloud_io.h"

#include "scalar_codec.h"
#include "text_scanner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace aoctomap
{
    namespace
    {
        using io_detail::ScalarType;

        enum class PlyEncoding
        {
            Ascii,
            LittleEndian,
            BigEndian
        };

        struct PlyProperty
        {
            std::string name;
            ScalarType type = ScalarType::Float32;  ///< item type for lists
            bool isList = false;
            ScalarType countType = ScalarType::UInt8;
        };

        struct PlyElement
        {
            std::string name;
            std::uint64_t count = 0;
            std::vector<PlyProperty> properties;
            std::size_t line = 0;  ///< header line that declared it
        };

        struct PlyHeader
        {
            PlyEncoding encoding = PlyEncoding::Ascii;
            std::vector<PlyElement> elements;
            std::size_t bodyOffset = 0;
            std::size_t bodyLine = 0;  ///< lines before the body, for ascii messages
        };

        std::optional<ScalarType> plyScalarType(std::string_view name)
        {
            static constexpr std::array<std::pair<std::string_view, ScalarType>, 16> names{{
                {"char", ScalarType::Int8},
                {"int8", ScalarType::Int8},
                {"uchar", ScalarType::UInt8},
                {"uint8", ScalarType::UInt8},
                {"short", ScalarType::Int16},
                {"int16", ScalarType::Int16},
                {"ushort", ScalarType::UInt16},
                {"uint16", ScalarType::UInt16},
                {"int", ScalarType::Int32},
                {"int32", ScalarType::Int32},
                {"uint", ScalarType::UInt32},
                {"uint32", ScalarType::UInt32},
                {"float", ScalarType::Float32},
                {"float32", ScalarType::Float32},
                {"double", ScalarType::Float64},
                {"float64", ScalarType::Float64},
            }};
            for (const auto &[text, type] : names)
                if (text == name)
                    return type;
            return std::nullopt;
        }

        bool isIntegerType(ScalarType type)
        {
            return type != ScalarType::Float32 && type != ScalarType::Float64;
        }

        PlyHeader parseHeader(std::string_view bytes, const std::string &name)
        {
            io_detail::LineScanner lines(bytes, name);
            std::vector<std::string_view> words;
            std::string_view line;
            if (!lines.next(line) || line != "ply")
                throw ParseError(name, ParseError::Unit::Line, 1, "not a PLY file: expected 'ply' on the first line");
            PlyHeader header;
            bool haveFormat = false;
            while (true)
            {
                if (!lines.next(line))
                    lines.fail("header ends without 'end_header'");
                io_detail::splitWords(line, words);
                if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
                    continue;
                if (words[0] == "end_header")
                    break;
                if (words[0] == "format")
                {
                    if (words.size() != 3)
                        lines.fail("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
                    if (words[1] == "ascii")
                        header.encoding = PlyEncoding::Ascii;
                    else if (words[1] == "binary_little_endian")
                        header.encoding = PlyEncoding::LittleEndian;
                    else if (words[1] == "binary_big_endian")
                        header.encoding = PlyEncoding::BigEndian;
                    else
                        lines.fail("unknown PLY format " + io_detail::quote(words[1]) +
                                   ", expected ascii, binary_little_endian or binary_big_endian");
                    if (words[2] != "1.0")
                        lines.fail("unsupported PLY version " + io_detail::quote(words[2]) + ", expected 1.0");
                    haveFormat = true;
                }
                else if (words[0] == "element")
                {
                    std::int64_t count;
                    if (words.size() != 3 || !io_detail::parseInt(words[2], count) || count < 0)
                        lines.fail("expected 'element <name> <count>' with a count >= 0");
                    header.elements.push_back(
                        PlyElement{std::string(words[1]), static_cast<std::uint64_t>(count), {}, lines.lineNumber()});
                }
                else if (words[0] == "property")
                {
                    if (header.elements.empty())
                        lines.fail("'property' before any 'element'");
                    PlyProperty property;
                    if (words.size() == 5 && words[1] == "list")
                    {
                        const auto countType = plyScalarType(words[2]);
                        const auto itemType = plyScalarType(words[3]);
                        if (!countType || !isIntegerType(*countType))
                            lines.fail("list count type " + io_detail::quote(words[2]) + " is not an integer type");
                        if (!itemType)
                            lines.fail("unknown property type " + io_detail::quote(words[3]));
                        property = PlyProperty{std::string(words[4]), *itemType, true, *countType};
                    }
                    else if (words.size() == 3)
                    {
                        const auto type = plyScalarType(words[1]);
                        if (!type)
                            lines.fail("unknown property type " + io_detail::quote(words[1]) +
                                       ", expected char/uchar/short/ushort/int/uint/float/double");
                        property = PlyProperty{std::string(words[2]), *type, false, ScalarType::UInt8};
                    }
                    else
                        lines.fail("expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
                    header.elements.back().properties.push_back(property);
                }
                else
                    lines.fail("unknown header keyword " + io_detail::quote(words[0]));
            }
            if (!haveFormat)
                lines.fail("no 'format' line before 'end_header'");
            header.bodyOffset = lines.offset();
            header.bodyLine = lines.lineNumber();
            return header;
        }

        /// Where x, y, z sit among the vertex element's properties.
        std::array<std::size_t, 3> coordinateProperties(const PlyElement &vertex, const std::string &name)
        {
            std::array<std::size_t, 3> index{};
            const char *axes[3] = {"x", "y", "z"};
            for (int axis = 0; axis < 3; ++axis)
            {
                std::size_t i = 0;
                while (i < vertex.properties.size() && vertex.properties[i].name != axes[axis])
                    ++i;
                if (i == vertex.properties.size())
                    throw ParseError(name, ParseError::Unit::Line, vertex.line,
                                     std::string("element vertex has no property '") + axes[axis] + "'");
                if (vertex.properties[i].isList)
                    throw ParseError(name, ParseError::Unit::Line, vertex.line,
                                     std::string("vertex property '") + axes[axis] + "' is a list, expected a scalar");
                index[axis] = i;
            }
            return index;
        }

        void checkFinite(const Point3 &p, std::uint64_t vertex, const std::string &name, ParseError::Unit unit,
                         std::size_t position)
        {
            if (!p.allFinite())
                throw ParseError(name, unit, position, "vertex " + std::to_string(vertex) + " has a non-finite coordinate");
        }

        void readBinaryBody(std::string_view bytes, const PlyHeader &header, const std::string &name, PointCloud &cloud)
        {
            const bool bigEndian = header.encoding == PlyEncoding::BigEndian;
            std::size_t pos = header.bodyOffset;
            auto truncated = [&](const PlyElement &element, std::uint64_t record) -> ParseError {
                return ParseError(name, ParseError::Unit::Byte, pos,
                                  "file ends inside element '" + element.name + "' record " + std::to_string(record) + " of " +
                                      std::to_string(element.count));
            };
            for (const PlyElement &element : header.elements)
            {
                const bool isVertex = element.name == "vertex";
                std::array<std::size_t, 3> xyz{};
                if (isVertex)
                    xyz = coordinateProperties(element, name);
                bool fixedSize = true;
                std::size_t recordSize = 0;
                for (const PlyProperty &property : element.properties)
                {
                    fixedSize = fixedSize && !property.isList;
                    recordSize += io_detail::scalarSize(property.type);
                }
                if (fixedSize)
                {
                    // The whole element must be present before anything is reserved.
                    const std::size_t remaining = bytes.size() - pos;
                    if (recordSize > 0 && element.count > remaining / recordSize)
                        throw ParseError(name, ParseError::Unit::Byte, bytes.size(),
                                         "file ends inside element '" + element.name + "': " + std::to_string(element.count) +
                                             " records of " + std::to_string(recordSize) + " bytes need " +
                                             std::to_string(element.count * recordSize) + " bytes from byte " +
                                             std::to_string(pos) + ", " + std::to_string(remaining) + " present");
                    if (!isVertex)
                    {
                        pos += element.count * recordSize;
                        continue;
                    }
                    cloud.points.reserve(element.count);
                }
                std::vector<std::size_t> offsets(element.properties.size());
                for (std::uint64_t record = 0; record < element.count; ++record)
                {
                    const std::size_t recordStart = pos;
                    for (std::size_t i = 0; i < element.properties.size(); ++i)
                    {
                        const PlyProperty &property = element.properties[i];
                        offsets[i] = pos;
                        if (property.isList)
                        {
                            const std::size_t countSize = io_detail::scalarSize(property.countType);
                            if (bytes.size() - pos < countSize)
                                throw truncated(element, record);
                            const double items = io_detail::decodeScalar(bytes.data() + pos, property.countType, bigEndian);
                            if (items < 0)
                                throw ParseError(name, ParseError::Unit::Byte, pos,
                                                 "negative list length " + std::to_string(items) + " in element '" +
                                                     element.name + "'");
                            pos += countSize;
                            const std::size_t itemSize = io_detail::scalarSize(property.type);
                            if (static_cast<double>(bytes.size() - pos) < items * static_cast<double>(itemSize))
                                throw truncated(element, record);
                            pos += static_cast<std::size_t>(items) * itemSize;
                        }
                        else
                        {
                            const std::size_t size = io_detail::scalarSize(property.type);
                            if (bytes.size() - pos < size)
                                throw truncated(element, record);
                            pos += size;
                        }
                    }
                    if (isVertex)
                    {
                        Point3 p;
                        for (int axis = 0; axis < 3; ++axis)
                            p[axis] = io_detail::decodeScalar(bytes.data() + offsets[xyz[axis]],
                                                              element.properties[xyz[axis]].type, bigEndian);
                        checkFinite(p, record, name, ParseError::Unit::Byte, recordStart);
                        cloud.points.push_back(p);
                    }
                }
            }
        }

        void readAsciiBody(std::string_view bytes, const PlyHeader &header, const std::string &name, PointCloud &cloud)
        {
            io_detail::WordScanner words(io_detail::LineScanner(bytes, name, header.bodyOffset, header.bodyLine));
            std::string_view word;
            auto number = [&](const PlyElement &element, std::uint64_t record, const PlyProperty &property) {
                if (!words.next(word))
                    throw ParseError(name, ParseError::Unit::Line, words.lines().lineNumber(),
                                     "file ends inside element '" + element.name + "' record " + std::to_string(record) + " of " +
                                         std::to_string(element.count));
                double value;
                if (!io_detail::parseDouble(word, value))
                    words.fail("property '" + property.name + "': expected a number, found " + io_detail::quote(word));
                // Stored as the declared type, so ascii and binary files with the same header agree.
                return property.type == ScalarType::Float32 ? static_cast<double>(static_cast<float>(value)) : value;
            };
            for (const PlyElement &element : header.elements)
            {
                const bool isVertex = element.name == "vertex";
                std::array<std::size_t, 3> xyz{};
                if (isVertex)
                {
                    xyz = coordinateProperties(element, name);
                    // A record takes at least two bytes ("0 "), which bounds an honest count.
                    cloud.points.reserve(std::min<std::uint64_t>(element.count, (bytes.size() - header.bodyOffset) / 2));
                }
                // Records of an element without properties hold no words: nothing to read (and a
                // loop over its count, which may be 10^18, would read nothing for a long time).
                if (element.properties.empty())
                    continue;
                std::vector<double> values(element.properties.size());
                for (std::uint64_t record = 0; record < element.count; ++record)
                {
                    for (std::size_t i = 0; i < element.properties.size(); ++i)
                    {
                        const PlyProperty &property = element.properties[i];
                        values[i] = number(element, record, property);
                        if (property.isList)
                        {
                            if (values[i] < 0 || values[i] != std::floor(values[i]))
                                words.fail("list length " + io_detail::quote(word) + " is not a count");
                            for (double item = 0; item < values[i]; ++item)
                                number(element, record, property);
                        }
                    }
                    if (words.lineHasMore())
                        words.fail("element '" + element.name + "' record " + std::to_string(record) +
                                   " has more values than its " + std::to_string(element.properties.size()) + " properties");
                    if (isVertex)
                    {
                        const Point3 p(values[xyz[0]], values[xyz[1]], values[xyz[2]]);
                        checkFinite(p, record, name, ParseError::Unit::Line, words.lines().lineNumber());
                        cloud.points.push_back(p);
                    }
                }
            }
        }
    }  // namespace

    PointCloud parsePly(std::string_view bytes, const std::string &name)
    {
        const PlyHeader header = parseHeader(bytes, name);
        const auto vertex =
            std::find_if(header.elements.begin(), header.elements.end(), [](const PlyElement &e) { return e.name == "vertex"; });
        if (vertex == header.elements.end())
            throw ParseError(name, ParseError::Unit::Line, header.bodyLine, "no 'element vertex' in the header");
        PointCloud cloud;
        if (header.encoding == PlyEncoding::Ascii)
            readAsciiBody(bytes, header, name, cloud);
        else
            readBinaryBody(bytes, header, name, cloud);
        return cloud;
    }

    std::string formatPly(const PointCloud &cloud, CloudEncoding encoding, bool doublePrecision)
    {
        const char *format = nullptr;
        switch (encoding)
        {
        case CloudEncoding::Ascii:
            format = "ascii";
            break;
        case CloudEncoding::Binary:
            format = "binary_little_endian";
            break;
        case CloudEncoding::BinaryBigEndian:
            format = "binary_big_endian";
            break;
        case CloudEncoding::BinaryCompressed:
            throw InvalidArgument("PLY has no compressed encoding; use ascii, binary or binary big endian");
        }
        const char *type = doublePrecision ? "double" : "float";
        std::string out = "ply\nformat " + std::string(format) + " 1.0\ncomment aoctomap\nelement vertex " +
                          std::to_string(cloud.size()) + "\nproperty " + type + " x\nproperty " + type + " y\nproperty " + type +
                          " z\nend_header\n";
        if (encoding == CloudEncoding::Ascii)
            io_detail::appendAsciiPoints(out, cloud, doublePrecision);
        else
            io_detail::appendBinaryPoints(out, cloud, doublePrecision, encoding == CloudEncoding::BinaryBigEndian);
        return out;
    }
}  // namespace aoctomap
