#include "tools/analysis/sample_statistics.h"

#include <algorithm>

#include "kernels/renderer.h"

namespace wf {

RunningStats SceneLuminanceStats(const SceneDesc& scene, uint64_t samples, uint64_t seed) {
  const uint64_t pixels = uint64_t(scene.camera.width) * uint64_t(scene.camera.height);
  RenderSettings s;
  s.seed = seed;
  s.spp = int(std::max<uint64_t>(1, (samples + pixels - 1) / pixels));
  RunningStats stats;
  // Wavefronts arrive in order on the calling thread: a plain accumulation is deterministic.
  s.onSamples = [&](const SampleSlots& w) {
    for (size_t i = 0; i < w.size; ++i)
      stats.Add(Luminance(Color3(w.radianceR[i], w.radianceG[i], w.radianceB[i])));
  };
  RenderScene(scene, s);
  return stats;
}

RunningStats SceneLuminanceEstimates(const SceneDesc& scene, uint64_t samples, uint64_t seed, SamplerType sampler) {
  SceneDesc s = scene;
  s.sampler.type = sampler;
  if (sampler == SamplerType::kIndependent) return SceneLuminanceStats(s, samples, seed);
  RunningStats means;
  const uint64_t each = (samples + kSobolReplicates - 1) / kSobolReplicates;
  for (uint32_t r = 0; r < kSobolReplicates; ++r)
    means.Add(SceneLuminanceStats(s, each, seed * kSobolReplicates + r).Mean());
  return means;
}

}  // namespace wf
