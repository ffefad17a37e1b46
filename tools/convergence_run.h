#pragma once
// Error versus time of integrators: for each, a progressive render of doubling sample ranges
// [0,1), [1,2), [2,4), ... merged as they come, compared with a reference after each pass,
// until a time budget is spent. The sampler is per pixel and sample index, so after n samples
// the merged image equals a single n-spp render.

#include <functional>
#include <string>
#include <vector>

#include "core/image.h"
#include "tools/analysis/image_metrics.h"
#include "kernels/renderer.h"
#include "scene/scene_desc.h"

namespace wf {

/// The clock a run is timed, budgeted and compared by. Wall time is what a user waits for; the
/// process's CPU time (all threads) is what the work costs, and on a machine shared with other
/// jobs it is the one that does not change with their load.
enum class ConvergenceClock { kWall, kCpu };

/// One point of a convergence curve: the image after `spp` samples per pixel. Times count the
/// scene build once and the sampling of every pass so far.
struct ConvergenceStep {
  int spp = 0;
  double seconds = 0;  ///< on the run's clock (what budgets, plots and comparisons use)
  double wallSeconds = 0, cpuSeconds = 0;
  ImageMetrics::Values error; ///< against the reference, over all channels
  Image image;                ///< the merged image at this point
};

/// The curve of one integrator under one path sampler.
struct ConvergenceCurve {
  std::string integrator;
  SamplerType sampler = SamplerType::kIndependent;
  std::vector<ConvergenceStep> steps;
  /// "path_mis" under the independent sampler, "path_mis/sobol" under sobol.
  std::string Label() const {
    return sampler == SamplerType::kIndependent ? integrator : integrator + "/" + SamplerName(sampler);
  }
};

/// convergence's default seed: never render's (a reference rendered with render's default and
/// a convergence run with its own would share every random number, and the error would fall to
/// the reference's rounding).
inline constexpr uint64_t kConvergenceDefaultSeed = 0x636f6e76;  // "conv"
static_assert(kConvergenceDefaultSeed != kRenderDefaultSeed);

/// How to run one curve.
struct ConvergenceSettings {
  double budgetSeconds = 60;  ///< stop when the next pass would not fit (a last shorter pass may)
  ConvergenceClock clock = ConvergenceClock::kWall;
  int width = 0, height = 0;  ///< resolution override (0: the scene's)
  uint64_t seed = kConvergenceDefaultSeed;
  bool clamp = false;         ///< compare both images clamped to [0, 1] (8-bit references)
  /// The path samplers to run each integrator with (empty: the scene's own).
  std::vector<SamplerType> samplers;
  /// Called after each step (for a progress line).
  std::function<void(const ConvergenceCurve&)> onStep;
};

/// Renders `scene` with its integrator replaced by each of `integrators` (other integrator
/// properties kept), under each of settings.samplers (one curve per pair, integrators outer),
/// one pass of each in turn, and records the error against `reference` after
/// each pass; every integrator gets the whole budget. Throws wf::Error when an integrator is
/// unknown or the reference's size differs from the render's (before rendering).
std::vector<ConvergenceCurve> RunConvergence(const SceneDesc& scene, const std::vector<std::string>& integrators,
                                             const Image& reference, const ConvergenceSettings& settings);

/// `image` with every value clamped to [0, 1] (what an 8-bit reference keeps).
Image ClampedToUnit(const Image& image);

/// The noise a reference adds to every error measured against it, from two independent half
/// renders whose merge is the reference: E[mse(X, R)] = mse(X, truth) + var(R), and
/// mse(A, B) = 2 var(half) = 4 var(R). Gives mse, rmse and relMse (MAPE does not add up this
/// way; it is NaN). Throws wf::Error when the halves differ in size.
ImageMetrics::Values ReferenceNoiseFloor(const Image& halfA, const Image& halfB, bool clamp);

/// The metric named "rmse", "relmse" or "mape" of a step.
double StepMetric(const ConvergenceStep& step, const std::string& metric);

/// The metric at time `seconds`, interpolated linearly in log(time)-log(error) between the two
/// steps around it (the first or last step's value outside the curve).
double MetricAtTime(const ConvergenceCurve& curve, const std::string& metric, double seconds);

/// The index of the step whose time is nearest to `seconds` (the curve must not be empty).
size_t NearestStep(const ConvergenceCurve& curve, double seconds);

}  // namespace wf
