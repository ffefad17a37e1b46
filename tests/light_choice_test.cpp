// Light sampling's choice on SIMD lanes (kernels/sample_lights.h) against the scalar functions
// it replaced: the same light, the same triangle as DiscretePdf::SampleReuse and the same
// reused sample, bit for bit, for emitters small enough to count bounds and large enough to
// walk a guide table (with zero-area triangles and samples on the cdf's own values).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <vector>

#include "core/soa.h"
#include "kernels/intersect.h"
#include "kernels/sample_lights.h"
#include "kernels/queues.h"
#include "kernels/scene_tables.h"
#include "scene/obj_loader.h"

namespace wf {
namespace {

// A strip of `n` triangles in the plane z = k, of areas that vary (some zero).
MeshDesc Strip(int n, int k, std::mt19937& rng) {
  MeshDesc m;
  std::uniform_real_distribution<float> h(0.0f, 2.0f);
  for (int t = 0; t < n; ++t) {
    const float x = float(t), height = (t % 7 == 3) ? 0.0f : h(rng);
    const uint32_t b = uint32_t(m.positions.size());
    m.positions.push_back({x, 0, float(k)});
    m.positions.push_back({x + 1, 0, float(k)});
    m.positions.push_back({x, height, float(k)});
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  }
  ComputeTriangleAreas(m);
  return m;
}

// Emitters of the given triangle counts (plus a point light if asked), entries of random
// hits, depths and samples: every lane's choice against the scalar one.
void ExpectLanesEqualScalar(const std::vector<int>& sizes, bool pointLight, bool normalised = true) {
  std::mt19937 rng(7);
  SceneDesc scene;
  scene.bsdfs.resize(2);
  scene.bsdfs[1].type = BsdfType::kMirror;  // hits on it sample no light
  for (int k = 0; k < int(sizes.size()); ++k) {
    MeshDesc m = Strip(sizes[k], k, rng);
    if (!normalised) {  // weights appended but never normalised: no guide table
      DiscretePdf raw;
      for (size_t t = 0; t < m.TriangleCount(); ++t) raw.Append(m.triangleAreas.Pmf(t) * 3.0f);
      m.triangleAreas = raw;
    }
    m.bsdf = k == 2 ? 1 : 0;  // (with one emitter, misses and the depth cap still vary)
    m.emitter = int(scene.emitters.size());
    EmitterDesc e;
    e.type = EmitterType::kArea;
    e.radiance = Color3(1.0f);
    e.mesh = k;
    scene.emitters.push_back(e);
    scene.meshes.push_back(std::move(m));
  }
  if (pointLight) {
    EmitterDesc point;
    point.type = EmitterType::kPoint;
    point.power = Color3(1.0f);
    scene.emitters.push_back(point);
  }
  const SceneTables t = MakeSceneTables(scene);
  const size_t emitters = t.emitters.size();

  constexpr size_t n = 250;  // a partial last vector
  RayQueue q;
  q.Reserve(kLightChunk);
  LightLaneBuffers b;
  alignas(64) float u0[kLightChunk] = {};
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int round = 0; round < 200; ++round) {
    for (size_t j = 0; j < n; ++j) {
      q.geomId[j] = j % 11 == 0 ? RayTracer::kInvalidId : uint32_t(rng() % scene.meshes.size());
      q.depth[j] = uint32_t(rng() % 6);
      u0[j] = uni(rng);
      // Samples on cdf values and at the ends, where a bound decides.
      const uint32_t em = std::min(uint32_t(u0[j] * float(emitters)), uint32_t(emitters - 1));
      float u = uni(rng);
      if (em < scene.meshes.size() && rng() % 4 == 0) {
        const std::vector<float>& cdf = scene.meshes[em].triangleAreas.Cdf();
        u = cdf[rng() % cdf.size()];
      }
      if (rng() % 50 == 0) u = 0x1.fffffep-1f;
      b.u1[j] = std::min(u, 0x1.fffffep-1f);
      b.u2[j] = uni(rng);
    }
    for (size_t j = n; j < RoundUpToLanes(n); ++j) u0[j] = b.u1[j] = b.u2[j] = 0.0f;
    const std::vector<float> u1Before(b.u1, b.u1 + n);
    const int maxDepth = round % 2 ? 4 : -1;
    LightChoiceLanes(q, 0, n, u0, t, maxDepth, &b);
    for (size_t j = 0; j < n; ++j) {
      SCOPED_TRACE(::testing::Message() << "round " << round << " entry " << j);
      const uint32_t g = q.geomId[j];
      const bool active = g != RayTracer::kInvalidId && (maxDepth < 0 || int(q.depth[j]) < maxDepth) &&
                          !IsDeltaBsdf(BsdfType(t.meshBsdfType[g]));
      const uint32_t em = active ? std::min(uint32_t(u0[j] * float(emitters)), uint32_t(emitters - 1)) : 0u;
      ASSERT_EQ(b.emitter[j], em);
      ASSERT_EQ(b.flags[j], active ? (kLightActive | t.lights.flags[em]) : 0u);
      uint32_t record = t.lights.first[em];
      float u = u1Before[j];
      if (active && t.emitters[em].type == EmitterType::kArea) record += uint32_t(t.emitters[em].triangles->SampleReuse(u));
      ASSERT_EQ(b.record[j], record);
      ASSERT_EQ(std::bit_cast<uint32_t>(b.u1[j]), std::bit_cast<uint32_t>(u)) << b.u1[j] << " vs " << u;
    }
  }
}

TEST(LightChoice, LanesEqualTheScalarChoice) {
  ExpectLanesEqualScalar({1, 2, 5, 16, 17, 40, 1000}, true);
}

// More emitters than a vector holds: the per-emitter values are gathered, not permuted from a
// register (at most a vector of them: every case above).
TEST(LightChoice, LanesEqualTheScalarChoiceForManyLights) {
  std::vector<int> sizes;
  for (int k = 0; k < 20; ++k) sizes.push_back(1 + (k * 37) % 60);
  ExpectLanesEqualScalar(sizes, true);
}

// Tables made in code without Normalize have no guide: those lanes take the scalar path.
TEST(LightChoice, LanesEqualTheScalarChoiceWithoutGuideTables) {
  ExpectLanesEqualScalar({3, 40, 100}, true, false);
}

// One small light: every lane on the same emitter (its cdf in a register).
TEST(LightChoice, LanesEqualTheScalarChoiceForOneLight) {
  for (int n : {1, 2, 15, 16, 17}) {
    SCOPED_TRACE(n);
    ExpectLanesEqualScalar({n}, false);
  }
}

}  // namespace
}  // namespace wf
