#pragma once
// Ray queries. This header and intersect.cpp are the only places that know Embree: the device,
// the scene build and the batched closest-hit / occlusion calls (Embree 4 removed stream calls,
// so keeping them here keeps a port to one file).

#include <cstddef>
#include <memory>

#include "kernels/queues.h"
#include "scene/scene_desc.h"

namespace wf {

/// How rays are handed to Embree. kStream: rtcIntersectNp / rtcOccludedNp straight on the SoA
/// columns (no copies). kPacket16: copy 16 rays at a time into RTCRayHit16 and call
/// rtcIntersect16 / rtcOccluded16. kSingle: rtcIntersect1 / rtcOccluded1 per ray (Embree's
/// single-ray traversal, which its own path tracer uses). All give identical hits; they differ
/// in speed.
enum class TraceApi { kStream, kPacket16, kSingle };

/// Whether rays of a batch are coherent (camera and point-light shadow rays) or not (bounces).
/// Embree picks its traversal by this flag; the wrong one costs throughput.
enum class Coherence { kCoherent, kIncoherent };

/// BVH build quality (RTC_BUILD_QUALITY_*) and robust mode, knobs a later issue measures.
struct AccelOptions {
  enum class Quality { kLow, kMedium, kHigh } quality = Quality::kHigh;
  bool robust = false;
  bool compact = false;
  TraceApi api = TraceApi::kStream;
};

/// An Embree device and a committed scene of the SceneDesc's triangle meshes
/// (geomID = mesh index). Thread-safe for queries after construction.
class RayTracer {
 public:
  RayTracer(const SceneDesc& scene, const AccelOptions& options = {});
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  /// Closest hit for entries [begin, end) of `q`: fills the hit columns and tfar (geomId is
  /// kInvalidId on a miss). Parallel callers must use disjoint ranges.
  void Intersect(RayQueue& q, size_t begin, size_t end, Coherence coherence) const;

  /// Occlusion for entries [begin, end): tfar becomes -inf where the segment is blocked.
  void Occluded(ShadowQueue& q, size_t begin, size_t end, Coherence coherence) const;

  /// One ray at a time (scalar reference code and tests): closest hit along o + t d for t in
  /// [tnear, tfar]. Returns false on a miss.
  struct Hit {
    float t = 0, u = 0, v = 0;
    uint32_t geomId = kInvalidId, primId = kInvalidId;
  };
  bool IntersectOne(Vec3 o, Vec3 d, float tnear, float tfar, Hit* hit) const;
  /// True when something blocks o + t d for t in [tnear, tfar].
  bool OccludedOne(Vec3 o, Vec3 d, float tnear, float tfar) const;

  /// Scene bounds (world space), for scale-aware offsets and camera checks.
  Vec3 BoundsMin() const;
  Vec3 BoundsMax() const;

  /// Marker in geomId for a miss (RTC_INVALID_GEOMETRY_ID).
  static constexpr uint32_t kInvalidId = 0xFFFFFFFFu;

  /// Shared constant columns (time, mask, ...) sized for `capacity` rays; called by the
  /// renderer before any trace call with that many rays.
  void ReserveConstants(size_t capacity);

 struct Impl;  ///< Embree handles (defined in intersect.cpp only)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace wf
