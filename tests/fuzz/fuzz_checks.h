#pragma once
// What every harness asserts besides "no crash, no sanitizer report": a loader either returns
// a result whose invariants hold or throws wf::Error with a one-line message. Anything else
// (another exception, which the tools would print as an internal error; a message spanning
// lines; a broken invariant) aborts, which libFuzzer reports as a finding and the replay test
// as a failure.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/image.h"

namespace wf::fuzz {

/// Memory the harnesses allow a loader (core/memory_budget.h): far below libFuzzer's 2 GB RSS
/// limit, so a header that asks for more is refused by our check, not by the fuzzer, and small
/// enough that a mutated header declaring a large image is refused at once instead of costing
/// a slow decode (the decoder's paths do not depend on the size).
inline constexpr uint64_t kFuzzMemoryLimit = uint64_t(64) << 20;

/// Reports a finding and aborts.
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// Aborts with `what` unless `ok`.
inline void Expect(bool ok, const char* what) {
  if (!ok) Finding(what);
}

/// A decoded image is never empty.
inline void ExpectImage(const Image& image) {
  Expect(image.Width() > 0 && image.Height() > 0, "an empty image was returned");
}

/// Runs `body`; a wf::Error it throws must carry a non-empty message on one line. Other
/// exceptions pass through (and end the process: a finding).
template <class Body>
void RunLoader(const Body& body) {
  try {
    body();
  } catch (const Error& e) {
    const std::string message = e.what();
    if (message.empty() || message.find_first_of("\n\r") != std::string::npos)
      Finding("the error message is not one line: " + message);
  }
}

}  // namespace wf::fuzz
