// luz::api::render, render_reference and verify (include/luz/luz.h) over host/render,
// reference/ and host/verify.
#include "api/scene_impl.h"

#include "cl/context.h"
#include "cl/device.h"
#include "reference/reference.h"
#include "render/device_set.h"
#include "render/renderer.h"
#include "verify/judge.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <sstream>

namespace luz::api {

namespace {

luz::Scene prepared(const Scene& scene, const Settings& settings) {
    return apply_settings(scene.impl().scene, settings, [](const char* f) { return std::string("settings.") + f; });
}

Image rgba(const luz::Image& film) {
    Image out;
    out.width = film.width;
    out.height = film.height;
    out.rgba.resize(static_cast<std::size_t>(film.width) * film.height * 4);
    for (std::size_t p = 0, n = static_cast<std::size_t>(film.width) * film.height; p < n; ++p) {
        for (int c = 0; c < 3; ++c) out.rgba[p * 4 + c] = film.rgb[p * 3 + c];
        out.rgba[p * 4 + 3] = film.has_alpha() ? film.alpha[p] : 1.0f;
    }
    return out;
}

// The caller's progress callback, which may throw (a Python exception): the render is cancelled
// and the exception rethrown once the engine has stopped, never thrown through the engine.
class Watcher {
public:
    explicit Watcher(const Settings& s) : fn_(s.progress) {}
    const std::atomic<bool>* cancel() const { return &cancel_; }
    void operator()(std::size_t done, std::size_t total) {
        if (!fn_ || cancel_) return;
        try {
            if (!fn_(done, total)) cancel_ = true;
        } catch (...) {
            error_ = std::current_exception();
            cancel_ = true;
        }
    }
    // The callback's own exception (a Python one), rethrown as it was, outside guarded().
    bool failed() const { return error_ != nullptr; }
    void rethrow() const {
        if (error_) std::rethrow_exception(error_);
    }

private:
    std::function<bool(std::size_t, std::size_t)> fn_;
    std::atomic<bool> cancel_{false};
    std::exception_ptr error_;
};

struct KernelResult {
    luz::Image film;
    Stats stats;
};

KernelResult render_kernels(const luz::Scene& scene, const Settings& settings, Watcher& watch) {
    RenderSettings rs;
    rs.kernel.render_only = true;
    rs.cache.enabled = settings.use_cache;
    rs.alpha = settings.alpha;
    rs.cancel = watch.cancel();
    rs.on_tile_done = [&](std::size_t done, std::size_t total) { watch(done, total); };
    DeviceSet set(choose_devices(settings.device), scene, rs);
    const KernelRenderer& renderer = set.device(0);
    KernelRenderStats ks;
    KernelResult r{set.render(&ks), {}};
    Stats& s = r.stats;
    s.eye = ks.rays.eye, s.eye_hit = ks.rays.eye_hit, s.shadow = ks.rays.shadow;
    s.reflected = ks.rays.reflected, s.refracted = ks.rays.refracted;
    s.bad_samples = ks.bad_samples;
    s.bvh_seconds = renderer.device_scene().bvh.build_seconds;
    s.render_seconds = ks.render_seconds;
    s.engine = "kernels";
    s.kernel = program_kind_name(renderer.program().kind);
    s.cache_hit = true;
    for (const KernelRenderer* d : set.devices()) {
        s.build_seconds += d->build_seconds();
        s.upload_seconds += d->upload_seconds();
        s.device += (s.device.empty() ? "" : ", ") + d->context().device_info().name;
        s.cache_hit = s.cache_hit && d->program().build.from_cache;
    }
    if (set.size() > 1)
        for (const DeviceTally& t : ks.devices) s.devices.push_back(DeviceShare{t.index, t.name, t.tiles, t.rays.total(), t.seconds, t.failed});
    s.cancelled = ks.cancelled;
    return r;
}

}  // namespace

Image render(const Scene& scene, const Settings& settings, Stats* stats) {
    Watcher watch(settings);
    Image image = guarded([&] {
        KernelResult r = render_kernels(prepared(scene, settings), settings, watch);
        if (stats) *stats = r.stats;
        return rgba(r.film);
    });
    watch.rethrow();
    return image;
}

Image render_reference(const Scene& scene, const Settings& settings, Stats* stats, int threads) {
    Watcher watch(settings);
    Image image = guarded([&] {
        const luz::Scene s = prepared(scene, settings);
        if (threads < 0) throw UserError("render_reference: threads must be >= 0 (0: one per core)");
        auto t = std::chrono::steady_clock::now();
        ref::Options options;
        options.alpha = settings.alpha;
        const ref::Renderer<double> renderer(s, options);
        const double bvh = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        // Rows finish on several threads at once: one at a time into the caller's callback.
        std::mutex mutex;
        std::size_t rows_done = 0;
        const std::size_t rows = static_cast<std::size_t>(s.camera.height) + (s.camera.sampling == PixelSampling::SpdCorners ? 1 : 0);
        ref::RayCounts counts;
        bool cancelled = false;
        t = std::chrono::steady_clock::now();
        luz::Image film = renderer.render(&counts, threads, watch.cancel(), &cancelled, [&](int) {
            std::lock_guard<std::mutex> lock(mutex);
            watch(++rows_done, rows);
        });
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        if (stats) {
            *stats = Stats{};
            stats->eye = counts.eye, stats->eye_hit = counts.eye_hit, stats->shadow = counts.shadow;
            stats->reflected = counts.reflected, stats->refracted = counts.refracted;
            stats->bad_samples = counts.invalid;
            stats->bvh_seconds = bvh;
            stats->render_seconds = seconds;
            stats->engine = "reference";
            stats->device = "reference (double)";
            stats->cancelled = cancelled;
        }
        return rgba(film);
    });
    watch.rethrow();
    return image;
}

VerifyResult verify(const Scene& scene, const Settings& settings, const VerifyOptions& options, Stats* stats) {
    Watcher watch(settings);
    VerifyResult result = guarded([&] {
        if (options.pixels < 1) throw UserError("verify: pixels must be >= 1");
        if (!(options.min_psnr >= 0.0)) throw UserError("verify: min_psnr must be >= 0 (0: the default threshold)");
        const luz::Scene s = prepared(scene, settings);
        KernelResult r = render_kernels(s, settings, watch);
        if (stats) *stats = r.stats;
        if (watch.failed()) return VerifyResult{};  // rethrown below
        if (r.stats.cancelled) throw UserError("verify: the render was cancelled, there is nothing to judge");
        const Judgement j = judge_kernel_image(s, r.film, r.stats.bad_samples, options.pixels, options.seed, options.min_psnr);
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
    watch.rethrow();
    return result;
}

}  // namespace luz::api
