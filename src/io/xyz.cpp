// XYZ text clouds: "x y z" per line, extra numeric columns (normals, intensity) ignored, '#' starts a
// comment, blank lines skipped. Every data line must have the same number of columns.

#include "aoctomap/io/point_cloud_io.h"

#include "text_scanner.h"

#include <cmath>

namespace aoctomap
{
    PointCloud parseXyz(std::string_view text, const std::string &name)
    {
        using namespace io_detail;
        PointCloud cloud;
        LineScanner lines(text, name);
        std::vector<std::string_view> words;
        std::size_t columns = 0;
        std::string_view line;
        while (lines.next(line))
        {
            if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
                line = line.substr(0, hash);
            splitWords(line, words);
            if (words.empty())
                continue;
            if (columns == 0)
            {
                if (words.size() < 3)
                    lines.fail("expected 'x y z', found " + std::to_string(words.size()) + " column(s)");
                columns = words.size();
            }
            else if (words.size() != columns)
                lines.fail("expected " + std::to_string(columns) + " columns as on the first data line, found " +
                           std::to_string(words.size()));
            Point3 p;
            for (int axis = 0; axis < 3; ++axis)
            {
                double v;
                if (!parseDouble(words[axis], v))
                    lines.fail("column " + std::to_string(axis + 1) + ": expected a number, found " + quote(words[axis]));
                if (!std::isfinite(v))
                    lines.fail("column " + std::to_string(axis + 1) + ": coordinate " + quote(words[axis]) + " is not finite");
                p[axis] = v;
            }
            for (std::size_t extra = 3; extra < columns; ++extra)
            {
                double ignored;
                if (!parseDouble(words[extra], ignored))
                    lines.fail("column " + std::to_string(extra + 1) + ": expected a number, found " + quote(words[extra]));
            }
            cloud.points.push_back(p);
        }
        return cloud;
    }

    std::string formatXyz(const PointCloud &cloud)
    {
        std::string out;
        io_detail::appendAsciiPoints(out, cloud, true);
        return out;
    }
}  // namespace aoctomap
