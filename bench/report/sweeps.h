// The sweeps of the speed-against-error report. Each setting is rendered by the kernels and
// compared with a high-accuracy image of the double reference renderer, converged in the knob
// being swept; its time is the median of several renders, all settings timed round-robin at the
// end (a change in the machine's load then hits every setting alike):
//   light samples   1, 4, 16, 64, 256 per area light   vs  ref_light_samples (1024), same pixels
//   supersampling   1×1, 2×2, 4×4 stratified           vs  ref_supersampling² (8×8), same lights
//   depth           1..8, no cut-off                   vs  depth 16, no cut-off
//   cut-off         off, 1/1024, 1/256, 1/64 at depth 16   vs  depth 16, no cut-off
//   offset          robust, fixed 1e-3, 1e-4, 1e-5     vs  the scene as given
//   precision       float kernels (the base point), general kernel, -cl-fast-relaxed-math,
//                   double kernels (where the device has cl_khr_fp64), ref::Renderer<float>
//                                                      vs  the scene as given
//   scaled          the offset methods on the scaled test scenes (scaled_scenes.h): error and
//                   shadow-mask acne and leaks         vs  each scene's own reference
// Each knob has its own reference because a joint one would cost the product of them per pixel
// (1024 light samples × 64 rays per pixel); each curve therefore isolates one knob.
#pragma once

#include "cl/context.h"
#include "report/report_types.h"
#include "scene/scene.h"

#include <vector>

namespace luz::report {

// Runs the selected sweeps on `scene` (already at the report's resolution). The base setting
// (the scene as given, specialised float kernels) must agree with the reference (PSNR >= 40 dB,
// the cross-checks' sanity floor): otherwise an InternalError, because no error figure of a
// broken kernel means anything.
std::vector<Measurement> run_sweeps(const Context& ctx, const Options& options, const Scene& scene);

// Marks the Pareto front (time, RMSE) among the measurements of the report's own scene.
void mark_pareto(std::vector<Measurement>& m);

}  // namespace luz::report
