#pragma once
// Wall time per stage of a render, summed over its threads (`render --stage-times`): where a
// render's time goes, stage by stage, without a profiler. The scheduler adds each stage call's
// steady-clock time to its stage's counter; a render only pays for the clock reads when asked.

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kernels/plan.h"

namespace wf {

class StageTimes {
 public:
  /// Adds ns nanoseconds to the step's stage (each BSDF type counts on its own).
  void Add(const PlanStep& step, uint64_t ns) {
    ns_[Key(step)].fetch_add(ns, std::memory_order_relaxed);
  }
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
