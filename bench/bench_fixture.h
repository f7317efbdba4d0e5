// What the benchmarks of one scene share, built once on first use and kept for the whole run
// (Google Benchmark calls a benchmark function again for every repetition): the scene, its Luz
// renderers and stage buffers, the reference renderer and its answers, the Embree tracer, and
// the result of every validation, so that each is computed once and logged once.
#pragma once

#include "reference.h"
#include "render/renderer.h"
#include "support/checks.h"
#include "support/luz_stages.h"
#include "support/shadow_rays.h"

#ifdef LUZ_HAVE_EMBREE
#include "embree/embree_tracer.h"
#endif

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace luz::bench {

struct BenchOptions {
    int resolution = 0;               // > 0: override the image size (quick runs)
    std::vector<std::string> scenes;  // empty: all of bench_scenes()
    std::string cache_dir = LUZ_BENCH_CACHE_DIR;
    int threads = 0;  // Embree's threads (0: one per core); PoCL's are set through
                      // POCL_MAX_PTHREAD_COUNT by main() from the same option
};
BenchOptions& bench_options();

// The PoCL context every benchmark uses.
const Context& bench_context();

// Settings of every Luz renderer here: no progress bar, the benchmarks' own kernel cache.
RenderSettings bench_settings(bool specialise = true);

// Set when a validation failed: the binary then exits with status 1.
bool& validation_failed();

// Passes a check or makes the benchmark fail with its message (and records the failure).
bool require(benchmark::State& state, const Check& check);

class SceneFixture {
public:
    // The fixture of a bench scene, or null with the reason (its file is missing).
    static SceneFixture* get(const std::string& name, std::string* why_missing);

    const std::string& name() const { return name_; }
    const Scene& scene() const { return scene_; }

    KernelRenderer& luz(bool specialise = true);
    LuzStages& stages();  // eye rays generated, closest hits and local colours computed once
    const std::vector<float4>& points() const { return points_; }
    const std::vector<LuzRay>& eye_rays();
    const ref::Renderer<double>& reference();
    const std::vector<std::optional<ref::Hit<double>>>& reference_hits();
    const std::vector<SceneHit>& reference_scene_hits();
    const ShadowRaySet& shadow_set();  // uploaded to stages() on first use
    const std::vector<int>& reference_occlusion();
    const Image& reference_image();  // ref::Renderer<double>::render, all threads
    const RayCounts& reference_counts();

    // Validations, each computed once (and logged to stderr).
    const Check& check_closest();
    const Check& check_any();
    const Check& check_shade();
    const Check& check_whitted(bool specialise);

    // What Luz counted, for the Embree comparisons: the closest + shade stages (eye, eye_hit,
    // shadow) and the full render.
    const RayCounts& luz_stage_counts();
    const RayCounts& luz_whitted_counts();
    const Image& luz_whitted_image();
    const Image& luz_local_image();  // the shade stage's colours resolved to pixels

#ifdef LUZ_HAVE_EMBREE
    EmbreeTracer& embree();
    EmbreeTracer& embree_robust();       // RTC_SCENE_FLAG_ROBUST (watertight, as Luz is)
    const Check& embree_construction();  // ok, or why the tracer cannot take this scene
#endif

    // A named validation computed once (an exception is a failed check) and logged.
    const Check& once(const std::string& key, const std::function<Check()>& make);

private:
    explicit SceneFixture(std::string name, Scene scene);

    std::string name_;
    Scene scene_;
    std::vector<float4> points_;
    std::unique_ptr<KernelRenderer> luz_, luz_general_;
    std::unique_ptr<LuzStages> stages_;
    std::optional<std::vector<LuzRay>> eye_rays_;
    std::unique_ptr<ref::Renderer<double>> ref_;
    std::optional<std::vector<std::optional<ref::Hit<double>>>> ref_hits_;
    std::optional<std::vector<SceneHit>> ref_scene_hits_;
    std::optional<ShadowRaySet> shadows_;
    std::optional<std::vector<int>> ref_occlusion_;
    std::optional<Image> ref_image_, luz_image_, luz_local_;
    std::optional<RayCounts> ref_counts_, luz_stage_counts_, luz_counts_;
    std::map<std::string, Check> checks_;
#ifdef LUZ_HAVE_EMBREE
    std::unique_ptr<EmbreeTracer> embree_, embree_robust_;
    std::optional<Check> embree_check_;
#endif
};

}  // namespace luz::bench
