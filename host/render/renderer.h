// The OpenCL engine: a scene prepared for one device (BVH, upload, specialised program) and
// rendered in tiles that keep the device busy, with a progress bar, Ctrl-C between tiles, and
// the kernels' ray counters summed per tile.
//   luz::KernelRenderer r(ctx, scene, settings);
//   luz::KernelRenderStats stats;
//   luz::Image image = r.render(&stats);
#pragma once

#include "cl/context.h"
#include "image/image.h"
#include "render/device_program.h"
#include "render/scene_buffers.h"
#include "scene/features.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace luz {

struct RayCounts {
    std::uint64_t eye = 0, eye_hit = 0, shadow = 0, reflected = 0, refracted = 0;
    std::uint64_t total() const { return eye + shadow + reflected + refracted; }
};

struct RenderSettings {
    KernelConfig kernel;
    CacheOptions cache;
    bool progress = false;                       // a progress bar on stderr (if a terminal)
    const std::atomic<bool>* cancel = nullptr;   // set (by SIGINT) to stop after the tiles in flight
    int tile = 0;                                // tile edge in samples; 0 picks one for the device
    ColdStart cold_start;                        // a feature set's first render (device_program.h)
    // Called on the rendering thread after each finished tile with (tiles done, tiles in all):
    // what a caller watches the render by (the tests stop one part-way through `cancel`).
    std::function<void(std::size_t done, std::size_t total)> on_tile_done;
};

struct KernelRenderStats {
    RayCounts rays;
    std::uint64_t bad_samples = 0;  // NaN/Inf colours written as black
    double render_seconds = 0.0;    // enqueue of the first tile to the film read back
    std::size_t tiles_done = 0, tiles_total = 0;
    bool cancelled = false;
};

class KernelRenderer {
public:
    KernelRenderer(const Context& ctx, const Scene& scene, const RenderSettings& settings);

    Image render(KernelRenderStats* stats = nullptr);

    const Context& context() const { return ctx_; }
    const SceneFeatures& features() const { return features_; }
    const DeviceScene& device_scene() const { return device_scene_; }
    const SceneBuffers& buffers() const { return buffers_; }
    const DeviceProgram& program() const { return program_; }
    cl_kernel kernel(KernelId id) const { return program_.get(id); }

    double prepare_seconds() const { return prepare_seconds_; }  // device layout + BVH
    double upload_seconds() const { return upload_seconds_; }
    double build_seconds() const { return build_seconds_; }      // program build (or cache) + warm-up

private:
    const Context& ctx_;
    Scene scene_;
    RenderSettings settings_;
    SceneFeatures features_;
    DeviceScene device_scene_;
    SceneBuffers buffers_;
    DeviceProgram program_;
    double prepare_seconds_ = 0.0, upload_seconds_ = 0.0, build_seconds_ = 0.0;

    int tile_edge() const;
    void warm_up();
};

}  // namespace luz
