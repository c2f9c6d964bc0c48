#pragma once
// A small RGB raster for the pictures the tools write (maps, grids, paths, plots), saved as PNG.
// Drawing clips to the image, so callers can draw world geometry without bounds checks.

#include "aoctomap/point_cloud.h"

#include <cstdint>
#include <string>
#include <vector>

namespace aoctomap
{
    struct Rgb
    {
        std::uint8_t r = 0, g = 0, b = 0;
        bool operator==(const Rgb &o) const { return r == o.r && g == o.g && b == o.b; }
        bool operator!=(const Rgb &o) const { return !(*this == o); }
    };

    class Image
    {
    public:
        /// width, height in 1..16384; throws InvalidArgument otherwise.
        Image(int width, int height, Rgb background = {255, 255, 255});

        int width() const { return width_; }
        int height() const { return height_; }
        Rgb at(int x, int y) const;
        void set(int x, int y, Rgb colour);
        /// Mixes `colour` into the pixel with weight alpha in [0, 1].
        void blend(int x, int y, Rgb colour, double alpha);
        /// Inclusive rectangle, corners in any order.
        void fillRect(int x0, int y0, int x1, int y1, Rgb colour);
        /// The one-pixel outline of the inclusive rectangle.
        void strokeRect(int x0, int y0, int x1, int y1, Rgb colour);
        void drawLine(double x0, double y0, double x1, double y1, Rgb colour, double thickness = 1.0);
        void fillCircle(double cx, double cy, double radius, Rgb colour);
        /// Copies `from` with its top-left corner at (left, top), clipped to this image.
        void paste(const Image &from, int left, int top);
        /// Writes an 8-bit RGB PNG; throws Error naming the file on failure.
        void writePng(const std::string &path) const;
        const std::vector<std::uint8_t> &pixels() const { return pixels_; }

    private:
        int width_, height_;
        std::vector<std::uint8_t> pixels_;  ///< row-major RGB, row 0 at the top
    };

    /// Maps the x/y plane of a world box onto pixels, y pointing up, keeping the aspect ratio.
    class WorldView
    {
    public:
        /// The image is maxSide pixels along the longer axis of the box (x/y only).
        WorldView(const Box3 &world, int maxSide, int margin = 10);

        int width() const { return width_; }
        int height() const { return height_; }
        double pixelsPerMetre() const { return scale_; }
        double px(double x) const { return margin_ + (x - minX_) * scale_; }
        double py(double y) const { return height_ - 1 - margin_ - (y - minY_) * scale_; }
        /// The world point at pixel coordinates (the inverse of px/py); pixel i spans [i, i + 1).
        double worldX(double pixelX) const { return minX_ + (pixelX - margin_) / scale_; }
        double worldY(double pixelY) const { return minY_ + (height_ - 1 - margin_ - pixelY) / scale_; }

    private:
        double minX_, minY_, scale_;
        int margin_, width_, height_;
    };

    /// Top view of a cloud: every point darkens its pixel, coloured by height when the cloud is 3D.
    Image renderCloudTopView(const PointCloud &cloud, const WorldView &view);

    /// A colour of the viridis-like ramp for t in [0, 1] (dark blue to yellow).
    Rgb heatColour(double t);
}  // namespace aoctomap
