#pragma once
// Internal: the scalar types of PLY and PCD records and their decoding from raw bytes in either
// byte order. memcpy-based, so unaligned records and any host byte order are handled.

#include "aoctomap/point_cloud.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace aoctomap::io_detail
{
    enum class ScalarType
    {
        Int8,
        UInt8,
        Int16,
        UInt16,
        Int32,
        UInt32,
        Int64,
        UInt64,
        Float32,
        Float64
    };

    constexpr std::size_t scalarSize(ScalarType type)
    {
        switch (type)
        {
        case ScalarType::Int8:
        case ScalarType::UInt8:
            return 1;
        case ScalarType::Int16:
        case ScalarType::UInt16:
            return 2;
        case ScalarType::Int32:
        case ScalarType::UInt32:
        case ScalarType::Float32:
            return 4;
        case ScalarType::Int64:
        case ScalarType::UInt64:
        case ScalarType::Float64:
            return 8;
        }
        return 0;
    }

    constexpr bool hostIsBigEndian()
    {
        return std::endian::native == std::endian::big;
    }

    /// The bytes at p as `type`, converted to double. p must point at scalarSize(type) bytes.
    inline double decodeScalar(const char *p, ScalarType type, bool bigEndian)
    {
        unsigned char bytes[8];
        const std::size_t n = scalarSize(type);
        std::memcpy(bytes, p, n);
        if (bigEndian != hostIsBigEndian())
            for (std::size_t i = 0; i < n / 2; ++i)
            {
                const unsigned char t = bytes[i];
                bytes[i] = bytes[n - 1 - i];
                bytes[n - 1 - i] = t;
            }
        auto as = [&bytes]<typename T>(T value) {
            std::memcpy(&value, bytes, sizeof(T));
            return static_cast<double>(value);
        };
        switch (type)
        {
        case ScalarType::Int8:
            return as(std::int8_t{});
        case ScalarType::UInt8:
            return as(std::uint8_t{});
        case ScalarType::Int16:
            return as(std::int16_t{});
        case ScalarType::UInt16:
            return as(std::uint16_t{});
        case ScalarType::Int32:
            return as(std::int32_t{});
        case ScalarType::UInt32:
            return as(std::uint32_t{});
        case ScalarType::Int64:
            return as(std::int64_t{});
        case ScalarType::UInt64:
            return as(std::uint64_t{});
        case ScalarType::Float32:
            return as(float{});
        case ScalarType::Float64:
            return as(double{});
        }
        return 0.0;
    }

    /// Appends `value` as a float or double in the given byte order.
    template <typename T>
    void appendScalar(std::string &out, T value, bool bigEndian)
    {
        char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        if (bigEndian != hostIsBigEndian())
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
            {
                const char t = bytes[i];
                bytes[i] = bytes[sizeof(T) - 1 - i];
                bytes[sizeof(T) - 1 - i] = t;
            }
        out.append(bytes, sizeof(T));
    }

    /// x, y, z of every point, point after point, as float or double.
    inline void appendBinaryPoints(std::string &out, const PointCloud &cloud, bool doublePrecision, bool bigEndian)
    {
        out.reserve(out.size() + cloud.size() * 3 * (doublePrecision ? 8 : 4));
        for (const Point3 &p : cloud.points)
            for (int axis = 0; axis < 3; ++axis)
                if (doublePrecision)
                    appendScalar(out, p[axis], bigEndian);
                else
                    appendScalar(out, static_cast<float>(p[axis]), bigEndian);
    }
}  // namespace aoctomap::io_detail
