// luz::api::render, render_reference and verify (include/luz/luz.h): a Renderer's render
// (api/renderer.cpp), and host/verify's judgement of its film (api/verdict.h).
#include "api/renderer_impl.h"

#include "api/verdict.h"

namespace luz::api {

Image render(const Scene& scene, const Settings& settings, Stats* stats) {
    return Renderer(scene, settings).render(stats);
}

Image render_reference(const Scene& scene, const Settings& settings, Stats* stats, int threads) {
    Settings s = settings;
    s.engine = Engine::Reference;
    if (threads != 0) s.threads = threads;
    return Renderer(scene, s).render(stats);
}

namespace {

// What verify() refuses before it renders anything.
void check_verify(const Settings& settings, const VerifyOptions& options) {
    if (options.pixels < 1) throw Error("verify: pixels must be >= 1", true);
    if (!(options.min_psnr >= 0.0)) throw Error("verify: min_psnr must be >= 0 (0: the default threshold)", true);
    if (options.worst < 0) throw Error("verify: worst must be >= 0", true);
    if (settings.crop) throw Error("verify: settings.crop: verify judges the whole frame", true);
    if (settings.engine != Engine::Kernels)
        throw Error("verify: settings.engine: verify judges the kernels' image", true);
}

}  // namespace

VerifyResult verify(const Renderer& renderer, const VerifyOptions& options, Stats* stats) {
    const Renderer::Impl& r = renderer.impl();
    check_verify(r.settings, options);
    VerifyResult result = guarded([&] {
        Stats s;
        const luz::Image film = r.film(&s);
        if (stats) *stats = s;
        if (r.watch->failed()) return VerifyResult{};  // rethrown below
        if (s.cancelled) throw UserError("verify: the render was cancelled, there is nothing to judge");
        return judge_film(r.drawn(), film, s.bad_samples, options, r.preparation.build_options);
    });
    r.watch->rethrow();
    return result;
}

VerifyResult verify(const Scene& scene, const Settings& settings, const VerifyOptions& options, Stats* stats) {
    check_verify(settings, options);
    return verify(Renderer(scene, settings), options, stats);
}

}  // namespace luz::api
