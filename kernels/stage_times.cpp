#include "kernels/stage_times.h"

#include "scene/scene_desc.h"

namespace wf {

std::vector<std::pair<std::string, double>> StageTimes::Seconds(const Plan& plan) const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto* steps : {&plan.camera, &plan.bounce, &plan.finish})
    for (const PlanStep& step : *steps) {
      std::string name = StageName(step.stage);
      if (step.stage == Stage::kBsdf) name += std::string(" ") + BsdfTypeName(step.bsdf);
      out.emplace_back(std::move(name), double(ns_[Key(step)].load(std::memory_order_relaxed)) * 1e-9);
    }
  return out;
}

}  // namespace wf
