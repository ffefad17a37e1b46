// Fuzz harness: the EXR readers imgdiff, merge and convergence use (ReadImage, ReadExrWeights,
// ReadExrAttributes) on a file's bytes in memory, through the same header check and decoder as
// files (core/image_exr_input.h).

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
  using wf::fuzz::RunLoader;
  RunLoader([&] { wf::fuzz::ExpectImage(wf::ReadImageBytes(bytes, wf::ImageFormat::kExr, "fuzz.exr")); });
  RunLoader([&] { wf::ReadExrAttributesBytes(bytes, "fuzz.exr"); });
  RunLoader([&] {
    const std::vector<float> w = wf::ReadExrWeightsBytes(bytes, "fuzz.exr");
    wf::fuzz::Expect(!w.empty(), "an empty weight channel was returned");
  });
  return 0;
}
