// luz::api::render, render_reference and verify (include/luz/luz.h): a Renderer's render
// (api/renderer.cpp), and host/verify's judgement of its film.
#include "api/renderer_impl.h"

#include "verify/judge.h"

#include <sstream>

namespace luz::api {

Image render(const Scene& scene, const Settings& settings, Stats* stats) { return Renderer(scene, settings).render(stats); }

Image render_reference(const Scene& scene, const Settings& settings, Stats* stats, int threads) {
    Settings s = settings;
    s.engine = Engine::Reference;
    if (threads != 0) s.threads = threads;
    return Renderer(scene, s).render(stats);
}

VerifyResult verify(const Scene& scene, const Settings& settings, const VerifyOptions& options, Stats* stats) {
    if (options.pixels < 1) throw Error("verify: pixels must be >= 1", true);
    if (!(options.min_psnr >= 0.0)) throw Error("verify: min_psnr must be >= 0 (0: the default threshold)", true);
    if (settings.crop) throw Error("verify: settings.crop: verify judges the whole frame", true);
    if (settings.engine != Engine::Kernels) throw Error("verify: settings.engine: verify judges the kernels' image", true);
    const Renderer renderer(scene, settings);
    const Renderer::Impl& r = renderer.impl();
    VerifyResult result = guarded([&] {
        Stats s;
        const luz::Image film = r.film(&s);
        if (stats) *stats = s;
        if (r.watch->failed()) return VerifyResult{};  // rethrown below
        if (s.cancelled) throw UserError("verify: the render was cancelled, there is nothing to judge");
        const Judgement j = judge_kernel_image(r.drawn(), film, s.bad_samples, options.pixels, options.seed, options.min_psnr);
        VerifyResult v;
        v.pass = j.pass;
        v.sampled = j.sampled, v.fragile = j.fragile, v.unexplained = j.unexplained;
        v.non_finite = j.all.non_finite;
        v.max_abs = j.all.max_abs, v.rmse = j.all.rmse, v.psnr = j.all.psnr;
        v.robust_psnr = j.robust.psnr;
        v.min_psnr = j.min_psnr;
        std::ostringstream line;
        line << (v.pass ? "PASS" : "FAIL") << ": " << v.sampled << " pixels, max abs " << v.max_abs << ", PSNR " << v.psnr
             << " dB (" << v.robust_psnr << " dB over the non-fragile, threshold " << v.min_psnr << "), " << v.unexplained
             << " unexplained";
        v.summary = line.str();
        return v;
    });
    r.watch->rethrow();
    return result;
}

}  // namespace luz::api
