#pragma once
// Progress display for long runs: a redrawn bar with time left on a terminal, plain lines at
// most every few seconds otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace wf {

class Progress {
 public:
  /// `label` prefixes every line; output goes to stderr.
  explicit Progress(std::string label);
  /// Reports done out of total units of work.
  void Update(uint64_t done, uint64_t total);
  /// Ends the bar (newline on a terminal).
  void Finish();

 private:
  std::string label_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  bool printed_ = false;
};

}  // namespace wf
