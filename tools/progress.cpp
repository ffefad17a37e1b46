#include "tools/progress.h"

#include <unistd.h>

#include <cstdio>

namespace wf {

Progress::Progress(std::string label)
    : label_(std::move(label)), tty_(isatty(fileno(stderr))), start_(std::chrono::steady_clock::now()),
      lastPrint_(start_) {}

void Progress::Update(uint64_t done, uint64_t total) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = total ? double(done) / double(total) : 1.0;
  const double left = frac > 0 ? elapsed * (1 - frac) / frac : 0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = int(frac * kWidth + 0.5);
    std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%%  %.1fs elapsed, %.1fs left   ", label_.c_str(), filled,
                 "##############################", kWidth - filled, "", 100 * frac, elapsed, left);
    std::fflush(stderr);
    printed_ = true;
    return;
  }
  // Not a terminal: a line at most every 5 s, and the last one.
  if (done < total && std::chrono::duration<double>(now - lastPrint_).count() < 5.0) return;
  lastPrint_ = now;
  std::fprintf(stderr, "%s %.1f%% (%.1fs elapsed, %.1fs left)\n", label_.c_str(), 100 * frac, elapsed, left);
}

void Progress::Finish() {
  if (tty_ && printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace wf
