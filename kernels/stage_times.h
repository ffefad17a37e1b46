#pragma once
// Wall time per stage of a render, summed over its threads (`render --stage-times`): where a
// render's time goes, stage by stage, without a profiler. The scheduler times each stage call
// with a Scope; a render only pays for the clock reads when asked.

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kernels/plan.h"

namespace wf {

class StageTimes {
 public:
  /// Adds the wall time of its lifetime to the step's stage (each BSDF type counts on its
  /// own); does nothing for a null StageTimes.
  class Scope {
   public:
    Scope(StageTimes* times, const PlanStep& step) : times_(times), step_(step) {
      if (times_) start_ = std::chrono::steady_clock::now();
    }
    ~Scope() {
      if (!times_) return;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start_);
      times_->ns_[Key(step_)].fetch_add(uint64_t(ns.count()), std::memory_order_relaxed);
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StageTimes* times_;
    const PlanStep& step_;
    std::chrono::steady_clock::time_point start_;
  };
  /// Seconds per step of the plan, in plan order (camera, bounce, finish), named as
  /// `render --plan` names them ("bsdf diffuse" for a BSDF kernel).
  std::vector<std::pair<std::string, double>> Seconds(const Plan& plan) const;

 private:
  static constexpr size_t kKeys = size_t(Stage::kSplat) + 1 + kBsdfTypeCount;
  static size_t Key(const PlanStep& step) {
    return step.stage == Stage::kBsdf ? size_t(Stage::kSplat) + 1 + size_t(step.bsdf) : size_t(step.stage);
  }
  std::array<std::atomic<uint64_t>, kKeys> ns_{};
};

}  // namespace wf
