#pragma once
// 8-bit sRGB encoding of linear values (the PNG previews' bytes).

namespace wf {

/// The byte of `linear` under the sRGB OETF (LinearToSrgb), clamped to [0, 1] and rounded to
/// the nearest of 256 levels; negative values and NaN give 0. Evaluates the curve in double.
unsigned char EncodeSrgb8Exact(float linear);

/// EncodeSrgb8Exact's byte, bit for bit, from tables: a table lookup and a compare or two
/// instead of a double pow per value (a 4K preview has 25 million values).
unsigned char EncodeSrgb8(float linear);

}  // namespace wf
