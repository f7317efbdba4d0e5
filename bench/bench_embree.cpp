// Embree 3 side by side with Luz, on the same rays: the eye rays and the shadow rays of the
// stage benchmarks exactly (Luz's own records), and the primary + shadow and Whitted modes
// traced by the Embree tracer from the same camera and ray-tree rules, whose ray counts must
// agree with Luz's (that is what makes the ratio a comparison). Single rays (Embree1/...) and
// packets of 4, 8 and 16 (Embree4/..., Embree8/..., Embree16/...), all threads.
#include "bench_common.h"

#ifdef LUZ_HAVE_EMBREE
#include "embree/embree_tracer.h"
#endif

#include <cstdio>

namespace luz::bench {

#ifdef LUZ_HAVE_EMBREE

namespace {

using benchmark::State;

std::string api_name(int packet) { return "Embree" + std::to_string(packet); }

int threads() { return bench_options().threads; }

bool ready(State& state, SceneFixture* f) { return f && require(state, f->embree_construction()); }

void closest(State& state, const std::string& name, int packet) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!ready(state, f)) return;
        EmbreeTracer& e = f->embree();
        const std::vector<LuzRay>& rays = f->eye_rays();
        const Check& c = f->once(api_name(packet) + "/closest", [&] {
            e.closest(rays, packet, threads());
            return check_hits(e.last_hits(), f->reference_scene_hits());
        });
        if (!require(state, c)) return;
        e.closest(rays, packet, threads());
        for (auto _ : state) e.closest(rays, packet, threads());
        set_rays(state, rays.size());
    });
}

void any(State& state, const std::string& name, int packet) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!ready(state, f)) return;
        EmbreeTracer& e = f->embree();
        const std::vector<LuzRay>& rays = f->shadow_set().rays;
        const Check& c = f->once(api_name(packet) + "/any", [&] {
            e.occluded(rays, packet, threads());
            return check_occlusion(e.last_occluded(), f->reference_occlusion());
        });
        if (!require(state, c)) return;
        e.occluded(rays, packet, threads());
        for (auto _ : state) e.occluded(rays, packet, threads());
        set_rays(state, rays.size());
    });
}

// Primary + shadow and Whitted: Embree's counts must match Luz's (and its image Luz's image).
void render(State& state, const std::string& name, int packet, TraceMode mode, bool robust = false) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!ready(state, f)) return;
        EmbreeTracer& e = robust ? f->embree_robust() : f->embree();
        const bool whitted = mode == TraceMode::Whitted;
        const std::string key =
            api_name(packet) + (robust ? "-robust" : "") + (whitted ? "/whitted" : "/primary+shadow");
        const Check& c = f->once(key, [&] {
            RayCounts counts;
            const Image image = e.render(mode, packet, threads(), &counts);
            const RayCounts& luz = whitted ? f->luz_whitted_counts() : f->luz_stage_counts();
            const Image& luz_image = whitted ? f->luz_whitted_image() : f->luz_local_image();
            const Check n = check_counts(counts, luz, "Embree vs Luz rays");
            const Check i = check_image(image, luz_image, 40.0, "Embree vs Luz image");
            return Check{n.ok && i.ok, n.what + "; " + i.what};
        });
        if (!require(state, c)) return;
        RayCounts counts;
        e.render(mode, packet, threads(), &counts);
        for (auto _ : state) benchmark::DoNotOptimize(e.render(mode, packet, threads(), &counts));
        set_rays(state, whitted ? counts.total() : counts.eye + counts.shadow);
    });
}

}  // namespace

void register_embree_benchmarks(const std::string& scene) {
    for (int packet : {1, 4, 8, 16}) {
        auto reg = [&](const std::string& stage, auto fn) {
            benchmark::RegisterBenchmark((api_name(packet) + "/" + stage + "/" + scene).c_str(), fn)
                ->UseRealTime()
                ->Unit(benchmark::kMillisecond);
        };
        reg("closest", [scene, packet](State& s) { closest(s, scene, packet); });
        reg("any", [scene, packet](State& s) { any(s, scene, packet); });
        reg("primary+shadow", [scene, packet](State& s) { render(s, scene, packet, TraceMode::PrimaryShadow); });
        reg("whitted", [scene, packet](State& s) { render(s, scene, packet, TraceMode::Whitted); });
    }
    // The like-for-like robustness point: Embree watertight and conservative, as Luz's traversal is.
    benchmark::RegisterBenchmark(("Embree1-robust/whitted/" + scene).c_str(),
                                 [scene](State& s) { render(s, scene, 1, TraceMode::Whitted, true); })
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
}

#else

void register_embree_benchmarks(const std::string& scene) {
    static bool said = false;
    if (!said) std::fprintf(stderr, "[luz_bench] Embree 3 was not found at build time: no side-by-side benchmarks\n");
    said = true;
    (void)scene;
}

#endif

}  // namespace luz::bench
