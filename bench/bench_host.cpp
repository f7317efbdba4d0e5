// The host side and the baselines: BVH build (Luz's, and Embree's HIGH-quality build), upload,
// program build cold and cached, the memory of each device layout, and the reference renderer's
// throughput on one thread and on all.
#include "bench_common.h"

#include "render/device_program.h"
#include "render/device_scene.h"
#include "render/scene_buffers.h"
#include "scene/features.h"

#include <cstdlib>
#include <cstring>
#include <thread>

namespace luz::bench {

std::size_t primitive_count(const Scene& scene) {
    return scene.spheres.size() + scene.triangle_count() + scene.cones.size() + scene.planes.size();
}

namespace {

using benchmark::State;

void bvh_build(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        const std::size_t prims = primitive_count(f->scene());
        double bvh_seconds = 0.0;
        DeviceScene d;
        for (auto _ : state) {
            d = make_device_scene(f->scene());
            bvh_seconds += d.bvh.build_seconds;
        }
        // Prims/s: the whole device layout (BVH, primitive arrays in leaf order, materials);
        // BvhPrims/s: the binned-SAH build alone, as the builder times it.
        state.counters["Prims/s"] =
            benchmark::Counter(static_cast<double>(prims), benchmark::Counter::kIsIterationInvariantRate);
        state.counters["BvhPrims/s"] =
            static_cast<double>(prims) * static_cast<double>(state.iterations()) / bvh_seconds;
        state.counters["sah"] = d.bvh.sah_cost;
        state.counters["nodes"] = static_cast<double>(d.bvh.nodes);
    });
}

void upload(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        const DeviceScene& d = f->luz().device_scene();
        for (auto _ : state) {
            SceneBuffers b = upload_scene(bench_context(), d);
            bench_context().finish();
            benchmark::DoNotOptimize(b.nodes.get());
        }
        state.counters["Bytes/s"] =
            benchmark::Counter(static_cast<double>(d.device_bytes()), benchmark::Counter::kIsIterationInvariantRate);
    });
}

// Cold: Luz's cache off, and PoCL's own cache off (POCL_KERNEL_CACHE=0 must be in the
// environment before the first OpenCL call: scripts/bench.sh runs this benchmark in its own
// process). Cached: from the benchmarks' cache folder, filled by a build before the loop.
void program_build(State& state, const std::string& name, bool cached) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    if (!cached) {
        const char* pocl = std::getenv("POCL_KERNEL_CACHE");
        if (!pocl || std::strcmp(pocl, "0") != 0) {
            state.SkipWithError(
                "skipped: a cold build needs POCL_KERNEL_CACHE=0 in the environment (scripts/bench.sh sets it)");
            return;
        }
    }
    guarded(state, [&] {
        const SceneFeatures features = analyse_features(f->scene());
        const DeviceScene& d = f->luz().device_scene();
        CacheOptions cache;
        cache.enabled = cached;
        cache.dir = bench_options().cache_dir;
        const KernelConfig config;
        if (cached)
            build_device_program(bench_context(), features, features.ray_stack_depth, d.bvh_stack, config, cache);
        bool all_cached = true;
        for (auto _ : state) {
            DeviceProgram p =
                build_device_program(bench_context(), features, features.ray_stack_depth, d.bvh_stack, config, cache);
            all_cached = all_cached && p.build.from_cache;
        }
        if (cached && !all_cached) {
            validation_failed() = true;
            state.SkipWithError("the cached build did not come from the cache");
        }
    });
}

void embree_build(State& state, const std::string& name) {
#ifdef LUZ_HAVE_EMBREE
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        if (!require(state, f->embree_construction())) return;
        double commit = 0.0;
        std::size_t prims = 0;
        for (auto _ : state) {
            EmbreeTracer e(f->scene());
            commit += e.build_seconds();
            prims = e.primitives();
        }
        // Prims/s over rtcCommitScene alone (HIGH quality, all threads through TBB).
        state.counters["Prims/s"] = static_cast<double>(prims) * static_cast<double>(state.iterations()) / commit;
    });
#else
    state.SkipWithError("skipped: built without Embree");
    (void)name;
#endif
}

// One iteration: the memory of both device layouts, as counters.
void memory(State& state, const std::string& name) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        const DeviceScene& d = f->luz().device_scene();
        const double prims = static_cast<double>(primitive_count(f->scene()));
        for (auto _ : state) benchmark::DoNotOptimize(d.device_bytes());
        state.counters["luz_bytes"] = static_cast<double>(d.device_bytes());
        state.counters["luz_B/prim"] = static_cast<double>(d.device_bytes()) / prims;
        state.counters["bvh_nodes"] = static_cast<double>(d.bvh.nodes);
        state.counters["node_B/prim"] = static_cast<double>(d.nodes.size() * sizeof(LuzBvhNode)) / prims;
#ifdef LUZ_HAVE_EMBREE
        if (f->embree_construction().ok) {
            state.counters["embree_bytes"] = static_cast<double>(f->embree().memory_bytes());
            state.counters["embree_B/prim"] = static_cast<double>(f->embree().memory_bytes()) / prims;
        }
#endif
    });
}

void reference(State& state, const std::string& name, int threads) {
    SceneFixture* f = fixture_or_skip(state, name);
    if (!f) return;
    guarded(state, [&] {
        const ref::Renderer<double>& r = f->reference();
        ref::RayCounts counts;
        for (auto _ : state) {
            counts = ref::RayCounts{};
            benchmark::DoNotOptimize(r.render(&counts, threads));
        }
        set_rays(state, counts.total());
    });
}

}  // namespace

void register_host_benchmarks(const std::string& scene) {
    auto reg = [&](const std::string& what, auto fn) {
        return benchmark::RegisterBenchmark((what + "/" + scene).c_str(), fn)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
    };
    reg("Host/bvh-build", [scene](State& s) { bvh_build(s, scene); });
    reg("Host/embree-build", [scene](State& s) { embree_build(s, scene); });
    reg("Host/upload", [scene](State& s) { upload(s, scene); });
    reg("Host/program-cold", [scene](State& s) { program_build(s, scene, false); })->Iterations(2);
    reg("Host/program-cached", [scene](State& s) { program_build(s, scene, true); });
    reg("Host/memory", [scene](State& s) { memory(s, scene); })->Iterations(1);
    reg("Reference/whitted-1thread", [scene](State& s) { reference(s, scene, 1); });
    const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    reg("Reference/whitted-" + std::to_string(all) + "threads", [scene, all](State& s) { reference(s, scene, all); });
}

}  // namespace luz::bench
