// A small Embree 3 tracer that traces the same rays of the same scenes as Luz, so that Luz's
// throughput can be stated as a ratio to the best CPU ray tracing on the same machine in the
// same run (docs/bench.md). Three modes, two APIs:
//   Primary        eye rays, closest hit
//   PrimaryShadow  eye rays, closest hit, local shading with its shadow rays (Luz's shade stage)
//   Whitted        the full tree: Luz's luz_render, with the same depth limit and cut-off
//   packet = 1     rtcIntersect1 / rtcOccluded1
//   packet = 4, 8, 16  rtcIntersect4/8/16, rtcOccluded4/8/16 (the ray tree breadth-first per tile)
// All threads (std::thread over tiles of samples). The scene is built once with
// RTC_BUILD_QUALITY_HIGH. Ray counts follow scene.h exactly as Luz counts them, which is what
// validates the comparison (the benchmarks assert that they agree).
//   luz::bench::EmbreeTracer e(scene);
//   luz::RayCounts counts;
//   luz::Image image = e.render(luz::bench::TraceMode::Whitted, 16, 0, &counts);
#pragma once

#include "image/image.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "support/checks.h"

#include <atomic>
#include <memory>
#include <vector>

namespace luz::bench {

enum class TraceMode { Primary, PrimaryShadow, Whitted };

namespace embree {
struct World;
struct THit;
}  // namespace embree

class EmbreeTracer {
public:
    // Throws UserError for what it does not implement (screen-door mask materials).
    // robust: RTC_SCENE_FLAG_ROBUST (watertight, conservative traversal; slower).
    // high_quality: RTC_BUILD_QUALITY_HIGH (Embree's SAH build with spatial splits), else MEDIUM.
    explicit EmbreeTracer(const Scene& scene, bool robust = false, bool high_quality = true);
    ~EmbreeTracer();
    EmbreeTracer(const EmbreeTracer&) = delete;
    EmbreeTracer& operator=(const EmbreeTracer&) = delete;

    double build_seconds() const { return build_seconds_; }     // rtcCommitScene
    std::size_t memory_bytes() const { return memory_bytes_; }  // Embree's allocations after the build
    std::size_t primitives() const;

    // The scene's camera samples traced in `mode`; threads = 0: one per core. The image is the
    // film (black for Primary); counts receive scene.h's counters.
    Image render(TraceMode mode, int packet, int threads, RayCounts* counts);

    // Given rays (Luz's records): closest hits, or occlusion. The answers stay in the tracer
    // (so that a timed call does no conversion): last_hits() in scene order, last_occluded()
    // 1 = blocked.
    void closest(const std::vector<LuzRay>& rays, int packet, int threads);
    void occluded(const std::vector<LuzRay>& rays, int packet, int threads);
    std::vector<SceneHit> last_hits() const;
    const std::vector<int>& last_occluded() const { return occluded_; }

private:
    std::unique_ptr<embree::World> world_;
    std::unique_ptr<std::atomic<long long>> memory_;
    std::vector<embree::THit> hits_;
    std::vector<int> occluded_;
    double build_seconds_ = 0.0;
    std::size_t memory_bytes_ = 0;
    Camera camera_;
};

}  // namespace luz::bench
