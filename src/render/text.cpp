#include "aoctomap/render/text.h"

#include "aoctomap/error.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <mutex>

namespace aoctomap
{
    namespace
    {
        constexpr const char *kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

        /// One FreeType face for the process; FreeType faces are not thread-safe, so every use
        /// holds the lock.
        struct Font
        {
            FT_Library library = nullptr;
            FT_Face face = nullptr;
            std::mutex lock;

            Font()
            {
                if (FT_Init_FreeType(&library) != 0)
                    throw Error("cannot initialise FreeType");
                if (FT_New_Face(library, kFontPath, 0, &face) != 0)
                    throw Error(std::string("cannot load the font ") + kFontPath + " (Debian package fonts-dejavu-core)");
            }
            ~Font()
            {
                if (face)
                    FT_Done_Face(face);
                if (library)
                    FT_Done_FreeType(library);
            }
        };

        Font &font()
        {
            static Font instance;
            return instance;
        }

        /// UTF-8 to code points (1- and 2-byte sequences; anything else becomes '?').
        std::u32string codePoints(const std::string &text)
        {
            std::u32string out;
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                const auto c = static_cast<unsigned char>(text[i]);
                if (c < 0x80)
                    out += c;
                else if ((c & 0xE0) == 0xC0 && i + 1 < text.size())
                    out += static_cast<char32_t>(((c & 0x1F) << 6) | (static_cast<unsigned char>(text[++i]) & 0x3F));
                else
                    out += U'?';
            }
            return out;
        }

        template <typename Visit>
        double layout(const std::string &text, double pixelSize, Visit &&visit)
        {
            Font &f = font();
            FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(std::lround(pixelSize)));
            double pen = 0;
            for (const char32_t c : codePoints(text))
            {
                if (FT_Load_Char(f.face, c, FT_LOAD_RENDER) != 0)
                    continue;
                visit(pen, f.face->glyph);
                pen += static_cast<double>(f.face->glyph->advance.x) / 64.0;
            }
            return pen;
        }
    }  // namespace

    double textWidth(const std::string &text, double pixelSize)
    {
        const std::lock_guard guard(font().lock);
        return layout(text, pixelSize, [](double, FT_GlyphSlot) {});
    }

    void drawText(Image &image, double x, double y, const std::string &text, double pixelSize, Rgb colour, TextAlign align)
    {
        const std::lock_guard guard(font().lock);
        if (align != TextAlign::Left)
        {
            const double width = layout(text, pixelSize, [](double, FT_GlyphSlot) {});
            x -= align == TextAlign::Centre ? width / 2 : width;
        }
        layout(text, pixelSize, [&](double pen, FT_GlyphSlot glyph) {
            const FT_Bitmap &bitmap = glyph->bitmap;
            const int left = static_cast<int>(std::lround(x + pen)) + glyph->bitmap_left;
            const int top = static_cast<int>(std::lround(y)) - glyph->bitmap_top;
            for (unsigned row = 0; row < bitmap.rows; ++row)
                for (unsigned column = 0; column < bitmap.width; ++column)
                {
                    const unsigned char coverage = bitmap.buffer[row * static_cast<unsigned>(bitmap.pitch) + column];
                    if (coverage)
                        image.blend(left + static_cast<int>(column), top + static_cast<int>(row), colour, coverage / 255.0);
                }
        });
    }
}  // namespace aoctomap
