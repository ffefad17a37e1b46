#include "kernels/stage_times.h"

namespace wf {

std::vector<std::pair<std::string, double>> StageTimes::Seconds(const Plan& plan) const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto* steps : {&plan.camera, &plan.bounce, &plan.finish})
    for (const PlanStep& step : *steps)
      out.emplace_back(StepName(step), double(ns_[Key(step)].load(std::memory_order_relaxed)) * 1e-9);
  return out;
}

}  // namespace wf
