#pragma once
// The determinism check the render tests share: a scene's image must not depend on the thread
// count, the stream size or the wavefront size.

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <tuple>
#include <vector>

#include "kernels/renderer.h"

namespace wf::test {

/// Renders `scene` at width x height, 4 spp, seed 5, on 1 thread with streams of 4096 and
/// wavefronts of 2^18, then on 2 threads with 37 and 1000, and expects equal bits.
inline void ExpectSameImageForAnyThreadsAndStreams(const SceneDesc& scene, int width, int height) {
  std::vector<Image> images;
  for (auto [threads, stream, wavefront] :
       {std::tuple{1, size_t(4096), size_t(1) << 18}, std::tuple{2, size_t(37), size_t(1000)}}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.spp = 4;
    s.seed = 5;
    s.streamSize = stream;
    s.wavefrontSize = wavefront;
    images.push_back(RenderScene(scene, s).image);
  }
  EXPECT_EQ(std::memcmp(images[0].Data(), images[1].Data(), images[0].PixelCount() * 3 * sizeof(float)), 0)
      << scene.integrator.type;
}

}  // namespace wf::test
