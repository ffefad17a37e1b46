// Paths that ended stay in the ray queue until the next compact-hits (kernels/continue_paths.h):
// an empty extent (tnear 0 > tfar -1), the rest of the ray whatever the BSDF kernel left there,
// NaN included. Every trace API must skip them without handing them to Embree (whose packet
// kernels check each valid lane's ray for finite values, asserting in a debug build), report
// them as misses, and give the live rays the hits they get in a queue without them;
// compact-hits must then drop them with the misses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "kernels/compact_hits.h"
#include "kernels/intersect.h"

namespace wf {
namespace {

// A floor quad at y = 0 spanning [-10, 10]^2 in x and z.
SceneDesc Floor() {
  SceneDesc scene;
  scene.bsdfs.push_back(BsdfDesc{});
  MeshDesc m;
  m.bsdf = 0;
  m.positions = {{-10, 0, -10}, {10, 0, -10}, {10, 0, 10}, {-10, 0, 10}};
  m.indices = {0, 1, 2, 0, 2, 3};
  scene.meshes.push_back(std::move(m));
  return scene;
}

// n rays from above towards the floor, some missing it (pointing up); every third one ended
// with a NaN origin and direction when `ended`.
void FillQueue(RayQueue* q, size_t n, bool ended) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(-12.0f, 12.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  q->Reserve(n);
  for (size_t i = 0; i < n; ++i) {
    q->orgX[i] = x(rng);
    q->orgY[i] = 5.0f;
    q->orgZ[i] = x(rng);
    q->dirX[i] = 0.1f;
    q->dirY[i] = i % 5 == 4 ? 1.0f : -1.0f;
    q->dirZ[i] = -0.2f;
    q->tnear[i] = 0.0f;
    q->tfar[i] = HUGE_VALF;
    q->slot[i] = uint32_t(i);
    if (ended && i % 3 == 1) {
      q->orgX[i] = q->dirY[i] = nan;
      q->dirZ[i] = HUGE_VALF;
      q->tfar[i] = -1.0f;
    }
  }
  q->size = n;
  q->live = n;
}

TEST(EndedPathsTest, EveryTraceApiSkipsThemAndCompactionDropsThem) {
  const SceneDesc scene = Floor();
  constexpr size_t kRays = 203;  // a partial last packet
  for (TraceApi api : {TraceApi::kStream, TraceApi::kPacket16, TraceApi::kSingle}) {
    AccelOptions options;
    options.api = api;
    RayTracer tracer(scene, options);
    tracer.ReserveConstants(RoundUpToLanes(kRays));  // the stream calls' shared columns
    RayQueue clean, mixed;
    FillQueue(&clean, kRays, false);
    FillQueue(&mixed, kRays, true);
    for (Coherence c : {Coherence::kCoherent, Coherence::kIncoherent}) {
      tracer.Intersect(clean, 0, kRays, c);
      tracer.Intersect(mixed, 0, kRays, c);
      size_t hits = 0;
      for (size_t i = 0; i < kRays; ++i) {
        if (i % 3 == 1) {
          EXPECT_EQ(mixed.geomId[i], RayTracer::kInvalidId) << i;
          EXPECT_EQ(mixed.tfar[i], -1.0f) << i;
          continue;
        }
        EXPECT_EQ(mixed.geomId[i], clean.geomId[i]) << i;
        EXPECT_EQ(mixed.tfar[i], clean.tfar[i]) << i;
        hits += clean.geomId[i] != RayTracer::kInvalidId;
      }
      EXPECT_GT(hits, kRays / 3);  // the floor is hit: the test compares real hits
      // Compaction keeps exactly the live hits, in order.
      RayQueue compacted;
      CopyQueue(mixed, &compacted);
      CompactHits(&compacted);
      size_t j = 0;
      for (size_t i = 0; i < kRays; ++i) {
        if (i % 3 == 1 || clean.geomId[i] == RayTracer::kInvalidId) continue;
        ASSERT_LT(j, compacted.size);
        EXPECT_EQ(compacted.slot[j], uint32_t(i));
        ++j;
      }
      EXPECT_EQ(compacted.size, j);
      EXPECT_EQ(compacted.live, j);
      // The next round starts from the same rays.
      FillQueue(&clean, kRays, false);
      FillQueue(&mixed, kRays, true);
    }
  }
}

}  // namespace
}  // namespace wf
