#include "core/image_exr_input.h"

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfTileDescription.h>
#include <ImfVersion.h>
#include <Iex.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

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
  void Skip(uint64_t n) {
    if (n > left_) throw Error("an attribute's value runs past the end of the file");
    in_.seekg(in_.tellg() + n);
    left_ -= n;
  }

 private:
  Imf::IStream& in_;
  uint64_t left_;
};

/// Walks the attribute lists of every header (one, or several ended by an empty one in a
/// multi-part file), checking each name and value size against the bytes left.
void ScanHeaders(BoundedReader& r, int version) {
  const size_t maxName = (version & Imf::LONG_NAMES_FLAG) ? 255 : 31;
  for (int part = 0;; ++part) {
    int attributes = 0;
    for (;; ++attributes) {
      const std::string name = r.ReadName(maxName, "name");
      if (name.empty()) break;
      r.ReadName(maxName, "type name");
      const int32_t size = r.ReadInt32();
      if (size < 0) throw Error(fmt::format("attribute '{}' has a negative size", name));
      r.Skip(uint64_t(size));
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
