#pragma once
// Text on an Image, for the labels of plots and pictures. Glyphs come from FreeType with the
// DejaVu Sans font of Debian's fonts-dejavu-core (a raster font by hand would be worse and longer).

#include "aoctomap/render/image.h"

#include <string>

namespace aoctomap
{
    enum class TextAlign
    {
        Left,
        Centre,
        Right
    };

    /// Draws text (ASCII and Latin-1 code points of UTF-8) with its baseline at y, blended in by
    /// the glyphs' coverage. Throws Error when the font cannot be loaded.
    void drawText(Image &image, double x, double y, const std::string &text, double pixelSize, Rgb colour,
                  TextAlign align = TextAlign::Left);

    /// The advance width of text in pixels at that size.
    double textWidth(const std::string &text, double pixelSize);
}  // namespace aoctomap
