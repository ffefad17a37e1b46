// Replays inputs through a fuzz harness without libFuzzer, with any compiler: the normal test
// suite runs the kept regression inputs (data/fuzz/<harness>/) and the seed files through each
// harness this way. A harness aborts on a finding, which fails the test.
//
//   <harness>_replay [--ext .xml ...] PATH...
//
// Directories are walked recursively, in sorted order; with --ext only files with one of those
// extensions are taken from directories (files named directly always are). A missing path is
// skipped with a note (the shared Nori data is optional), but at least one input must run.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/bounded_file.h"

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::set<std::string> extensions;
  std::vector<fs::path> files;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--ext" && i + 1 < argc) extensions.insert(argv[++i]);
    else paths.push_back(a);
  }
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && (extensions.empty() || extensions.count(e.path().extension().string())))
          files.push_back(e.path());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      std::printf("replay: %s does not exist; skipped\n", p.c_str());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "replay: no inputs\n");
    return 2;
  }
  LLVMFuzzerInitialize(&argc, &argv);
  for (const fs::path& f : files) {
    const std::string bytes = wf::ReadBoundedFile(f.string(), uint64_t(64) << 20);
    std::printf("replay: %s (%zu bytes)\n", f.c_str(), bytes.size());
    std::fflush(stdout);  // the last line names the input if the harness aborts
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replay: %zu inputs, no finding\n", files.size());
  return 0;
}
