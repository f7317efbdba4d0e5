#include "bench_fixture.h"

#include "cl/device.h"
#include "support/bench_scenes.h"
#include "support/eye_samples.h"
#include "util/error.h"

#include <cstdio>
#include <functional>

namespace luz::bench {

BenchOptions& bench_options() {
    static BenchOptions options;
    return options;
}

// The context and the fixtures are deliberately never destroyed: releasing OpenCL objects from
// static destructors at exit races PoCL's own teardown (a crash in clReleaseKernel).
const Context& bench_context() {
    static const Context* ctx = new Context(choose_device("cpu"));
    return *ctx;
}

RenderSettings bench_settings(bool specialise) {
    RenderSettings s;
    s.progress = false;
    s.cache.enabled = true;
    s.cache.dir = bench_options().cache_dir;
    s.kernel.specialise = specialise;
    return s;
}

bool& validation_failed() {
    static bool failed = false;
    return failed;
}

bool require(benchmark::State& state, const Check& check) {
    if (check.ok) return true;
    validation_failed() = true;
    state.SkipWithError(("validation failed: " + check.what).c_str());
    return false;
}

SceneFixture* SceneFixture::get(const std::string& name, std::string* why_missing) {
    static auto& fixtures = *new std::map<std::string, std::unique_ptr<SceneFixture>>;  // never destroyed (above)
    static std::map<std::string, std::string> missing;
    if (auto it = fixtures.find(name); it != fixtures.end()) return it->second.get();
    if (auto it = missing.find(name); it != missing.end()) {
        if (why_missing) *why_missing = it->second;
        return nullptr;
    }
    const BenchSceneInfo* info = find_bench_scene(name);
    if (!info) throw InternalError("no bench scene named " + name);
    std::string why;
    std::optional<Scene> scene = load_bench_scene(*info, bench_options().resolution, &why);
    if (!scene) {
        std::fprintf(stderr, "[luz_bench] %s: skipped: %s\n", name.c_str(), why.c_str());
        missing[name] = why;
        if (why_missing) *why_missing = why;
        return nullptr;
    }
    auto* f = new SceneFixture(name, std::move(*scene));
    fixtures[name].reset(f);
    return f;
}

SceneFixture::SceneFixture(std::string name, Scene scene) : name_(std::move(name)), scene_(std::move(scene)) {
    points_ = eye_points(scene_.camera);
}

const Check& SceneFixture::once(const std::string& key, const std::function<Check()>& make) {
    if (auto it = checks_.find(key); it != checks_.end()) return it->second;
    Check c;
    try {
        c = make();
    } catch (const std::exception& e) {
        c = Check{false, e.what()};
    }
    std::fprintf(stderr, "[luz_bench] check %s/%s: %s: %s\n", name_.c_str(), key.c_str(), c.ok ? "ok" : "FAILED",
                 c.what.c_str());
    return checks_.emplace(key, c).first->second;
}

KernelRenderer& SceneFixture::luz(bool specialise) {
    std::unique_ptr<KernelRenderer>& r = specialise ? luz_ : luz_general_;
    if (!r) {
        RenderSettings settings = bench_settings(specialise);
        // The general kernel only renders (the Whitted benchmark): without the stage kernels its
        // program is the one `luz render --general` builds, and PoCL makes no work-group function
        // for stages that never run (most of a cold bench.smoke's compile time).
        settings.kernel.render_only = !specialise;
        r = std::make_unique<KernelRenderer>(bench_context(), scene_, settings);
    }
    return *r;
}

LuzStages& SceneFixture::stages() {
    if (!stages_) {
        stages_ = std::make_unique<LuzStages>(luz());
        stages_->generate(points_);
        stages_->closest();
        stages_->shade();
    }
    return *stages_;
}

const std::vector<LuzRay>& SceneFixture::eye_rays() {
    if (!eye_rays_) eye_rays_ = stages().eye_rays();
    return *eye_rays_;
}

const ref::Renderer<double>& SceneFixture::reference() {
    if (!ref_) ref_ = std::make_unique<ref::Renderer<double>>(scene_);
    return *ref_;
}

const std::vector<std::optional<ref::Hit<double>>>& SceneFixture::reference_hits() {
    if (!ref_hits_) ref_hits_ = luz::bench::reference_hits(reference(), eye_rays(), points_);
    return *ref_hits_;
}

const std::vector<SceneHit>& SceneFixture::reference_scene_hits() {
    if (!ref_scene_hits_) {
        std::vector<SceneHit> s;
        for (const auto& h : reference_hits()) s.push_back(from_reference(h));
        ref_scene_hits_ = std::move(s);
    }
    return *ref_scene_hits_;
}

const ShadowRaySet& SceneFixture::shadow_set() {
    if (!shadows_) {
        shadows_ = shadow_rays(reference(), eye_rays(), reference_hits(), points_);
        stages().set_shadow_rays(shadows_->rays, shadows_->pixels);
    }
    return *shadows_;
}

const std::vector<int>& SceneFixture::reference_occlusion() {
    if (!ref_occlusion_) {
        const ShadowRaySet& s = shadow_set();
        std::vector<int> o(s.rays.size());
        for (std::size_t i = 0; i < s.rays.size(); ++i)
            o[i] = reference().occluded(to_reference_ray(s.rays[i]), s.pixels[i].x, s.pixels[i].y) ? 1 : 0;
        ref_occlusion_ = std::move(o);
    }
    return *ref_occlusion_;
}

const Image& SceneFixture::reference_image() {
    if (!ref_image_) {
        ref::RayCounts c;
        ref_image_ = reference().render(&c, 0);
        ref_counts_ = to_counts(c);
    }
    return *ref_image_;
}

const RayCounts& SceneFixture::reference_counts() {
    reference_image();
    return *ref_counts_;
}

const Check& SceneFixture::check_closest() {
    return once("closest", [&] {
        stages();
        std::vector<SceneHit> got;
        for (const LuzHit& h : stages().hits()) got.push_back(from_luz(h, luz().device_scene()));
        return check_hits(got, reference_scene_hits());
    });
}

const Check& SceneFixture::check_any() {
    return once("any", [&] {
        const std::vector<int>& expected = reference_occlusion();
        stages().any();
        return check_occlusion(stages().occluded(), expected);
    });
}

const Check& SceneFixture::check_shade() {
    return once("shade", [&] {
        const RayCounts& luz_counts = luz_stage_counts();
        const std::vector<LuzHit> hits = stages().hits();
        const std::vector<float4> got = stages().colours();
        std::vector<float4> expected(got.size(), make_float4(0, 0, 0, 0));
        std::vector<char> comparable(got.size(), 0);
        ref::RayCounts ref_counts;
        const std::vector<SceneHit>& ref_hits = reference_scene_hits();
        for (std::size_t i = 0; i < got.size(); ++i) {
            const auto& h = reference_hits()[i];
            if (!h) continue;
            const Color c = reference().shade_local(to_reference_ray(eye_rays()[i]), *h, static_cast<int>(points_[i].z),
                                                    static_cast<int>(points_[i].w), &ref_counts);
            const SceneHit mine = from_luz(hits[i], luz().device_scene());
            comparable[i] = mine.kind == ref_hits[i].kind && mine.index == ref_hits[i].index;
            expected[i] = make_float4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 0.0f);
        }
        Check colours = check_colours(got, expected, comparable);
        RayCounts expected_counts = luz_counts;
        expected_counts.shadow = ref_counts.shadow;
        const Check counts = check_counts(luz_counts, expected_counts, "shadow rays vs reference");
        return Check{colours.ok && counts.ok, colours.what + "; " + counts.what};
    });
}

const Check& SceneFixture::check_whitted(bool specialise) {
    return once(specialise ? "whitted" : "whitted-general", [&] {
        KernelRenderStats stats;
        const Image image = luz(specialise).render(&stats);
        if (specialise) {
            luz_image_ = image;
            luz_counts_ = stats.rays;
        }
        // 40 dB: the sanity gate (the cross-check suite holds the 60/50 dB targets); a wrong
        // traversal, shading or ray tree is far below it.
        const Check img = check_image(image, reference_image(), 40.0, "image vs reference");
        const Check counts = check_counts(stats.rays, reference_counts(), "rays vs reference");
        const bool clean = stats.bad_samples == 0;
        return Check{img.ok && counts.ok && clean,
                     img.what + "; " + counts.what +
                         (clean ? "" : "; non-finite samples: " + std::to_string(stats.bad_samples))};
    });
}

const RayCounts& SceneFixture::luz_stage_counts() {
    if (!luz_stage_counts_) {
        RayCounts c;
        stages().shade(&c);
        c.eye = stages().eye_count();
        for (const LuzHit& h : stages().hits()) c.eye_hit += h.prim != LUZ_NO_HIT;
        luz_stage_counts_ = c;
    }
    return *luz_stage_counts_;
}

const RayCounts& SceneFixture::luz_whitted_counts() {
    if (!luz_counts_) check_whitted(true);
    if (!luz_counts_) throw InternalError("the Luz render of " + name_ + " failed");
    return *luz_counts_;
}

const Image& SceneFixture::luz_whitted_image() {
    luz_whitted_counts();
    return *luz_image_;
}

const Image& SceneFixture::luz_local_image() {
    if (!luz_local_) luz_local_ = resolve_samples(scene_.camera, stages().colours());
    return *luz_local_;
}

#ifdef LUZ_HAVE_EMBREE
const Check& SceneFixture::embree_construction() {
    if (!embree_check_) {
        try {
            embree_ = std::make_unique<EmbreeTracer>(scene_);
            embree_check_ = Check{true, "built"};
        } catch (const std::exception& e) {
            embree_check_ = Check{false, std::string("the Embree tracer cannot take this scene: ") + e.what()};
            std::fprintf(stderr, "[luz_bench] %s: %s\n", name_.c_str(), embree_check_->what.c_str());
        }
    }
    return *embree_check_;
}

EmbreeTracer& SceneFixture::embree() {
    if (!embree_construction().ok) throw InternalError(embree_check_->what);
    return *embree_;
}

EmbreeTracer& SceneFixture::embree_robust() {
    if (!embree_construction().ok) throw InternalError(embree_check_->what);
    if (!embree_robust_) embree_robust_ = std::make_unique<EmbreeTracer>(scene_, true);
    return *embree_robust_;
}
#endif

}  // namespace luz::bench
