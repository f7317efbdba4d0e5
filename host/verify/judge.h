// The verdict of `luz verify` (and of luz::api::verify): a seeded sample of a kernel image's
// pixels re-rendered by the double reference, each difference over 1/255 explained by the
// fragility probe or not (docs/crosscheck.md, "luz verify").
#pragma once

#include "image/image.h"
#include "image/metrics.h"
#include "scene/scene.h"
#include "verify/fragility.h"

#include <cstdint>
#include <vector>

namespace luz {

struct JudgedPixel {
    int x, y;
    double error;  // largest channel difference
    float kernel[3], reference[3];
    Verdict why;  // the fragile decision that explains the pixel, if any
};

struct Judgement {
    bool pass = false;
    std::size_t sampled = 0, fragile = 0, unexplained = 0;
    ErrorMetrics all, robust;  // every sampled pixel; the non-fragile ones
    double min_psnr = 0;       // the threshold applied
    // The floors no fragile decision excuses (verify/sample_floors.h): the sampled pixels over
    // 1/255, explained or not, against the most float rounding explains, and the PSNR over the
    // whole sample against what legitimately flipped pixels can cost.
    std::size_t over = 0;
    double over_floor = 0, psnr_floor = 0;
    bool within_floors = false;
    // The verdict the fragility probe alone gives (pass without the floors): every sampled pixel
    // over 1/255 explained, the rest within min_psnr. Where it passes and the floors fail, the
    // probe explained away what no rounding can (VerifyCli.FloorsFailWhatTheProbeExplainsAway).
    bool probe_pass = false;
    double reference_seconds = 0;
    std::vector<JudgedPixel> pixels;  // the sample, worst first
};

// min_psnr 0: 60 dB, or 50 dB when the scene refracts. `bad_samples`: the kernels' NaN/Inf count.
// `probe`: the kernels the image came from (whether they computed in double what the scene's
// features ask for: not the universal kernel, nor on a device without fp64).
Judgement judge_kernel_image(const Scene& scene, const Image& image, std::uint64_t bad_samples, int pixels,
                             unsigned seed, double min_psnr, const ProbeOptions& probe = {});

}  // namespace luz
