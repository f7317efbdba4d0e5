// What "the kernels agree with the reference" means for a catalogue scene (tests/util/scenes.h),
// asserted on a cross-check (tests/util/crosscheck.h) by the image cross-check and by every
// build variant judged by the same bounds:
//   - no NaN or Inf in either film, no bad kernel sample, no invalid reference sample;
//   - PSNR over the image >= the target (60 dB, 50 dB with refraction) or the scene's stated
//     threshold, and the fraction of pixels over 1/255 within the scene's bound;
//   - every pixel over 1/255 is fragile (host/verify/fragility.h); one that is not is a bug,
//     whatever the metrics say;
//   - ray counts: eye and eye_hit identical; shadow, reflected and refracted identical for every
//     work-item except fragile ones.
// On failure the images are written under LUZ_TEST_OUTPUT_DIR/crosscheck/<stem>.*.
#pragma once

#include "util/crosscheck.h"

#include <string>

namespace luz::test {

void expect_catalogue_agreement(const std::string& stem, const std::string& catalogue_name, const Scene& scene,
                                const CrossCheck& x);

}  // namespace luz::test
