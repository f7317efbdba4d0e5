// Helpers every benchmark file uses: the fixture or a skip, exceptions as failures, and the
// rate counters.
#pragma once

#include "bench_fixture.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <exception>
#include <string>

namespace luz::bench {

// The scene's fixture, or a skip naming the missing file.
inline SceneFixture* fixture_or_skip(benchmark::State& state, const std::string& scene) {
    std::string why;
    SceneFixture* f = SceneFixture::get(scene, &why);
    if (!f) state.SkipWithError(("skipped: " + why).c_str());
    return f;
}

// Runs a benchmark body; an exception fails the benchmark (and the run's exit status).
template <class Body>
void guarded(benchmark::State& state, Body&& body) {
    try {
        body();
    } catch (const std::exception& e) {
        validation_failed() = true;
        state.SkipWithError((std::string("error: ") + e.what()).c_str());
    }
}

// `Rays/s`: rays per iteration, as a rate over the wall-clock time.
inline void set_rays(benchmark::State& state, std::uint64_t rays_per_iteration) {
    state.counters["Rays/s"] =
        benchmark::Counter(static_cast<double>(rays_per_iteration), benchmark::Counter::kIsIterationInvariantRate);
}

std::size_t primitive_count(const Scene& scene);

void register_luz_benchmarks(const std::string& scene);
void register_embree_benchmarks(const std::string& scene);
void register_host_benchmarks(const std::string& scene);

}  // namespace luz::bench
