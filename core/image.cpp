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
#include <memory>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStdIO.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/bounded_file.h"
#include "core/error.h"
#include "core/image_exr_input.h"
#include "core/memory_budget.h"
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
  s = s.substr(0, s.find_first_of("\n\r"));
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

Error ReadError(const std::string& path, const std::string& reason) {
  return Error(fmt::format("cannot read image '{}': {}", path, reason));
}

// An image path must name a regular file: a FIFO or device would block or never end.
void CheckImageFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ReadError(path, "file not found");
  try {
    CheckRegularFile(path);
  } catch (const Error& e) {
    throw ReadError(path, e.what());
  }
}

// ---- OpenEXR --------------------------------------------------------------------------------

// body(file) on the EXR read from `in` (`fileBytes` long), named `path` in errors: the header
// is checked first (core/image_exr_input.h), and the library's exceptions become one-line
// read errors that name the file (our own errors pass through).
template <class Body>
auto WithExrStream(Imf::IStream& in, uint64_t fileBytes, const std::string& path, const Body& body) {
  try {
    try {
      CheckExrHeader(in, fileBytes);
    } catch (const Error& e) {
      throw ReadError(path, e.what());
    }
    Imf::InputFile file(in);
    return body(file);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw ReadError(path, FirstLine(e.what()));
  }
}

// WithExrStream on the file at `path`.
template <class Body>
auto WithExrFile(const std::string& path, const Body& body) {
  std::error_code ec;
  const uint64_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw ReadError(path, ec.message());
  std::unique_ptr<Imf::StdIFStream> in;
  try {
    in = std::make_unique<Imf::StdIFStream>(path.c_str());
  } catch (const std::exception& e) {
    throw ReadError(path, FirstLine(e.what()));
  }
  return WithExrStream(*in, bytes, path, body);
}

// WithExrFile for a path that must be an existing regular file ("file not found" otherwise,
// before the library's own message).
template <class Body>
auto WithExistingExrFile(const std::string& path, const Body& body) {
  CheckImageFile(path);
  return WithExrFile(path, body);
}

// The image of an opened EXR.
Image ReadExrImage(Imf::InputFile& file, const std::string& path) {
  const Imath::Box2i dw = file.header().dataWindow();
  const Imf::ChannelList& channels = file.header().channels();
  const bool rgb = channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B");
  const bool grey = !rgb && channels.findChannel("Y");
  if (!rgb && !grey) throw ReadError(path, "EXR has no R, G, B (or Y) channels");

  Image image(dw.max.x - dw.min.x + 1, dw.max.y - dw.min.y + 1);  // sizes checked by CheckExrHeader
  // The library converts half/uint channels to FLOAT while reading into our interleaved RGB.
  const size_t xStride = 3 * sizeof(float), yStride = xStride * image.Width();
  char* base = reinterpret_cast<char*>(image.Data());
  Imf::FrameBuffer frameBuffer;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < (rgb ? 3 : 1); ++c)
    frameBuffer.insert(rgb ? names[c] : "Y",
                       Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), dw, xStride, yStride));
  file.setFrameBuffer(frameBuffer);
  file.readPixels(dw.min.y, dw.max.y);
  if (grey) {
    float* p = image.Data();
    for (size_t i = 0; i < image.PixelCount(); ++i) p[3 * i + 1] = p[3 * i + 2] = p[3 * i];
  }
  return image;
}

// The per-pixel weights (channel "W") of an opened EXR.
std::vector<float> ReadExrWeightsOf(Imf::InputFile& file, const std::string& path) {
  if (!file.header().channels().findChannel("W")) throw ReadError(path, "EXR has no W (weight) channel");
  const Imath::Box2i dw = file.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> weights(size_t(w) * size_t(h));
  Imf::FrameBuffer frameBuffer;
  frameBuffer.insert("W", Imf::Slice::Make(Imf::FLOAT, weights.data(), dw, sizeof(float), sizeof(float) * size_t(w)));
  file.setFrameBuffer(frameBuffer);
  file.readPixels(dw.min.y, dw.max.y);
  return weights;
}

// Every string attribute of an opened EXR's header.
std::map<std::string, std::string> ReadExrAttributesOf(Imf::InputFile& file) {
  std::map<std::string, std::string> result;
  const Imf::Header& header = file.header();
  // Compare type names instead of dynamic_cast: RTTI across shared libraries is fragile.
  for (auto it = header.begin(); it != header.end(); ++it)
    if (std::strcmp(it.attribute().typeName(), Imf::StringAttribute::staticTypeName()) == 0)
      result[it.name()] = static_cast<const Imf::StringAttribute&>(it.attribute()).value();
  return result;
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
  return WithExistingExrFile(path, [&](Imf::InputFile& file) { return ReadExrWeightsOf(file, path); });
}

std::map<std::string, std::string> ReadExrAttributes(const std::string& path) {
  return WithExistingExrFile(path, [](Imf::InputFile& file) { return ReadExrAttributesOf(file); });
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
  size_t rowBytes = 0;
  std::vector<unsigned char> bytes;  // rows of RGB, 1 or 2 bytes (big-endian) per channel
  std::vector<png_bytep> rows;
};

// Where libpng's bytes come from: an open file, or bytes in memory (the fuzz harness).
struct PngSource {
  std::FILE* file = nullptr;
  const unsigned char* data = nullptr;
  size_t size = 0, position = 0;
};

void ReadPngSource(png_structp png, png_bytep out, size_t n) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (source->file) {
    if (std::fread(out, 1, n, source->file) != n) png_error(png, "unexpected end of file");
    return;
  }
  if (n > source->size - source->position) png_error(png, "unexpected end of file");
  std::memcpy(out, source->data + source->position, n);
  source->position += n;
}

// The header, with every colour type normalised to 8- or 16-bit RGB without alpha.
bool ReadPngHeader(png_structp png, png_infop info, PngSource* source, PngPixels* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, source, ReadPngSource);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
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
  out->rowBytes = png_get_rowbytes(png, info);
  return true;
}

// The rows, into buffers the caller allocated.
bool ReadPngRows(png_structp png, PngPixels* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, out->rows.data());
  png_read_end(png, nullptr);
  return true;
}

// Decodes a PNG whose 8 signature bytes `source` has passed (`path` names it in errors).
Image DecodePng(PngSource& source, const std::string& path) {
  PngErrorState errorState;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errorState, PngError, PngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  struct Cleanup {
    png_structp* png;
    png_infop* info;
    ~Cleanup() { png_destroy_read_struct(png, *info ? info : nullptr, nullptr); }
  } cleanup{&png, &info};
  if (!info) throw ReadError(path, "out of memory");
  PngPixels pixels;
  bool ok = ReadPngHeader(png, info, &source, &pixels);
  if (ok) {
    // The rows and the float image, checked before they are allocated (a few bytes of header
    // may declare a million by a million pixels).
    const uint64_t pixelCount = uint64_t(pixels.width) * uint64_t(pixels.height);
    try {
      CheckFitsInMemory(fmt::format("the {}x{} image", pixels.width, pixels.height),
                        uint64_t(pixels.rowBytes) * uint64_t(pixels.height) + pixelCount * 12);
    } catch (const Error& e) {
      throw ReadError(path, e.what());
    }
    pixels.bytes.resize(pixels.rowBytes * size_t(pixels.height));
    pixels.rows.resize(size_t(pixels.height));
    for (int y = 0; y < pixels.height; ++y) pixels.rows[size_t(y)] = pixels.bytes.data() + size_t(y) * pixels.rowBytes;
    ok = ReadPngRows(png, &pixels);
  }
  if (!ok) throw ReadError(path, fmt::format("corrupt PNG: {}", errorState.message));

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

Image ReadPng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw ReadError(path, std::strerror(errno));
  struct Close {
    std::FILE* f;
    ~Close() { std::fclose(f); }
  } close{file};
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw ReadError(path, "not a PNG file");
  PngSource source;
  source.file = file;
  return DecodePng(source, path);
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
  CheckImageFile(path);
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".exr") return WithExrFile(path, [&](Imf::InputFile& file) { return ReadExrImage(file, path); });
  if (ext == ".png") return ReadPng(path);
  throw ReadError(path, fmt::format("unsupported format '{}' (expected .exr or .png)", ext));
}

Image ReadImageBytes(std::string_view bytes, ImageFormat format, const std::string& name) {
  if (format == ImageFormat::kPng) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    if (bytes.size() < 8 || png_sig_cmp(data, 0, 8) != 0) throw ReadError(name, "not a PNG file");
    PngSource source;
    source.data = data;
    source.size = bytes.size();
    source.position = 8;
    return DecodePng(source, name);
  }
  MemoryExrStream in(bytes, name);
  return WithExrStream(in, bytes.size(), name, [&](Imf::InputFile& file) { return ReadExrImage(file, name); });
}

std::map<std::string, std::string> ReadExrAttributesBytes(std::string_view bytes, const std::string& name) {
  MemoryExrStream in(bytes, name);
  return WithExrStream(in, bytes.size(), name, [](Imf::InputFile& file) { return ReadExrAttributesOf(file); });
}

std::vector<float> ReadExrWeightsBytes(std::string_view bytes, const std::string& name) {
  MemoryExrStream in(bytes, name);
  return WithExrStream(in, bytes.size(), name, [&](Imf::InputFile& file) { return ReadExrWeightsOf(file, name); });
}

}  // namespace wf
