#include "aoctomap/render/line_plot.h"

#include "aoctomap/render/text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace aoctomap
{
    namespace
    {
        /// A "nice" tick step (1, 2 or 5 times a power of ten) for about `count` ticks over span.
        double tickStep(double span, int count)
        {
            const double raw = span / count;
            const double power = std::pow(10.0, std::floor(std::log10(raw)));
            for (const double factor : {1.0, 2.0, 5.0, 10.0})
                if (raw <= factor * power)
                    return factor * power;
            return 10 * power;
        }

        std::string tickLabel(double value, double step)
        {
            std::ostringstream out;
            const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
            out.setf(std::ios::fixed);
            out.precision(digits);
            out << (std::abs(value) < step * 1e-9 ? 0.0 : value);
            return out.str();
        }

        struct Range
        {
            double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
            void add(double v)
            {
                if (std::isfinite(v))
                    lo = std::min(lo, v), hi = std::max(hi, v);
            }
            void pad()
            {
                if (!(lo <= hi))
                    lo = 0, hi = 1;
                if (hi - lo < 1e-12)
                    lo -= 0.5, hi += 0.5;
                const double margin = (hi - lo) * 0.05;
                lo -= margin, hi += margin;
            }
        };
    }  // namespace

    void drawLinePlot(Image &image, int left, int top, int width, int height, const LinePlotOptions &options,
                      const std::vector<PlotSeries> &series)
    {
        const Rgb ink{40, 40, 40}, grid{225, 225, 225};
        const double font = 15;
        // The plotting area inside the rectangle, leaving room for labels and the legend.
        const int x0 = left + 70, x1 = left + width - 20, y0 = top + 64,
                  y1 = top + height - 60 - 20 * static_cast<int>((series.size() + 2) / 3);
        Range xs, ys;
        for (const PlotSeries &s : series)
        {
            for (const double x : s.x)
                xs.add(x);
            for (const double y : s.y)
                ys.add(y);
        }
        xs.pad();
        ys.pad();
        if (options.yMin)
            ys.lo = *options.yMin;
        if (options.yMax)
            ys.hi = *options.yMax;
        const auto px = [&](double x) {
            return x0 + (x - xs.lo) / (xs.hi - xs.lo) * (x1 - x0);
        };
        const auto py = [&](double y) {
            return y1 - (y - ys.lo) / (ys.hi - ys.lo) * (y1 - y0);
        };

        const double yStep = tickStep(ys.hi - ys.lo, 6), xStep = tickStep(xs.hi - xs.lo, 6);
        for (double y = std::ceil(ys.lo / yStep) * yStep; y <= ys.hi + 1e-9 * yStep; y += yStep)
        {
            image.drawLine(x0, py(y), x1, py(y), grid);
            drawText(image, x0 - 6, py(y) + 5, tickLabel(y, yStep), font, ink, TextAlign::Right);
        }
        for (double x = std::ceil(xs.lo / xStep) * xStep; x <= xs.hi + 1e-9 * xStep; x += xStep)
        {
            image.drawLine(px(x), y0, px(x), y1, grid);
            drawText(image, px(x), y1 + 20, tickLabel(x, xStep), font, ink, TextAlign::Centre);
        }
        image.strokeRect(x0, y0, x1, y1, ink);
        drawText(image, (x0 + x1) / 2.0, top + 24, options.title, font + 2, ink, TextAlign::Centre);
        drawText(image, (x0 + x1) / 2.0, y1 + 42, options.xLabel, font, ink, TextAlign::Centre);
        drawText(image, left + 8, y0 - 12, options.yLabel, font, ink);

        for (std::size_t i = 0; i < series.size(); ++i)
        {
            const PlotSeries &s = series[i];
            for (std::size_t k = 0; k + 1 < std::min(s.x.size(), s.y.size()); ++k)
                if (std::isfinite(s.y[k]) && std::isfinite(s.y[k + 1]))
                    image.drawLine(px(s.x[k]), py(s.y[k]), px(s.x[k + 1]), py(s.y[k + 1]), s.colour, 2.5);
            for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k)
                if (std::isfinite(s.y[k]))
                    image.fillCircle(px(s.x[k]), py(s.y[k]), 4, s.colour);
            // Legend: three entries per row under the x label.
            const int column = static_cast<int>(i % 3), row = static_cast<int>(i / 3);
            const double lx = x0 + column * (x1 - x0) / 3.0, ly = y1 + 64 + row * 20;
            image.drawLine(lx, ly - 5, lx + 24, ly - 5, s.colour, 3);
            drawText(image, lx + 30, ly, s.name, font, ink);
        }
    }
}  // namespace aoctomap
