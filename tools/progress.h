#pragma once
// Progress display for long runs: a redrawn bar with time left on a terminal, plain lines at
// most every few seconds otherwise (logs, CI). A batch of renders shows one display: the
// scene's index and count, its bar, and the batch's progress by samples with its time left, e.g.
//   [2/5] cbox.xml [############..................]  40.0%  12 s left (batch 38%, 3 min left)

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace wf {

/// "0.4 s", "12 s", "3 min 05 s", "1 h 05 min": a duration in seconds as a person reads it.
std::string FormatDuration(double seconds);

/// Seconds left in a batch: `sceneLeft` for the scene in flight, plus each later scene's
/// planned samples at `samplesPerSecond` (the batch's rate so far), each capped at
/// `timeLimit` seconds when it is > 0 (a scene stops there). A rate <= 0 gives -1 (unknown).
double BatchSecondsLeft(double sceneLeft, const std::vector<uint64_t>& laterSamples, double samplesPerSecond,
                        double timeLimit);

/// One display over a batch of scenes rendered one after another; output goes to stderr.
class BatchProgress {
 public:
  /// `plannedSamples[i]`: the samples scene i will render (0 for scenes that will not);
  /// `timeLimit`: seconds per scene (0: none), which bounds the time-left estimates.
  BatchProgress(std::vector<uint64_t> plannedSamples, double timeLimit);
  /// Starts scene `index` (0-based); `label` names it on every line.
  void BeginScene(size_t index, std::string label);
  /// Reports the scene's samples done out of its total.
  void Update(uint64_t done, uint64_t total);
  /// Ends the scene's display (newline on a terminal). `samplesDone` below its plan (stopped
  /// early, failed) takes the rest out of the batch's total, so the batch fraction stays true.
  void EndScene(uint64_t samplesDone);

 private:
  std::string Line(uint64_t done, uint64_t total, double elapsed) const;

  std::vector<uint64_t> planned_;
  double timeLimit_;
  bool tty_;
  size_t index_ = 0;
  std::string label_;
  uint64_t finishedSamples_ = 0;  ///< samples of the scenes already ended
  double finishedSeconds_ = 0;    ///< their wall time
  std::chrono::steady_clock::time_point sceneStart_, lastPrint_;
  bool printed_ = false;
};

/// The display of a single job (a one-scene batch without the index).
class Progress {
 public:
  /// `label` prefixes every line; output goes to stderr.
  explicit Progress(std::string label);
  /// Reports done out of total units of work.
  void Update(uint64_t done, uint64_t total);
  /// Ends the bar (newline on a terminal).
  void Finish();

 private:
  BatchProgress batch_;
  uint64_t done_ = 0;
};

}  // namespace wf
