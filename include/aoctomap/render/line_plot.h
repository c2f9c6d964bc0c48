#pragma once
// A line chart drawn into an Image: axes with rounded ticks, grid lines, labels and a legend. For
// the benchmark and experiment plots.

#include "aoctomap/render/image.h"

#include <optional>
#include <string>
#include <vector>

namespace aoctomap
{
    struct PlotSeries
    {
        std::string name;
        Rgb colour;
        std::vector<double> x, y;  ///< equal lengths; NaN y values leave a gap
    };

    struct LinePlotOptions
    {
        std::string title, xLabel, yLabel;
        /// Fixed y range; unset: the data's range, padded.
        std::optional<double> yMin, yMax;
    };

    /// Draws the chart into the rectangle [left, left + width) x [top, top + height) of image.
    void drawLinePlot(Image &image, int left, int top, int width, int height, const LinePlotOptions &options,
                      const std::vector<PlotSeries> &series);
}  // namespace aoctomap
