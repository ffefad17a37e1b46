// Fuzz harness: the PNG reader imgdiff and convergence use (ReadImage on .png: Nori's 8-bit
// references, our previews) on a file's bytes in memory, through the same decoder as files.

#include <string_view>

#include "core/memory_budget.h"
#include "core/image.h"
#include "tests/fuzz/fuzz_checks.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  wf::SetMemoryLimit(wf::fuzz::kFuzzMemoryLimit);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  wf::fuzz::RunLoader([&] { wf::fuzz::ExpectImage(wf::ReadImageBytes(bytes, wf::ImageFormat::kPng, "fuzz.png")); });
  return 0;
}
