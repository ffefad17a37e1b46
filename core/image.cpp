#include "core/image.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/srgb8.h"

namespace wf {

// ---- Image ----------------------------------------------------------------------------------

Image::Image(int width, int height, Color3 fill) { Resize(width, height, fill); }

void Image::Resize(int width, int height, Color3 fill) {
  width_ = std::max(width, 0);
  height_ = std::max(height, 0);
  data_.assign(3 * PixelCount(), 0.0f);
  Fill(fill);
}

void Image::Fill(Color3 c) {
  for (size_t i = 0; i < data_.size(); i += 3) data_[i] = c.r, data_[i + 1] = c.g, data_[i + 2] = c.b;
}

bool Image::BitwiseEqual(const Image& other) const {
  return width_ == other.width_ && height_ == other.height_ &&
         std::memcmp(data_.data(), other.data_.data(), data_.size() * sizeof(float)) == 0;
}

// ---- sRGB -----------------------------------------------------------------------------------

float LinearToSrgb(float linear) {
  const double v = linear;
  return static_cast<float>(v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

float SrgbToLinear(float encoded) {
  const double e = encoded;
  return static_cast<float>(e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4));
}

namespace {

// Library messages may span lines; our errors are one line.
std::string FirstLine(const char* text) {
  std::string s(text);
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

Error ReadError(const std::string& path, const std::string& reason) {
  return Error(fmt::format("cannot read image '{}': {}", path, reason));
}

// ---- OpenEXR --------------------------------------------------------------------------------

// body(file) on the EXR at `path`: the library's exceptions become one-line read errors that
// name the file (our own errors pass through).
template <class Body>
auto WithExrFile(const std::string& path, const Body& body) {
  try {
    Imf::InputFile file(path.c_str());
    return body(file);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw ReadError(path, FirstLine(e.what()));
  }
}

// WithExrFile for a path that must be an existing file ("file not found" otherwise, before
// the library's own message).
template <class Body>
auto WithExistingExrFile(const std::string& path, const Body& body) {
  if (!std::filesystem::is_regular_file(path)) throw ReadError(path, "file not found");
  return WithExrFile(path, body);
}

Image ReadExr(const std::string& path) {
  return WithExrFile(path, [&](Imf::InputFile& file) {
    const Imath::Box2i dw = file.header().dataWindow();
    const Imf::ChannelList& channels = file.header().channels();
    const bool rgb = channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B");
    const bool grey = !rgb && channels.findChannel("Y");
    if (!rgb && !grey) throw ReadError(path, "EXR has no R, G, B (or Y) channels");

    Image image(dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1);
    // The library converts half/uint channels to FLOAT while reading into our interleaved RGB.
    const size_t xStride = 3 * sizeof(float), yStride = xStride * image.Width();
    char* base = reinterpret_cast<char*>(image.Data());
    Imf::FrameBuffer frameBuffer;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < (rgb ? 3 : 1); ++c)
      frameBuffer.insert(rgb ? names[c] : "Y", Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float),
                                                               dw, xStride, yStride));
    file.setFrameBuffer(frameBuffer);
    file.readPixels(dw.min.y, dw.max.y);
    if (grey) {
      float* p = image.Data();
      for (size_t i = 0; i < image.PixelCount(); ++i) p[3 * i + 1] = p[3 * i + 2] = p[3 * i];
    }
    return image;
  });
}

}  // namespace

void SetImageWriteThreads(int threads) { Imf::setGlobalThreadCount(threads > 1 ? threads : 0); }

namespace {

struct CompressionName {
  ExrCompression ours;
  Imf::Compression exr;
  const char* name;
};
constexpr CompressionName kCompressions[] = {{ExrCompression::kNone, Imf::NO_COMPRESSION, "none"},
                                             {ExrCompression::kRle, Imf::RLE_COMPRESSION, "rle"},
                                             {ExrCompression::kZips, Imf::ZIPS_COMPRESSION, "zips"},
                                             {ExrCompression::kZip, Imf::ZIP_COMPRESSION, "zip"},
                                             {ExrCompression::kPiz, Imf::PIZ_COMPRESSION, "piz"}};

const CompressionName& EntryOf(ExrCompression c) {
  for (const CompressionName& k : kCompressions)
    if (k.ours == c) return k;
  throw Error(fmt::format("unknown EXR compression {}", int(c)));
}

}  // namespace

const char* ExrCompressionName(ExrCompression c) { return EntryOf(c).name; }

std::vector<std::string> ExrCompressionNames() {
  std::vector<std::string> names;
  for (const CompressionName& k : kCompressions) names.emplace_back(k.name);
  return names;
}

bool ParseExrCompression(const std::string& name, ExrCompression* out) {
  for (const CompressionName& k : kCompressions)
    if (name == k.name) {
      *out = k.ours;
      return true;
    }
  return false;
}

ExrCompression ReadExrCompression(const std::string& path) {
  const Imf::Compression c =
      WithExistingExrFile(path, [](Imf::InputFile& file) { return file.header().compression(); });
  for (const CompressionName& k : kCompressions)
    if (k.exr == c) return k.ours;
  throw ReadError(path, fmt::format("EXR compression {} is not one this renderer writes", int(c)));
}

void WriteExr(const std::string& path, const Image& image,
              const std::map<std::string, std::string>& headerAttributes, const std::vector<float>* weights,
              ExrCompression compression) {
  if (weights && weights->size() != image.PixelCount())
    throw Error(fmt::format("cannot write '{}': {} weights for {} pixels", path, weights->size(), image.PixelCount()));
  if (image.Empty()) throw Error(fmt::format("cannot write '{}': the image is empty", path));
  WriteFileAtomically(path, [&](const std::string& tempPath) {
    try {
      Imf::Header header(image.Width(), image.Height());
      header.compression() = EntryOf(compression).exr;
      // zlib level 1 (ZIP, ZIPS): noisy float renders barely compress better at the default 6,
      // which writes slower (docs/performance.md).
      header.zipCompressionLevel() = 1;
      for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      if (weights) header.channels().insert("W", Imf::Channel(Imf::FLOAT));
      for (const auto& [name, value] : headerAttributes) {
        // Overwriting "channels" or "dataWindow" with a string would make an unreadable file.
        if (name.empty() || header.find(name) != header.end())
          throw Error(fmt::format("cannot write '{}': header attribute name '{}' is reserved", path, name));
        header.insert(name, Imf::StringAttribute(value));
      }
      Imf::OutputFile file(tempPath.c_str(), header);
      // OpenEXR's Slice wants a non-const pointer but only reads when writing.
      char* base = const_cast<char*>(reinterpret_cast<const char*>(image.Data()));
      const size_t xStride = 3 * sizeof(float), yStride = xStride * image.Width();
      Imf::FrameBuffer frameBuffer;
      frameBuffer.insert("R", Imf::Slice(Imf::FLOAT, base, xStride, yStride));
      frameBuffer.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xStride, yStride));
      frameBuffer.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xStride, yStride));
      if (weights)
        frameBuffer.insert("W", Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(weights->data())),
                                           sizeof(float), sizeof(float) * image.Width()));
      file.setFrameBuffer(frameBuffer);
      file.writePixels(image.Height());
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(fmt::format("cannot write '{}': {}", path, FirstLine(e.what())));
    }
  });
}

std::vector<float> ReadExrWeights(const std::string& path) {
  return WithExistingExrFile(path, [&](Imf::InputFile& file) {
    if (!file.header().channels().findChannel("W")) throw ReadError(path, "EXR has no W (weight) channel");
    const Imath::Box2i dw = file.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    std::vector<float> weights(size_t(w) * size_t(h));
    // The slice addresses pixel (x, y) of the data window at base + x * xStride + y * yStride.
    char* base = reinterpret_cast<char*>(weights.data()) -
                 (ptrdiff_t(dw.min.x) + ptrdiff_t(dw.min.y) * w) * ptrdiff_t(sizeof(float));
    Imf::FrameBuffer frameBuffer;
    frameBuffer.insert("W", Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * size_t(w)));
    file.setFrameBuffer(frameBuffer);
    file.readPixels(dw.min.y, dw.max.y);
    return weights;
  });
}

std::map<std::string, std::string> ReadExrAttributes(const std::string& path) {
  return WithExistingExrFile(path, [](Imf::InputFile& file) {
    std::map<std::string, std::string> result;
    const Imf::Header& header = file.header();
    // Compare type names instead of dynamic_cast: RTTI across shared libraries is fragile.
    for (auto it = header.begin(); it != header.end(); ++it)
      if (std::strcmp(it.attribute().typeName(), Imf::StringAttribute::staticTypeName()) == 0)
        result[it.name()] = static_cast<const Imf::StringAttribute&>(it.attribute()).value();
    return result;
  });
}

// ---- PNG ------------------------------------------------------------------------------------
// libpng reports errors by longjmp. The setjmp lives in small functions whose automatic
// objects are all trivial, so the jump skips no destructor (required for defined behaviour).

namespace {

struct PngErrorState {
  char message[256] = "unknown libpng error";
};

[[noreturn]] void PngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}  // e.g. "iCCP: known incorrect sRGB profile"

struct PngPixels {
  int width = 0, height = 0, bitDepth = 0;
  std::vector<unsigned char> bytes;  // rows of RGB, 1 or 2 bytes (big-endian) per channel
  std::vector<png_bytep> rows;
};

bool DecodePng(png_structp png, png_infop info, std::FILE* file, PngPixels* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  // Normalise every colour type to 8- or 16-bit RGB without alpha.
  const int colorType = png_get_color_type(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (colorType & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (!(colorType & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  out->width = static_cast<int>(png_get_image_width(png, info));
  out->height = static_cast<int>(png_get_image_height(png, info));
  out->bitDepth = png_get_bit_depth(png, info);
  if (png_get_channels(png, info) != 3) png_error(png, "unexpected channel count after conversion");
  const size_t rowBytes = png_get_rowbytes(png, info);
  out->bytes.resize(rowBytes * out->height);
  out->rows.resize(out->height);
  for (int y = 0; y < out->height; ++y) out->rows[y] = out->bytes.data() + y * rowBytes;
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  return true;
}

Image ReadPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw ReadError(path, std::strerror(errno));
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::fclose(file);
    throw ReadError(path, "not a PNG file");
  }
  PngErrorState errorState;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errorState, PngError, PngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  PngPixels pixels;
  bool ok = false;
  if (info) {
    try {
      ok = DecodePng(png, info, file, &pixels);
    } catch (...) {  // bad_alloc from the row buffers
      png_destroy_read_struct(&png, &info, nullptr);
      std::fclose(file);
      throw;
    }
  }
  png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  std::fclose(file);
  if (!ok) throw ReadError(path, info ? fmt::format("corrupt PNG: {}", errorState.message) : "out of memory");

  // The file's gAMA/iCCP are ignored: previews and Nori's references are sRGB.
  float table8[256];
  for (int i = 0; i < 256; ++i) table8[i] = SrgbToLinear(i / 255.0f);
  Image image(pixels.width, pixels.height);
  float* out = image.Data();
  const size_t values = 3 * image.PixelCount();
  for (size_t i = 0; i < values; ++i) {
    if (pixels.bitDepth == 16) {
      const unsigned v = (pixels.bytes[2 * i] << 8) | pixels.bytes[2 * i + 1];
      out[i] = SrgbToLinear(v / 65535.0f);
    } else {
      out[i] = table8[pixels.bytes[i]];
    }
  }
  return image;
}

bool EncodePng(png_structp png, png_infop info, std::FILE* file, int width, int height, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_set_compression_level(png, 1);  // previews: speed over a few percent of size
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void WritePng(const std::string& path, const Image& image, float exposure) {
  if (image.Empty()) throw Error(fmt::format("cannot write '{}': the image is empty", path));
  // Convert before opening anything, so that the libpng part touches only trivial objects.
  std::vector<unsigned char> bytes(3 * image.PixelCount());
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = EncodeSrgb8(image.Data()[i] * exposure);
  std::vector<png_bytep> rows(image.Height());
  for (int y = 0; y < image.Height(); ++y) rows[y] = bytes.data() + 3 * static_cast<size_t>(y) * image.Width();

  WriteFileAtomically(path, [&](const std::string& tempPath) {
    std::FILE* file = std::fopen(tempPath.c_str(), "wb");
    if (!file) throw Error(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
    PngErrorState errorState;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errorState, PngError, PngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    const bool ok = info && EncodePng(png, info, file, image.Width(), image.Height(), rows.data());
    png_destroy_write_struct(&png, info ? &info : nullptr);
    // fclose flushes: a full disk shows up here, not in libpng.
    const bool flushed = std::fclose(file) == 0;
    if (!ok) throw Error(fmt::format("cannot write '{}': {}", path, errorState.message));
    if (!flushed) throw Error(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
  });
}

Image ReadImage(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ReadError(path, "file not found");
  if (fs::is_directory(path, ec)) throw ReadError(path, "is a directory");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".exr") return ReadExr(path);
  if (ext == ".png") return ReadPng(path);
  throw ReadError(path, fmt::format("unsupported format '{}' (expected .exr or .png)", ext));
}

}  // namespace wf
