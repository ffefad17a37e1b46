#pragma once
// Linear float RGB images and their files: OpenEXR (the renderer's output and the references)
// and PNG (8-bit sRGB previews, and the Nori PNG references). Only core/image.cpp includes
// OpenEXR and libpng.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/aligned_allocator.h"
#include "core/vec.h"

namespace wf {

/// A linear RGB image of width x height pixels, row-major, pixel (0,0) at the top left and y
/// pointing down. Values are whatever the producer stores (radiance, weighted sums, ...).
class Image {
 public:
  Image() = default;
  /// An image of the given size filled with `fill`. Negative sizes count as 0.
  Image(int width, int height, Color3 fill = Color3(0.0f));

  int Width() const { return width_; }
  int Height() const { return height_; }
  size_t PixelCount() const { return static_cast<size_t>(width_) * height_; }
  bool Empty() const { return PixelCount() == 0; }

  /// Pixel (x, y); 0 <= x < Width(), 0 <= y < Height() (not checked).
  Color3 At(int x, int y) const {
    const float* p = &data_[Index(x, y)];
    return {p[0], p[1], p[2]};
  }
  void Set(int x, int y, Color3 c) {
    float* p = &data_[Index(x, y)];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }

  /// Interleaved RGB floats, 3 per pixel, rows top to bottom: 3 * PixelCount() values.
  float* Data() { return data_.data(); }
  const float* Data() const { return data_.data(); }

  /// Changes the size; every pixel becomes `fill` (old contents are not kept).
  void Resize(int width, int height, Color3 fill = Color3(0.0f));
  /// Sets every pixel to `c`.
  void Fill(Color3 c);

  /// Same size and bitwise the same floats (so -0 != +0 and a NaN equals the same NaN).
  bool BitwiseEqual(const Image& other) const;

 private:
  size_t Index(int x, int y) const { return 3 * (static_cast<size_t>(y) * width_ + x); }

  int width_ = 0, height_ = 0;
  std::vector<float, AlignedAllocator<float>> data_;  // big images: huge pages, see there
};

/// Reads an .exr (R,G,B channels, or Y as grey; half, float or uint; alpha ignored; the image is
/// the data window, first part only) or a .png
/// (8/16-bit grey, grey+alpha, RGB, RGBA or palette; sRGB decoded to linear, alpha ignored).
/// The format is chosen by the extension, case-insensitively. Throws wf::Error naming the path
/// and the reason (missing, not a regular file, corrupt, unsupported, or an image that would
/// not fit in memory, core/memory_budget.h; EXR sides are limited to 1048576 pixels).
Image ReadImage(const std::string& path);

/// The file formats ReadImage reads.
enum class ImageFormat : uint8_t { kExr, kPng };

/// ReadImage on a file's bytes already in memory; `name` stands for the path in errors. The
/// same decoders and checks as for files (the fuzz harnesses read through these).
Image ReadImageBytes(std::string_view bytes, ImageFormat format, const std::string& name);
/// ReadExrAttributes and ReadExrWeights on bytes in memory, as ReadImageBytes.
std::map<std::string, std::string> ReadExrAttributesBytes(std::string_view bytes, const std::string& name);
std::vector<float> ReadExrWeightsBytes(std::string_view bytes, const std::string& name);

/// Threads WriteExr may compress with (OpenEXR's pool; 0 or 1: on the calling thread). The
/// renderer gives it its own thread count: the file is the same, its zlib blocks compress in
/// parallel, and the time after the last sample no longer grows serial as threads are added.
void SetImageWriteThreads(int threads);

/// How WriteExr compresses the pixels: OpenEXR's lossless schemes for 32-bit floats (the lossy
/// ones, which would change a render's values, are left out). ZIP is Nori's and the default;
/// noisy float renders barely compress, so batch renders of big images may prefer none (a
/// 4K render's ZIP takes seconds, see README, Speed).
enum class ExrCompression : uint8_t { kNone, kRle, kZips, kZip, kPiz };

/// "none", "rle", "zips", "zip", "piz".
const char* ExrCompressionName(ExrCompression c);
/// Every compression's name, in the enum's order (the tools' option choices).
std::vector<std::string> ExrCompressionNames();
/// The compression of that name (as ExrCompressionName), or false.
bool ParseExrCompression(const std::string& name, ExrCompression* out);

/// Writes a 32-bit float RGB EXR with each entry of `headerAttributes` as a string attribute of
/// the header (e.g. sample counts of a partial render). Atomic: an existing file at `path` is
/// replaced only by a completely written one. Throws wf::Error on failure, including an
/// attribute name that the EXR header already uses ("channels", ...). `weights`, one per
/// pixel, adds a float channel "W": a partial render's filter-weight sums, which merging
/// partial renders needs.
void WriteExr(const std::string& path, const Image& image,
              const std::map<std::string, std::string>& headerAttributes = {},
              const std::vector<float>* weights = nullptr, ExrCompression compression = ExrCompression::kZip);
/// The compression an EXR file's pixels were written with. Throws wf::Error if the file cannot
/// be read as EXR or uses a scheme WriteExr does not write.
ExrCompression ReadExrCompression(const std::string& path);
/// The per-pixel filter-weight sums of a partial render (channel "W"), row-major. Throws
/// wf::Error when the file has none.
std::vector<float> ReadExrWeights(const std::string& path);

/// Every string attribute in the header of the EXR at `path` (others are skipped).
/// Throws wf::Error if the file cannot be read as EXR.
std::map<std::string, std::string> ReadExrAttributes(const std::string& path);

/// Writes an 8-bit sRGB PNG preview: value * exposure, sRGB OETF, clamped to [0,1], rounded to
/// the nearest of 256 levels; NaN becomes 0. Atomic like WriteExr. Throws wf::Error on failure.
void WritePng(const std::string& path, const Image& image, float exposure = 1.0f);

/// The sRGB OETF (linear -> encoded), for values in [0,1] (exact piecewise curve, not 2.2).
float LinearToSrgb(float linear);
/// The inverse of LinearToSrgb (encoded -> linear), for values in [0,1].
float SrgbToLinear(float encoded);

}  // namespace wf
