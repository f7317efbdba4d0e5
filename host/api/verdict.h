// host/verify's judgement of a kernel image as the API's VerifyResult (include/luz/luz.h): what
// luz::api::verify and luz::api::bench return, and what `luz verify` and `luz bench` print.
#pragma once

#include "image/image.h"
#include "luz/luz.h"
#include "scene/scene.h"

#include <cstdint>

namespace luz::api {

// The kernels' film of `scene` judged on options.pixels sampled pixels (verify/judge.h): the
// figures, the first options.worst pixels and the one-line summary. `bad_samples`: the kernels'
// NaN/Inf samples.
VerifyResult judge_film(const luz::Scene& scene, const luz::Image& film, std::uint64_t bad_samples,
                        const VerifyOptions& options);

}  // namespace luz::api
