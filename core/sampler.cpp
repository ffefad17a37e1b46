#include "core/sampler.h"

#include <algorithm>

#include "core/rng_simd.h"
#include "core/sobol_simd.h"

namespace wf {

const char* SamplerName(SamplerType t) { return t == SamplerType::kSobol ? "sobol" : "independent"; }

bool ParseSamplerName(const std::string& name, SamplerType* type) {
  for (SamplerType t : {SamplerType::kIndependent, SamplerType::kSobol})
    if (name == SamplerName(t)) {
      *type = t;
      return true;
    }
  return false;
}

void SampleBatch(const Sampler& sampler, PairLayout layout, const uint32_t* pixel, const uint32_t* sample,
                 const uint32_t* group, size_t n, float* out0, float* out1, float* out2, float* out3) {
  // A batch's lanes share one depth in a render, so it is all sequence or all Philox; a mixed
  // batch takes the sequence on its lanes and Philox after it for the lanes past the table.
  size_t beyond = 0;
  if (sampler.type == SamplerType::kSobol)
    beyond = size_t(std::count_if(group, group + n, [&](uint32_t g) { return !sampler.FromSequence(g); }));
  else
    beyond = n;
  if (beyond == n) {
    Uniform4Batch(sampler.seed, pixel, sample, group, n, out0, out1, out2, out3);
    return;
  }
  SobolBatch(sampler.seed, layout, pixel, sample, group, n, out0, out1, out2, out3);
  if (beyond == 0) return;
  float* const out[4] = {out0, out1, out2, out3};
  for (size_t j = 0; j < n; ++j)
    if (!sampler.FromSequence(group[j])) {
      const auto u = Uniform4(sampler.seed, pixel[j], sample[j], group[j]);
      for (int k = 0; k < 4; ++k)
        if (out[k]) out[k][j] = u[size_t(k)];
    }
}

}  // namespace wf
