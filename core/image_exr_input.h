#pragma once
// Opening EXR input safely, for core/image.cpp (the only other file that includes OpenEXR):
// a stream over bytes in memory (the fuzz harnesses read through the same code as files), and
// a check of the header before Imf::InputFile reads it. InputFile allocates from what the
// header declares (attribute values, the chunk offset table: one entry per scan-line block or
// tile, line buffers), so a damaged or hostile header of a few bytes could otherwise ask for
// gigabytes before a single pixel is read.

#include <ImfIO.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace wf {

/// An Imf::IStream over bytes in memory (not copied: they must outlive the stream).
class MemoryExrStream : public Imf::IStream {
 public:
  MemoryExrStream(std::string_view bytes, const std::string& name) : Imf::IStream(name.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override;
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t position) override { position_ = position; }

 private:
  std::string_view bytes_;
  uint64_t position_ = 0;
};

/// Images wider or taller than this are refused when read (the renderer writes none).
inline constexpr int kMaxExrSide = 1 << 20;

/// Reads the magic number, version and every header of `in` (a file of `fileBytes` bytes)
/// with bounds checks of our own, then checks the first part's data window (each side 1 to
/// kMaxExrSide), that the file is large enough to hold the chunk offset table the header
/// implies, and that the decoded image and the library's line buffers fit in memory
/// (core/memory_budget.h). Leaves `in` at position 0. Throws wf::Error with the bare reason.
void CheckExrHeader(Imf::IStream& in, uint64_t fileBytes);

}  // namespace wf
