#include "aoctomap/render/image.h"

#include "aoctomap/error.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace aoctomap
{
    Image::Image(int width, int height, Rgb background)
      : width_(width)
      , height_(height)
    {
        if (width < 1 || height < 1 || width > 16384 || height > 16384)
            throw InvalidArgument("image size " + std::to_string(width) + " x " + std::to_string(height) +
                                  " is outside 1..16384 pixels per side");
        pixels_.resize(static_cast<std::size_t>(width) * height * 3);
        for (std::size_t i = 0; i < pixels_.size(); i += 3)
        {
            pixels_[i] = background.r;
            pixels_[i + 1] = background.g;
            pixels_[i + 2] = background.b;
        }
    }

    Rgb Image::at(int x, int y) const
    {
        if (x < 0 || y < 0 || x >= width_ || y >= height_)
            return {};
        const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
        return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
    }

    void Image::paste(const Image &from, int left, int top)
    {
        const int x0 = std::max(0, left), x1 = std::min(width_, left + from.width_);
        if (x0 >= x1)
            return;
        for (int y = std::max(0, top); y < std::min(height_, top + from.height_); ++y)
        {
            const auto source = from.pixels_.begin() + (static_cast<std::ptrdiff_t>(y - top) * from.width_ + (x0 - left)) * 3;
            std::copy(source, source + (x1 - x0) * 3, pixels_.begin() + (static_cast<std::ptrdiff_t>(y) * width_ + x0) * 3);
        }
    }

    void Image::set(int x, int y, Rgb colour)
    {
        if (x < 0 || y < 0 || x >= width_ || y >= height_)
            return;
        const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
        pixels_[i] = colour.r;
        pixels_[i + 1] = colour.g;
        pixels_[i + 2] = colour.b;
    }

    void Image::blend(int x, int y, Rgb colour, double alpha)
    {
        const Rgb old = at(x, y);
        const double a = std::clamp(alpha, 0.0, 1.0);
        auto mix = [a](std::uint8_t from, std::uint8_t to) {
            return static_cast<std::uint8_t>(std::lround(from + (to - from) * a));
        };
        set(x, y, {mix(old.r, colour.r), mix(old.g, colour.g), mix(old.b, colour.b)});
    }

    void Image::fillRect(int x0, int y0, int x1, int y1, Rgb colour)
    {
        const int xa = std::max(0, std::min(x0, x1)), xb = std::min(width_ - 1, std::max(x0, x1));
        const int ya = std::max(0, std::min(y0, y1)), yb = std::min(height_ - 1, std::max(y0, y1));
        for (int y = ya; y <= yb; ++y)
            for (int x = xa; x <= xb; ++x)
                set(x, y, colour);
    }

    void Image::strokeRect(int x0, int y0, int x1, int y1, Rgb colour)
    {
        fillRect(x0, y0, x1, y0, colour);
        fillRect(x0, y1, x1, y1, colour);
        fillRect(x0, y0, x0, y1, colour);
        fillRect(x1, y0, x1, y1, colour);
    }

    void Image::drawLine(double x0, double y0, double x1, double y1, Rgb colour, double thickness)
    {
        // Stamps discs along the segment: simple, and thick lines get round joints for free.
        const double length = std::hypot(x1 - x0, y1 - y0);
        const int steps = std::max(1, static_cast<int>(std::ceil(length * 2)));
        const double radius = std::max(0.5, thickness / 2);
        for (int i = 0; i <= steps; ++i)
        {
            const double t = static_cast<double>(i) / steps;
            fillCircle(x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, radius, colour);
        }
    }

    void Image::fillCircle(double cx, double cy, double radius, Rgb colour)
    {
        const int xa = static_cast<int>(std::floor(cx - radius)), xb = static_cast<int>(std::ceil(cx + radius));
        const int ya = static_cast<int>(std::floor(cy - radius)), yb = static_cast<int>(std::ceil(cy + radius));
        for (int y = std::max(ya, 0); y <= std::min(yb, height_ - 1); ++y)
            for (int x = std::max(xa, 0); x <= std::min(xb, width_ - 1); ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius + 0.25)
                    set(x, y, colour);
    }

    void Image::writePng(const std::string &path) const
    {
        png_image image{};
        image.version = PNG_IMAGE_VERSION;
        image.width = static_cast<png_uint_32>(width_);
        image.height = static_cast<png_uint_32>(height_);
        image.format = PNG_FORMAT_RGB;
        if (!png_image_write_to_file(&image, path.c_str(), 0, pixels_.data(), 0, nullptr))
        {
            const std::string reason = image.message;
            png_image_free(&image);
            throw Error(path + ": cannot write PNG: " + reason);
        }
    }

    WorldView::WorldView(const Box3 &world, int maxSide, int margin)
      : margin_(margin)
    {
        if (world.empty())
            throw InvalidArgument("cannot draw an empty box");
        const double spanX = std::max(world.max.x() - world.min.x(), 1e-9);
        const double spanY = std::max(world.max.y() - world.min.y(), 1e-9);
        scale_ = (maxSide - 2 * margin) / std::max(spanX, spanY);
        minX_ = world.min.x();
        minY_ = world.min.y();
        width_ = static_cast<int>(std::ceil(spanX * scale_)) + 2 * margin;
        height_ = static_cast<int>(std::ceil(spanY * scale_)) + 2 * margin;
    }

    Rgb heatColour(double t)
    {
        // Five stops of a perceptually ordered ramp, linearly interpolated.
        static constexpr std::array<Rgb, 5> stops{{{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
        const double s = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
        const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), stops.size() - 2);
        const double f = s - i;
        auto mix = [f](std::uint8_t a, std::uint8_t b) {
            return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
        };
        return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g), mix(stops[i].b, stops[i + 1].b)};
    }

    Image renderCloudTopView(const PointCloud &cloud, const WorldView &view)
    {
        Image image(view.width(), view.height());
        if (cloud.empty())
            return image;
        const Box3 box = cloud.bounds();
        const double zSpan = box.max.z() - box.min.z();
        // Highest point wins per pixel, so walls and furniture show above the floor.
        std::vector<double> top(static_cast<std::size_t>(image.width()) * image.height(), -INFINITY);
        for (const Point3 &p : cloud.points)
        {
            const int x = static_cast<int>(view.px(p.x())), y = static_cast<int>(view.py(p.y()));
            if (x < 0 || y < 0 || x >= image.width() || y >= image.height())
                continue;
            double &z = top[static_cast<std::size_t>(y) * image.width() + x];
            z = std::max(z, p.z());
        }
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
            {
                const double z = top[static_cast<std::size_t>(y) * image.width() + x];
                if (z == -INFINITY)
                    continue;
                image.set(x, y, zSpan > 1e-9 ? heatColour((z - box.min.z()) / zSpan) : Rgb{40, 40, 40});
            }
        return image;
    }
}  // namespace aoctomap
