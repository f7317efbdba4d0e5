// host/verify's judgement of a kernel image as the API's VerifyResult (include/luz/luz.h): what
// luz::api::verify and luz::api::bench return, and what `luz verify` and `luz bench` print.
#pragma once

#include "image/image.h"
#include "luz/luz.h"
#include "scene/scene.h"

#include <cstdint>
#include <string>

namespace luz::api {

// The kernels' film of `scene` judged on options.pixels sampled pixels (verify/judge.h): the
// figures, the first options.worst pixels and the one-line summary. `bad_samples`: the kernels'
// NaN/Inf samples. `build_options`: the program's (Preparation::build_options), which say whether
// the kernels computed in double what the scene asks for (kernels_compute_in_double), so that the
// fragility probe models the kernels that made the film: the universal kernel, and every kernel
// on a device without fp64, are float.
VerifyResult judge_film(const luz::Scene& scene, const luz::Image& film, std::uint64_t bad_samples,
                        const VerifyOptions& options, const std::string& build_options);
bool kernels_compute_in_double(const std::string& build_options);

}  // namespace luz::api
