#include "api/verdict.h"

#include "verify/judge.h"

#include <algorithm>
#include <sstream>

namespace luz::api {

bool kernels_compute_in_double(const std::string& build_options) {
    return build_options.find("-DLUZ_SPHERE_FP64=1") != std::string::npos ||
           build_options.find("-DLUZ_TRIANGLE_FP64=1") != std::string::npos;
}

VerifyResult judge_film(const luz::Scene& scene, const luz::Image& film, std::uint64_t bad_samples,
                        const VerifyOptions& options, const std::string& build_options) {
    luz::ProbeOptions probe;
    probe.kernel_sphere_fp64 = kernels_compute_in_double(build_options);
    const Judgement j =
        judge_kernel_image(scene, film, bad_samples, options.pixels, options.seed, options.min_psnr, probe);
    VerifyResult v;
    v.bad_samples = bad_samples;
    v.pass = j.pass;
    v.sampled = j.sampled, v.fragile = j.fragile, v.unexplained = j.unexplained;
    v.non_finite = j.all.non_finite;
    v.max_abs = j.all.max_abs, v.rmse = j.all.rmse, v.psnr = j.all.psnr;
    v.worst_x = j.all.worst_x, v.worst_y = j.all.worst_y;
    v.robust_psnr = j.robust.psnr;
    v.min_psnr = j.min_psnr;
    v.over = j.over;
    v.fraction_over = j.all.fraction_over;
    v.over_floor = j.over_floor, v.psnr_floor = j.psnr_floor;
    v.within_floors = j.within_floors;
    v.probe_pass = j.probe_pass;
    v.reference_seconds = j.reference_seconds;
    const std::size_t listed = std::min(j.pixels.size(), static_cast<std::size_t>(std::max(0, options.worst)));
    for (std::size_t i = 0; i < listed; ++i) {
        const JudgedPixel& e = j.pixels[i];
        VerifyPixel p;
        p.x = e.x, p.y = e.y, p.error = e.error;
        std::copy_n(e.kernel, 3, p.kernel.begin());
        std::copy_n(e.reference, 3, p.reference.begin());
        p.fragile = e.why.fragile();
        if (p.fragile) p.cause = cause_name(e.why.cause), p.detail = e.why.detail;
        v.worst.push_back(std::move(p));
    }
    std::ostringstream line;
    line << (v.pass ? "PASS" : "FAIL") << ": " << v.sampled << " pixels, max abs " << v.max_abs << ", PSNR " << v.psnr
         << " dB (" << v.robust_psnr << " dB over the non-fragile, threshold " << v.min_psnr << "), " << v.unexplained
         << " unexplained";
    v.summary = line.str();
    return v;
}

}  // namespace luz::api
