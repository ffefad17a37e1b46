#pragma once
// Text labels drawn into images with a 5x7 bitmap font (upper case, digits and some
// punctuation; lower case is drawn as upper case, anything else as '?').

#include <string>

#include "core/image.h"

namespace wf {

inline constexpr int kGlyphHeight = 7;   ///< glyph rows, in font pixels
inline constexpr int kGlyphAdvance = 6;  ///< 5 columns + 1 of spacing, in font pixels

/// Width in image pixels of `text` drawn with `scale` x `scale` pixels per font pixel.
int BitmapTextWidth(const std::string& text, int scale);

/// Draws `text` with its top-left corner at (x, y), clipped to the image.
void DrawBitmapText(Image& image, int x, int y, const std::string& text, Color3 colour, int scale);

}  // namespace wf
