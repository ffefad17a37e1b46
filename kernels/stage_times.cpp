#include "kernels/stage_times.h"

#include <utility>

namespace wf {

std::vector<std::pair<std::string, double>> StageTimes::Seconds(const Plan& plan) const {
  std::vector<std::pair<std::string, double>> out;
  std::array<bool, kKeys> listed{};
  // A stage the plan repeats (direct's per-light steps) is listed once, with its total.
  for (const auto* steps : {&plan.camera, &plan.bounce, &plan.finish})
    for (const PlanStep& step : *steps) {
      if (std::exchange(listed[Key(step)], true)) continue;
      const std::string name = step.stage == Stage::kSamplePointLight ? StageName(step.stage) : StepName(step);
      out.emplace_back(name, double(ns_[Key(step)].load(std::memory_order_relaxed)) * 1e-9);
    }
  return out;
}

}  // namespace wf
