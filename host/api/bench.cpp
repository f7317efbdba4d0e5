// luz::api::bench (include/luz/bench.h): each chosen device alone, each standard scene prepared
// on it by a Renderer (the scene's own kernels, built or cached, as luz render builds them),
// rendered once to warm the device and then `repeat` times; its Mrays/s is its rays (the same
// every time: checked) over the fastest render (the render alone, as --stats counts it: not the
// load, the BVH or the kernel build). The last image is judged as verify() judges one; only a
// scene that passes counts towards the device's score.
#include "api/renderer_impl.h"

#include "api/verdict.h"

#include <algorithm>
#include <cmath>

namespace luz::api {

namespace {

bool same_rays(const Stats& a, const Stats& b) {
    return a.eye == b.eye && a.eye_hit == b.eye_hit && a.shadow == b.shadow && a.reflected == b.reflected &&
           a.refracted == b.refracted;
}

BenchSceneResult run_scene(const Device& device, const BenchScene& b, const BenchOptions& o) {
    BenchSceneResult r;
    r.scene = b;
    const Scene scene = bench_scene(b, o.size);
    Settings settings;
    settings.device = std::to_string(device.index);
    settings.use_cache = o.use_cache;
    const Renderer renderer(scene, settings);
    const Renderer::Impl& impl = renderer.impl();
    Stats first;
    luz::Image image = guarded([&] { return impl.film(&first); });  // the warm-up render
    r.stats = first;
    for (int i = 0; i < o.repeat; ++i) {
        Stats again;
        image = guarded([&] { return impl.film(&again); });
        if (!same_rays(again, first))
            throw Error("luz bench: " + b.name + " traced different rays on two renders on " + device.name, false);
        if (i == 0 || again.render_seconds < r.stats.render_seconds) r.stats = again;
    }
    r.seconds = r.stats.render_seconds;
    r.mrays_per_s = r.seconds > 0 ? static_cast<double>(r.stats.total()) / r.seconds / 1e6 : 0.0;
    VerifyOptions v;
    v.pixels = o.verify_pixels;
    v.worst = 0;
    r.verdict =
        guarded([&] { return judge_film(impl.drawn(), image, first.bad_samples, v, impl.preparation.build_options); });
    return r;
}

}  // namespace

std::vector<BenchDevice> bench(const BenchOptions& o) {
    if (o.size < 8 || o.size > 4096) throw Error("bench: size must be 8 to 4096, not " + std::to_string(o.size), true);
    if (o.repeat < 1 || o.repeat > 100)
        throw Error("bench: repeat must be 1 to 100, not " + std::to_string(o.repeat), true);
    if (o.verify_pixels < 1) throw Error("bench: verify_pixels must be >= 1", true);
    std::vector<BenchDevice> out;
    for (const Device& d : choose_devices(o.device)) {
        BenchDevice bd;
        bd.device = d;
        double log_sum = 0;
        for (const BenchScene& b : bench_scenes(o.size)) {
            if (o.on_scene) o.on_scene(b, d);
            BenchSceneResult s = run_scene(d, b, o);
            if (s.verdict.pass && s.mrays_per_s > 0) {
                ++bd.validated;
                log_sum += std::log(s.mrays_per_s);
            }
            bd.scenes.push_back(std::move(s));
        }
        bd.score = bd.validated ? std::exp(log_sum / static_cast<double>(bd.validated)) : 0.0;
        out.push_back(std::move(bd));
    }
    return out;
}

}  // namespace luz::api
