#include "core/image_exr_input.h"

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfTileDescription.h>
#include <ImfVersion.h>
#include <Iex.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "core/memory_budget.h"

namespace wf {

bool MemoryExrStream::read(char c[], int n) {
  if (n < 0 || position_ > bytes_.size() || uint64_t(n) > bytes_.size() - position_)
    throw Iex::InputExc("unexpected end of file");
  std::memcpy(c, bytes_.data() + position_, size_t(n));
  position_ += uint64_t(n);
  return position_ < bytes_.size();
}

namespace {

/// Reads from `in` with the remaining byte count tracked, so no size in the file is trusted.
class BoundedReader {
 public:
  BoundedReader(Imf::IStream& in, uint64_t size) : in_(in), left_(size) {}
  uint64_t Left() const { return left_; }
  void Read(char* out, uint64_t n) {
    if (n > left_) throw Error("the file ends inside its header");
    in_.read(out, int(n));
    left_ -= n;
  }
  int32_t ReadInt32() {
    unsigned char b[4];
    Read(reinterpret_cast<char*>(b), 4);
    return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
  }
  /// A NUL-terminated string of at most `maxLength` characters.
  std::string ReadName(size_t maxLength, const char* what) {
    std::string s;
    for (char c = 1;;) {
      Read(&c, 1);
      if (c == '\0') return s;
      if (s.size() == maxLength) throw Error(fmt::format("an attribute {} is longer than {} characters", what, maxLength));
      s += c;
    }
  }

 private:
  Imf::IStream& in_;
  uint64_t left_;
};

/// Value sizes of OpenEXR 3.1's fixed-size attribute types: the library reads that many bytes
/// whatever size the file declares, so any other declared size would put its reading out of
/// step with the file (and with this scan).
int FixedValueSize(const std::string& type) {
  static const std::pair<const char*, int> kSizes[] = {
      {"box2i", 16}, {"box2f", 16},     {"chromaticities", 32}, {"compression", 1}, {"deepImageState", 1},
      {"double", 8}, {"envmap", 1},     {"float", 4},           {"int", 4},         {"keycode", 28},
      {"lineOrder", 1}, {"m33f", 36},   {"m33d", 72},           {"m44f", 64},       {"m44d", 128},
      {"rational", 8}, {"tiledesc", 9}, {"timecode", 8},        {"v2i", 8},         {"v2f", 8},
      {"v2d", 16},   {"v3i", 12},       {"v3f", 12},            {"v3d", 24}};
  for (const auto& [name, size] : kSizes)
    if (type == name) return size;
  return -1;
}

/// A name from the file as it may appear in a message: at most 40 bytes, anything but
/// printable ASCII as '?' (a name may hold any byte, line breaks included).
std::string Printable(const std::string& name) {
  std::string s = name.substr(0, 40);
  for (char& c : s)
    if (c < 0x20 || c > 0x7e) c = '?';
  return name.size() > 40 ? s + "..." : s;
}

int32_t Int32At(const std::string& v, size_t at) {
  const auto* b = reinterpret_cast<const unsigned char*>(v.data() + at);
  return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24);
}

/// Checks that the library, reading a value of `type`, consumes exactly its declared bytes and
/// allocates no more than they hold: the types whose readers follow lengths inside the value
/// (a channel list up to its empty name, a preview's width x height, a string vector's lengths).
void CheckAttributeValue(const std::string& name, const std::string& type, const std::string& v) {
  const auto bad = [&](const char* why) {
    throw Error(fmt::format("attribute '{}' ({}) {}", Printable(name), Printable(type), why));
  };
  const int fixed = FixedValueSize(type);
  if (fixed >= 0) {
    if (v.size() != size_t(fixed)) bad("has the wrong size");
  } else if (type == "chlist") {
    size_t i = 0;
    for (;;) {
      const size_t end = v.find('\0', i);
      if (end == std::string::npos || end - i > 255) bad("is not a list of channels");
      if (end == i) break;  // the empty name ends the list
      i = end + 1 + 16;     // pixel type, pLinear and 3 reserved bytes, x and y sampling
      if (i > v.size()) bad("ends inside a channel");
    }
    if (i + 1 != v.size()) bad("does not end where its size says");
  } else if (type == "preview") {
    if (v.size() < 8) bad("is too short");
    const uint64_t w = uint32_t(Int32At(v, 0)), h = uint32_t(Int32At(v, 4));
    const uint64_t pixels = (v.size() - 8) / 4;
    if ((w != 0 && h > pixels / w) || 8 + 4 * w * h != v.size()) bad("has a size that is not its width x height pixels");
  } else if (type == "stringvector") {
    for (size_t i = 0; i < v.size();) {
      if (v.size() - i < 4) bad("ends inside a string's length");
      const int32_t n = Int32At(v, i);
      if (n < 0 || uint64_t(n) > v.size() - i - 4) bad("has a string longer than the attribute");
      i += 4 + size_t(n);
    }
  }
}

/// Walks the attribute lists of every header (one, or several ended by an empty one in a
/// multi-part file), checking each name, value size and value against the bytes left, as the
/// library will read them.
void ScanHeaders(BoundedReader& r, int version) {
  for (int part = 0;; ++part) {
    int attributes = 0;
    for (;; ++attributes) {
      // The library reads names of up to 255 characters whatever the long-names flag says.
      const std::string name = r.ReadName(255, "name");
      if (name.empty()) break;
      const std::string type = r.ReadName(255, "type name");
      const int32_t size = r.ReadInt32();
      if (size < 0) throw Error(fmt::format("attribute '{}' has a negative size", Printable(name)));
      if (uint64_t(size) > r.Left())
        throw Error(fmt::format("attribute '{}' runs past the end of the file", Printable(name)));
      std::string value(size_t(size), '\0');
      r.Read(value.data(), uint64_t(size));
      CheckAttributeValue(name, type, value);
    }
    if (!Imf::isMultiPart(version)) return;
    if (attributes == 0) {
      if (part == 0) throw Error("a multi-part file without parts");
      return;
    }
  }
}

/// Scan lines per chunk of each compression (OpenEXR's blocks).
int LinesPerChunk(Imf::Compression c) {
  switch (c) {
    case Imf::ZIP_COMPRESSION:
    case Imf::PXR24_COMPRESSION: return 16;
    case Imf::PIZ_COMPRESSION:
    case Imf::B44_COMPRESSION:
    case Imf::B44A_COMPRESSION:
    case Imf::DWAA_COMPRESSION: return 32;
    case Imf::DWAB_COMPRESSION: return 256;
    default: return 1;
  }
}

int64_t DivideUp(int64_t a, int64_t b) { return (a + b - 1) / b; }

}  // namespace

void CheckExrHeader(Imf::IStream& in, uint64_t fileBytes) {
  BoundedReader r(in, fileBytes);
  char magic[4];
  r.Read(magic, 4);
  if (!Imf::isImfMagic(magic)) throw Error("not an OpenEXR file");
  const int version = r.ReadInt32();
  if (Imf::getVersion(version) != Imf::EXR_VERSION || !Imf::supportsFlags(Imf::getFlags(version)))
    throw Error(fmt::format("unsupported OpenEXR version field {:#x}", unsigned(version)));
  ScanHeaders(r, version);
  const uint64_t tableBytes = r.Left();  // what follows the headers: offset tables and chunks

  // The first part's header, as the library reads it, now that its sizes are known to be sane.
  in.seekg(8);
  Imf::Header header;
  int v = version;
  header.readFrom(in, v);
  header.sanityCheck(Imf::isTiled(version), Imf::isMultiPart(version));
  const Imath::Box2i dw = header.dataWindow();
  const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, h = int64_t(dw.max.y) - dw.min.y + 1;
  if (w < 1 || h < 1 || w > kMaxExrSide || h > kMaxExrSide)
    throw Error(fmt::format("the data window is {}x{} pixels; each side must be 1 to {}", w, h, kMaxExrSide));
  int64_t lines = LinesPerChunk(header.compression()), chunks = DivideUp(h, lines);
  if (header.hasTileDescription()) {
    const Imf::TileDescription& t = header.tileDescription();
    if (t.xSize < 1 || t.ySize < 1) throw Error("a tile size is zero");
    chunks = DivideUp(w, int64_t(std::min<unsigned>(t.xSize, kMaxExrSide))) *
             DivideUp(h, int64_t(std::min<unsigned>(t.ySize, kMaxExrSide)));
    lines = std::min<int64_t>(t.ySize, h);
  }
  // Every chunk has an 8-byte entry in the offset table: a file too short for its table is
  // damaged, whatever the header says (this bounds the table the library allocates).
  if (uint64_t(chunks) > tableBytes / 8)
    throw Error(fmt::format("the header declares {} pixel chunks, more than the file's remaining {} bytes can index",
                            chunks, tableBytes));
  int64_t bytesPerLine = 0;
  for (auto c = header.channels().begin(); c != header.channels().end(); ++c) {
    const int64_t xs = std::max(1, c.channel().xSampling);
    bytesPerLine += DivideUp(w, xs) * (c.channel().type == Imf::HALF ? 2 : 4);
  }
  // The decoded RGB floats (and as many again for a weight channel or a conversion), and the
  // library's buffers of a few chunks.
  const uint64_t bytes = uint64_t(w) * uint64_t(h) * 16 + uint64_t(bytesPerLine) * uint64_t(lines) * 4;
  CheckFitsInMemory(fmt::format("the {}x{} image", w, h), bytes);
  in.seekg(0);
  in.clear();
}

}  // namespace wf
