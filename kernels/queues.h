#pragma once
// The wavefront's structure-of-arrays queues. Each queue is declared once as a column list
// (X-macro), so allocation, compaction and memory accounting cannot miss a column.
//
// Column order follows Embree's RTCRayNp / RTCHitNp, so intersection is pointer binding plus
// one call. Columns Embree needs but we never vary (time, mask, id, flags, instID) point into
// shared constant columns (ConstantColumns) instead of costing memory per queue.
//
// Lifetime of one bounce: `RayQueue` holds the rays of the live paths (entry i of every column
// belongs to path i); after intersection its hit columns are filled; surface resolution
// overwrites the ray origin with the hit point and fills the shading frame columns.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

#include "core/soa.h"

namespace wf {

/// Bit 31 of an entry-list entry (a queue position): the lane is carried along with its
/// neighbours but is not one of the list's entries (kernels/classify_hits.h, dense blocks).
inline constexpr uint32_t kEntryNotLive = 0x80000000u;

// Ray columns, in RTCRayNp order (time/mask/id/flags come from ConstantColumns).
#define WF_RAY_COLUMNS(X) \
  X(float, orgX)          \
  X(float, orgY)          \
  X(float, orgZ)          \
  X(float, tnear)         \
  X(float, dirX)          \
  X(float, dirY)          \
  X(float, dirZ)          \
  X(float, tfar)

// Hit columns, in RTCHitNp order (instID comes from ConstantColumns' scratch).
#define WF_HIT_COLUMNS(X) \
  X(float, ngX)           \
  X(float, ngY)           \
  X(float, ngZ)           \
  X(float, u)             \
  X(float, v)             \
  X(uint32_t, primId)     \
  X(uint32_t, geomId)

// Shading frame after surface resolution: unit shading normal (interpolated vertex normal, or
// the geometric normal), unit geometric normal, and the hit point's error bound for offsets.
#define WF_SURFACE_COLUMNS(X) \
  X(float, nsX)               \
  X(float, nsY)               \
  X(float, nsZ)               \
  X(float, pError)

// Path state carried from bounce to bounce. `slot` is the path's index in the wavefront's
// per-sample result arrays; `pixel` (full-image index y * width + x) and `sample` (index
// within the pixel) are the keys of its random numbers, carried with the path so the kernels
// that draw them load them in order instead of gathering them through the slot; throughput
// `beta`, accumulated eta (for russian roulette), the pdf (solid angle) and flags of the
// previous vertex (for MIS of emitter hits).
#define WF_PATH_COLUMNS(X) \
  X(uint32_t, slot)        \
  X(uint32_t, pixel)       \
  X(uint32_t, sample)      \
  X(uint32_t, depth)       \
  X(float, betaR)          \
  X(float, betaG)          \
  X(float, betaB)          \
  X(float, eta)            \
  X(float, prevPdf)        \
  X(uint32_t, prevFlags)

// Shadow rays carry the contribution they add when unoccluded (no back-pointers needed).
// For next-event estimation the light-sampling stage first stores the light's Le / pdf in the
// contribution and its solid-angle pdf in lightPdf (0 for a point light); the BSDF kernel then
// multiplies in throughput, BSDF value, cosine and MIS weight.
#define WF_SHADOW_COLUMNS(X) \
  X(uint32_t, slot)          \
  X(float, contribR)         \
  X(float, contribG)         \
  X(float, contribB)         \
  X(float, lightPdf)

/// Bits of RayQueue::prevFlags.
inline constexpr uint32_t kPrevDelta = 1u;  ///< the previous vertex sampled a delta lobe (or is the camera)

#define WF_DECLARE_COLUMN(type, name) Column<type> name;
#define WF_RESERVE_COLUMN(type, name) name.Reserve(capacity);
#define WF_COUNT_BYTES(type, name) bytes += sizeof(type);

/// Rays of live paths with their hits, shading frames and path state (one entry per path).
struct RayQueue {
  WF_RAY_COLUMNS(WF_DECLARE_COLUMN)
  WF_HIT_COLUMNS(WF_DECLARE_COLUMN)
  WF_SURFACE_COLUMNS(WF_DECLARE_COLUMN)
  WF_PATH_COLUMNS(WF_DECLARE_COLUMN)
  /// The colour the hit's BSDF reads (diffuse albedo, microfacet kd), from texture-lookup to
  /// the end of the bounce; reserved and written only in plans with textures
  /// (kernels/texture_lookup.h), never compacted (CopyQueue copies them for the bench).
  Column<float> colourR, colourG, colourB;
  size_t size = 0;  ///< entries [0, size)
  /// Entries whose ray the next trace follows. After continue-paths the other size - live
  /// entries are paths that ended, with an empty ray extent (tnear > tfar): Embree skips them
  /// and compact-hits drops them with the misses.
  size_t live = 0;

  void Reserve(size_t capacity) {
    WF_RAY_COLUMNS(WF_RESERVE_COLUMN)
    WF_HIT_COLUMNS(WF_RESERVE_COLUMN)
    WF_SURFACE_COLUMNS(WF_RESERVE_COLUMN)
    WF_PATH_COLUMNS(WF_RESERVE_COLUMN)
  }
  size_t Capacity() const { return orgX.Capacity(); }
  /// Bytes of storage per path entry.
  static constexpr size_t BytesPerEntry() {
    size_t bytes = 0;
    WF_RAY_COLUMNS(WF_COUNT_BYTES)
    WF_HIT_COLUMNS(WF_COUNT_BYTES)
    WF_SURFACE_COLUMNS(WF_COUNT_BYTES)
    WF_PATH_COLUMNS(WF_COUNT_BYTES)
    return bytes;
  }
};

/// Shadow rays (occlusion queries) with the contribution each adds to its path when unoccluded.
struct ShadowQueue {
  WF_RAY_COLUMNS(WF_DECLARE_COLUMN)
  WF_SHADOW_COLUMNS(WF_DECLARE_COLUMN)
  size_t size = 0;

  void Reserve(size_t capacity) {
    WF_RAY_COLUMNS(WF_RESERVE_COLUMN)
    WF_SHADOW_COLUMNS(WF_RESERVE_COLUMN)
  }
  size_t Capacity() const { return orgX.Capacity(); }
  static constexpr size_t BytesPerEntry() {
    size_t bytes = 0;
    WF_RAY_COLUMNS(WF_COUNT_BYTES)
    WF_SHADOW_COLUMNS(WF_COUNT_BYTES)
    return bytes;
  }
};

/// Per-sample results of one wavefront, indexed by slot (the sample's position in the
/// wavefront's canonical order): where on the film it landed and the radiance its path
/// gathered. Splatting reads these in slot order. (Which pixel and sample it is travels with
/// the path, RayQueue::pixel and ::sample.)
struct SampleSlots {
  Column<float> filmX, filmY;
  Column<float> radianceR, radianceG, radianceB;
  size_t size = 0;

  void Reserve(size_t capacity) {
    for (auto* c : {&filmX, &filmY, &radianceR, &radianceG, &radianceB}) c->Reserve(capacity);
  }
  static constexpr size_t BytesPerEntry() { return 5 * sizeof(float); }
};

/// Embree columns that hold the same value for every ray: time 0, mask all ones, id and flags
/// 0, and a scratch column Embree writes instance ids into. Shared by all queues of a renderer.
struct ConstantColumns {
  Column<float> time;
  Column<uint32_t> mask, zero, instIdScratch;
  void Reserve(size_t capacity) {
    if (time.Capacity() >= capacity) return;
    time.Reserve(capacity);
    mask.Reserve(capacity);
    zero.Reserve(capacity);
    instIdScratch.Reserve(capacity);
    time.Fill(0.0f, time.Capacity());
    mask.Fill(0xFFFFFFFFu, mask.Capacity());
    zero.Fill(0u, zero.Capacity());
  }
};

// No copy of an empty queue: its columns may be unallocated, and memcpy from null is undefined.
#define WF_COPY_COLUMN(type, name) \
  if (src.size > 0) std::memcpy(dst->name.data(), src.name.data(), RoundUpToLanes(src.size) * sizeof(type));

/// Copies src's entries [0, size) (whole lanes) into dst, reserving dst to src's capacity:
/// snapshots of realistic queues for the bench and the tests.
inline void CopyQueue(const RayQueue& src, RayQueue* dst) {
  dst->Reserve(src.Capacity());
  WF_RAY_COLUMNS(WF_COPY_COLUMN)
  WF_HIT_COLUMNS(WF_COPY_COLUMN)
  WF_SURFACE_COLUMNS(WF_COPY_COLUMN)
  WF_PATH_COLUMNS(WF_COPY_COLUMN)
  if (src.colourR.Capacity() > 0) {  // texture-lookup's colours, for stages that read them
    for (Column<float>* c : {&dst->colourR, &dst->colourG, &dst->colourB}) c->Reserve(src.Capacity());
    WF_COPY_COLUMN(float, colourR)
    WF_COPY_COLUMN(float, colourG)
    WF_COPY_COLUMN(float, colourB)
  }
  dst->size = src.size;
  dst->live = src.live;
}
inline void CopyQueue(const ShadowQueue& src, ShadowQueue* dst) {
  dst->Reserve(src.Capacity());
  WF_RAY_COLUMNS(WF_COPY_COLUMN)
  WF_SHADOW_COLUMNS(WF_COPY_COLUMN)
  dst->size = src.size;
}
inline void CopyQueue(const SampleSlots& src, SampleSlots* dst) {
  dst->Reserve(src.filmX.Capacity());
  for (auto [from, to] : {std::pair{&src.filmX, &dst->filmX}, std::pair{&src.filmY, &dst->filmY},
                          std::pair{&src.radianceR, &dst->radianceR}, std::pair{&src.radianceG, &dst->radianceG},
                          std::pair{&src.radianceB, &dst->radianceB}})
    if (src.size > 0) std::memcpy(to->data(), from->data(), RoundUpToLanes(src.size) * sizeof(float));
  dst->size = src.size;
}

#undef WF_COPY_COLUMN
#undef WF_DECLARE_COLUMN
#undef WF_RESERVE_COLUMN
#undef WF_COUNT_BYTES

}  // namespace wf
