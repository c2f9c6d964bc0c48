#include "aoctomap/render/image.h"

#include "aoctomap/error.h"
#include "test_support.h"

#include <png.h>

#include <gtest/gtest.h>

using namespace aoctomap;

TEST(Image, DrawsAndClips)
{
    Image image(20, 10, {255, 255, 255});
    image.fillRect(-5, -5, 2, 2, {255, 0, 0});
    EXPECT_EQ(image.at(0, 0), (Rgb{255, 0, 0}));
    EXPECT_EQ(image.at(2, 2), (Rgb{255, 0, 0}));
    EXPECT_EQ(image.at(3, 3), (Rgb{255, 255, 255}));
    image.drawLine(0, 9, 19, 9, {0, 0, 255});
    for (int x = 0; x < 20; ++x)
        EXPECT_EQ(image.at(x, 9), (Rgb{0, 0, 255})) << x;
    image.fillCircle(100, 100, 3, {0, 0, 0});  // wholly outside: no effect, no crash
    image.blend(10, 5, {0, 0, 0}, 0.5);
    EXPECT_EQ(image.at(10, 5), (Rgb{128, 128, 128}));
    EXPECT_THROW(Image(0, 5), InvalidArgument);
}

TEST(Image, PasteCopiesAndClips)
{
    // A 4 x 3 image of distinct pixels pasted across the corner of a 5 x 5 one: each pixel lands
    // where a per-pixel copy puts it, and what falls outside is dropped.
    Image from(4, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            from.set(x, y, {static_cast<std::uint8_t>(10 * x), static_cast<std::uint8_t>(10 * y), 7});
    for (const auto &[left, top] : std::vector<std::pair<int, int>>{{0, 0}, {3, 3}, {-2, -1}, {9, 0}})
    {
        Image into(5, 5, {255, 255, 255}), expected = into;
        into.paste(from, left, top);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 4; ++x)
                expected.set(left + x, top + y, from.at(x, y));
        EXPECT_EQ(into.pixels(), expected.pixels()) << left << ", " << top;
    }
}

TEST(Image, PngReadsBackWithLibpng)
{
    Image image(7, 3, {1, 2, 3});
    image.set(6, 2, {200, 100, 50});
    const std::string path = test::tmpPath("image.png");
    image.writePng(path);
    png_image read{};
    read.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_file(&read, path.c_str()));
    read.format = PNG_FORMAT_RGB;
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(read));
    ASSERT_TRUE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr));
    EXPECT_EQ(read.width, 7u);
    EXPECT_EQ(read.height, 3u);
    EXPECT_EQ(pixels, image.pixels());
    EXPECT_THROW(image.writePng("/no/such/dir/x.png"), Error);
}

TEST(WorldView, KeepsAspectAndPutsYUp)
{
    Box3 box;
    box.extend(Point3(0, 0, 0));
    box.extend(Point3(200, 150, 0));
    const WorldView view(box, 820, 10);
    EXPECT_EQ(view.width(), 820);
    EXPECT_EQ(view.height(), 620);
    EXPECT_DOUBLE_EQ(view.px(0), 10);
    EXPECT_DOUBLE_EQ(view.py(0), 609);  // bottom row minus margin
    EXPECT_DOUBLE_EQ(view.py(150), 9);
    EXPECT_DOUBLE_EQ(view.worldX(view.px(123.5)), 123.5);
    EXPECT_DOUBLE_EQ(view.worldY(view.py(77.25)), 77.25);
}
