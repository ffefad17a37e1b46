// bench's rng/ benchmarks over 4096 keys, the random numbers every BSDF, light and camera kernel
// draws: rng/uniform4 is Uniform4Batch (Philox4x32-10 on 16 lanes, the independent sampler),
// rng/sobol SampleBatch of the sobol sampler (both pairs of a group, or one value). Counter `keys`:
// keys (one or four uniforms each) per second. Registered by a static initializer,
// as bench_math.cpp.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "core/rng_simd.h"
#include "core/sampler.h"

namespace wf {
namespace {

constexpr size_t kKeys = 4096;

// The keys of a bounce's queue: pixels scattered over a 512x512 image, a few sample indices.
void MakeKeys(std::vector<uint32_t>* pixel, std::vector<uint32_t>* sample) {
  pixel->resize(kKeys);
  sample->resize(kKeys);
  for (size_t i = 0; i < kKeys; ++i) {
    (*pixel)[i] = uint32_t(i * 2654435761u % 262144u);
    (*sample)[i] = uint32_t(i / 97);
  }
}

void BenchUniform4(benchmark::State& state, int outputs) {
  std::vector<uint32_t> pixel, sample, group(kKeys, 7u);
  MakeKeys(&pixel, &sample);
  std::vector<float> out[4];
  for (auto& o : out) o.resize(kKeys);
  for (auto _ : state) {
    Uniform4Batch(0x5eed, pixel.data(), sample.data(), group.data(), kKeys, out[0].data(),
                  outputs > 1 ? out[1].data() : nullptr, outputs > 2 ? out[2].data() : nullptr,
                  outputs > 3 ? out[3].data() : nullptr);
    benchmark::DoNotOptimize(out[0].data());
    benchmark::ClobberMemory();
  }
  state.counters["keys"] = benchmark::Counter(double(kKeys), benchmark::Counter::kIsIterationInvariantRate);
}

// The same keys through the sobol sampler (group 7 is within its table).
void BenchSobol(benchmark::State& state, int outputs) {
  std::vector<uint32_t> pixel, sample, group(kKeys, 7u);
  MakeKeys(&pixel, &sample);
  std::vector<float> out[4];
  for (auto& o : out) o.resize(kKeys);
  const Sampler sobol{SamplerType::kSobol, 0x5eed, 16};
  for (auto _ : state) {
    SampleBatch(sobol, PairLayout::k01_23, pixel.data(), sample.data(), group.data(), kKeys, out[0].data(),
                outputs > 1 ? out[1].data() : nullptr, outputs > 2 ? out[2].data() : nullptr,
                outputs > 3 ? out[3].data() : nullptr);
    benchmark::DoNotOptimize(out[0].data());
    benchmark::ClobberMemory();
  }
  state.counters["keys"] = benchmark::Counter(double(kKeys), benchmark::Counter::kIsIterationInvariantRate);
}

bool RegisterRngBenchmarks() {
  for (int outputs : {1, 4}) {
    benchmark::RegisterBenchmark(("rng/uniform4/outputs:" + std::to_string(outputs)).c_str(), BenchUniform4, outputs)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("rng/sobol/outputs:" + std::to_string(outputs)).c_str(), BenchSobol, outputs)
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}

[[maybe_unused]] const bool kRegistered = RegisterRngBenchmarks();

}  // namespace
}  // namespace wf
