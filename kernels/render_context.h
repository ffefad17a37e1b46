#pragma once
// Everything a render sets up before its first wavefront: features, plan, scene tables, ray
// tracer, camera and the canonical sample order of the crop window and sample range. The
// renderer runs wavefronts over it; the bench builds one to run single stages on captured
// queues, exactly as a render runs them.

#include <memory>

#include "core/film.h"
#include "kernels/plan.h"
#include "kernels/render_settings.h"
#include "kernels/scheduler.h"
#include "scene/scene_desc.h"
#include "scene/scene_features.h"

namespace wf {

/// A render's fixed inputs. Throws wf::Error on an unsupported integrator, a bad crop window
/// or an empty sample range, before anything is built.
struct RenderContext {
  RenderContext(const SceneDesc& scene, const RenderSettings& settings);

  SceneFeatures features;
  Plan plan;
  SceneTables tables;
  std::unique_ptr<RayTracer> tracer;
  StageInputs inputs;  ///< points into this object: the context must not move
  CropWindow crop;     ///< the pixels developed
  int spp = 0;
  uint32_t sampleBegin = 0, sampleEnd = 0;
  double buildSeconds = 0;

  RenderContext(const RenderContext&) = delete;
  RenderContext& operator=(const RenderContext&) = delete;

  /// Samples of the render, in canonical order (inputs.work.SampleCount()).
  uint64_t SampleCount() const { return inputs.work.SampleCount(); }
};

}  // namespace wf
