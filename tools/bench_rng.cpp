// bench's rng/uniform4 benchmark: Uniform4Batch (Philox4x32-10 on 16 lanes) over 4096 keys, the
// random numbers every BSDF, light and camera kernel draws. Counter: millions of keys (four
// uniforms each) per second. Registered by a static initializer, as bench_math.cpp.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "core/rng_simd.h"

namespace wf {
namespace {

constexpr size_t kKeys = 4096;

void BenchUniform4(benchmark::State& state, int outputs) {
  std::vector<uint32_t> pixel(kKeys), sample(kKeys), group(kKeys, 7u);
  for (size_t i = 0; i < kKeys; ++i) {
    pixel[i] = uint32_t(i * 2654435761u % 262144u);
    sample[i] = uint32_t(i / 97);
  }
  std::vector<float> out[4];
  for (auto& o : out) o.resize(kKeys);
  for (auto _ : state) {
    Uniform4Batch(0x5eed, pixel.data(), sample.data(), group.data(), kKeys, out[0].data(),
                  outputs > 1 ? out[1].data() : nullptr, outputs > 2 ? out[2].data() : nullptr,
                  outputs > 3 ? out[3].data() : nullptr);
    benchmark::DoNotOptimize(out[0].data());
    benchmark::ClobberMemory();
  }
  state.counters["Mkeys/s"] = benchmark::Counter(double(kKeys) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

bool RegisterRngBenchmarks() {
  for (int outputs : {1, 4})
    benchmark::RegisterBenchmark(("rng/uniform4/outputs:" + std::to_string(outputs)).c_str(), BenchUniform4, outputs)
        ->Unit(benchmark::kMicrosecond);
  return true;
}

[[maybe_unused]] const bool kRegistered = RegisterRngBenchmarks();

}  // namespace
}  // namespace wf
