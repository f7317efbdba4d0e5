// Luz on PoCL, per stage and whole: closest hit, any hit, local shading, closest + shading
// (primary + shadow), and the per-pixel Whitted kernel (specialised and general). Each stage's
// output is validated against the double reference once, before the first timed iteration;
// each timed iteration is one launch (or render) and a wait for it; a warm-up launch comes
// first (PoCL compiles a kernel for its work-group size at the first launch).
#include "bench_common.h"

namespace luz::bench {

namespace {

using benchmark::State;

void closest(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!require(state, f->check_closest())) return;
        LuzStages& st = f->stages();
        st.closest();  // warm-up
        for (auto _ : state) st.closest();
        set_rays(state, st.eye_count());
    });
}

void any(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!require(state, f->check_any())) return;
        LuzStages& st = f->stages();
        st.any();
        for (auto _ : state) st.any();
        set_rays(state, st.shadow_count());
    });
}

void shade(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!require(state, f->check_shade())) return;
        LuzStages& st = f->stages();
        st.closest();  // the hits the stage shades
        st.shade();
        for (auto _ : state) st.shade();
        // The stage's rays are the shadow rays it casts; its hits shaded per second beside them.
        set_rays(state, f->luz_stage_counts().shadow);
        state.counters["Hits/s"] = benchmark::Counter(static_cast<double>(f->luz_stage_counts().eye_hit),
                                                      benchmark::Counter::kIsIterationInvariantRate);
    });
}

void primary_shadow(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!require(state, f->check_closest()) || !require(state, f->check_shade())) return;
        LuzStages& st = f->stages();
        st.closest();
        st.shade();
        for (auto _ : state) {
            st.closest();
            st.shade();
        }
        const RayCounts& c = f->luz_stage_counts();
        set_rays(state, c.eye + c.shadow);
    });
}

void whitted(State& state, const std::string& name, bool specialise) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!require(state, f->check_whitted(specialise))) return;
        KernelRenderer& r = f->luz(specialise);
        KernelRenderStats stats;
        r.render(&stats);  // warm-up
        for (auto _ : state) benchmark::DoNotOptimize(r.render(&stats));
        set_rays(state, stats.rays.total());
        state.counters["device_bytes"] = static_cast<double>(r.device_scene().device_bytes());
    });
}

}  // namespace

void register_luz_benchmarks(const std::string& scene) {
    auto reg = [&](const std::string& stage, auto fn) {
        benchmark::RegisterBenchmark(("Luz/" + stage + "/" + scene).c_str(), fn)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
    };
    reg("closest", [scene](State& s) { closest(s, scene); });
    reg("any", [scene](State& s) { any(s, scene); });
    reg("shade", [scene](State& s) { shade(s, scene); });
    reg("primary+shadow", [scene](State& s) { primary_shadow(s, scene); });
    reg("whitted", [scene](State& s) { whitted(s, scene, true); });
    reg("whitted-general", [scene](State& s) { whitted(s, scene, false); });
}

}  // namespace luz::bench
