#pragma once
// Stage texture-lookup: the colour each hit's BSDF reads (diffuse albedo, microfacet kd), from
// its texture at the hit's uv or its constant, into the ray queue's colour columns, where the
// BSDF kernels and the direct integrator's point lights read it. Planned only for scenes with
// a textured BSDF (kernels/plan.cpp); it runs after resolve-hits (and resolve-sphere-hits,
// which leaves a sphere hit's uv in u, v), while the hit columns still hold the barycentrics.
// Maths: core/texture-inl.h, the same code as the scalar SurfaceColour (core/texture.h).

#include <cstddef>

#include "core/texture.h"
#include "kernels/queues.h"

namespace wf {

/// The colours of q's entries [0, size) into q->colourR/G/B (reserved to q's capacity here).
void LookupTextures(const TextureTable& textures, RayQueue* q);

/// LookupTextures on entries [b, e) (whole vectors from b; the columns reserved), this thread.
void LookupTextureLanes(const TextureTable& textures, size_t b, size_t e, RayQueue* q);

}  // namespace wf
