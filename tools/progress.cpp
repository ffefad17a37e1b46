#include "tools/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wf {
namespace {

double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Not a terminal: a line at most this often (and the last one of each scene).
constexpr double kPlainLineSeconds = 5.0;

}  // namespace

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0)) return "?";
  if (seconds < 9.95) return fmt::format("{:.1f} s", seconds);
  const long long s = std::llround(seconds);
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min", s / 3600, (s % 3600) / 60);
}

double BatchSecondsLeft(double sceneLeft, const std::vector<uint64_t>& laterSamples, double samplesPerSecond,
                        double timeLimit) {
  if (!(samplesPerSecond > 0) || !(sceneLeft >= 0)) return -1;
  double left = sceneLeft;
  for (const uint64_t n : laterSamples) {
    const double t = double(n) / samplesPerSecond;
    left += timeLimit > 0 ? std::min(t, timeLimit) : t;
  }
  return left;
}

BatchProgress::BatchProgress(std::vector<uint64_t> plannedSamples, double timeLimit)
    : planned_(std::move(plannedSamples)), timeLimit_(timeLimit), tty_(isatty(fileno(stderr)) != 0),
      sceneStart_(std::chrono::steady_clock::now()), lastPrint_(sceneStart_) {}

void BatchProgress::BeginScene(size_t index, std::string label) {
  index_ = index;
  label_ = std::move(label);
  sceneStart_ = lastPrint_ = std::chrono::steady_clock::now();
  printed_ = false;
}

std::string BatchProgress::Line(uint64_t done, uint64_t total, double elapsed) const {
  const double frac = total ? double(done) / double(total) : 1.0;
  // The scene's time left by its own rate, never beyond its time limit.
  double sceneLeft = frac > 0 ? elapsed * (1 - frac) / frac : -1;  // -1: not known yet
  if (timeLimit_ > 0) {
    const double toLimit = std::max(0.0, timeLimit_ - elapsed);
    sceneLeft = sceneLeft >= 0 ? std::min(sceneLeft, toLimit) : toLimit;
  }
  std::string prefix, batch;
  if (planned_.size() > 1) {
    prefix = fmt::format("[{}/{}] ", index_ + 1, planned_.size());
    // Batch by samples: the scenes ended, this one's real total, the later ones' plans.
    const std::vector<uint64_t> later(planned_.begin() + std::min(index_ + 1, planned_.size()), planned_.end());
    uint64_t batchTotal = finishedSamples_ + total;
    for (const uint64_t n : later) batchTotal += n;
    const double batchFrac = batchTotal ? double(finishedSamples_ + done) / double(batchTotal) : 1.0;
    const double seconds = finishedSeconds_ + elapsed;
    const double rate = seconds > 0 ? double(finishedSamples_ + done) / seconds : 0;
    batch = fmt::format("batch {:.0f}%, {} left", 100 * batchFrac,
                        FormatDuration(BatchSecondsLeft(sceneLeft, later, rate, timeLimit_)));
  }
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = std::clamp(int(frac * kWidth + 0.5), 0, kWidth);
    return fmt::format("\r{}{} [{}{}] {:5.1f}%  {} left{}\033[K", prefix, label_, std::string(size_t(filled), '#'),
                       std::string(size_t(kWidth - filled), '.'), 100 * frac, FormatDuration(sceneLeft),
                       batch.empty() ? "" : " (" + batch + ")");
  }
  return fmt::format("{}{} {:.1f}% ({} elapsed, {} left{})\n", prefix, label_, 100 * frac, FormatDuration(elapsed),
                     FormatDuration(sceneLeft), batch.empty() ? "" : "; " + batch);
}

void BatchProgress::Update(uint64_t done, uint64_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (!tty_ && done < total && std::chrono::duration<double>(now - lastPrint_).count() < kPlainLineSeconds) return;
  lastPrint_ = now;
  const std::string line = Line(done, total, Since(sceneStart_));
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  printed_ = true;
}

void BatchProgress::EndScene(uint64_t samplesDone) {
  if (tty_ && printed_) std::fputs("\n", stderr);
  printed_ = false;
  finishedSamples_ += samplesDone;
  finishedSeconds_ += Since(sceneStart_);
  if (index_ < planned_.size()) planned_[index_] = 0;
}

Progress::Progress(std::string label) : batch_({0}, 0) { batch_.BeginScene(0, std::move(label)); }

void Progress::Update(uint64_t done, uint64_t total) {
  done_ = done;
  batch_.Update(done, total);
}

void Progress::Finish() { batch_.EndScene(done_); }

}  // namespace wf
