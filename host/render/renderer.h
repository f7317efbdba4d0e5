// The OpenCL engine: a scene prepared for one device (BVH, upload, specialised program) and
// rendered in tiles that keep the device busy, with a progress bar, Ctrl-C between tiles, and
// the kernels' ray counters summed per tile.
//   luz::KernelRenderer r(ctx, scene, settings);
//   luz::KernelRenderStats stats;
//   luz::Image image = r.render(&stats);
// Several devices render one image together through render/device_set.h.
#pragma once

#include "cl/context.h"
#include "image/image.h"
#include "render/device_program.h"
#include "render/device_scene.h"
#include "render/scene_buffers.h"
#include "scene/features.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace luz {

struct RayCounts {
    std::uint64_t eye = 0, eye_hit = 0, shadow = 0, reflected = 0, refracted = 0;
    std::uint64_t total() const { return eye + shadow + reflected + refracted; }
};

// Pixels [x0, x1) × [y0, y1) of the camera's frame.
struct PixelRegion {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    std::size_t pixels() const { return static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0); }
};

struct RenderSettings {
    KernelConfig kernel;
    CacheOptions cache;
    bool progress = false;                      // a progress bar on stderr (if a terminal)
    const std::atomic<bool>* cancel = nullptr;  // set (by SIGINT) to stop after the tiles in flight
    int tile = 0;                               // tile edge in samples; 0 picks one for the device
    bool alpha = false;                         // the image gets the film's coverage as its alpha (Image::alpha)
    // Only the tiles covering this region are rendered (luz render --crop), the camera still the
    // full frame's, and the image is the region's: its pixels are those of the full render, bit
    // for bit. Must lie inside the frame (the CLI checks).
    std::optional<PixelRegion> region;
    ColdStart cold_start;  // a feature set's first render (device_program.h)
    // Called on the rendering thread after each finished tile with (tiles done, tiles in all):
    // what a caller watches the render by (the tests stop one part-way through `cancel`).
    // With several devices it is called from each device's thread in turn, never two at once.
    std::function<void(std::size_t done, std::size_t total)> on_tile_done;
    // Called on a device's rendering thread before it launches a tile: what the tests fail a
    // device mid-render by (a ClError thrown here is that device's OpenCL failure).
    std::function<void(const Context& device, std::size_t tile)> before_tile;
};

// One device's share of a render (several devices, or MPI ranks: --stats "devices").
struct DeviceTally {
    unsigned index = 0;  // the device's index on its machine (list_devices)
    std::string name;
    int rank = 0;  // the MPI rank it ran in (0 without MPI)
    std::string host;
    std::size_t tiles = 0;
    RayCounts rays;
    double seconds = 0.0;  // from the render's start to this device's last tile
    double mpi_seconds =
        0.0;              // an MPI worker's device: of those, the time in MPI calls (its tiles' requests and results)
    bool failed = false;  // an OpenCL error mid-render: its unfinished tiles went to the others
    std::string failure;  // what the error said
};

struct KernelRenderStats {
    RayCounts rays;
    std::uint64_t bad_samples = 0;  // NaN/Inf colours written as black
    double render_seconds = 0.0;    // enqueue of the first tile to the film read back
    std::size_t tiles_done = 0, tiles_total = 0;
    std::size_t pixels = 0;  // of the frame, those rendered: the region's (settings.region) or all
    bool cancelled = false;
    std::vector<DeviceTally> devices;   // one entry per device, in the order given
    std::vector<std::string> warnings;  // a device that failed mid-render, by name
};

// What every device's copy of a scene is made from, prepared once: the feature analysis and the
// device layout with its BVH (host memory; each device uploads its own copy). Of the scene
// itself only the camera is kept: the layout is all the devices need, and a copy of the
// scene's arrays would double the host memory of a large scene.
struct PreparedScene {
    Camera camera;
    SceneFeatures features;
    DeviceScene device_scene;  // DeviceSet releases its arrays once every device has uploaded them
    double seconds = 0.0;      // analysis + layout + BVH
};
std::shared_ptr<PreparedScene> prepare_scene(const Scene& scene);

class KernelRenderer {
public:
    KernelRenderer(const Context& ctx, const Scene& scene, const RenderSettings& settings);
    // The same from a scene prepared once for several devices.
    KernelRenderer(const Context& ctx, std::shared_ptr<const PreparedScene> prepared, const RenderSettings& settings);

    Image render(KernelRenderStats* stats = nullptr);

    const Context& context() const { return ctx_; }
    const Camera& camera() const { return prepared_->camera; }
    const RenderSettings& settings() const { return settings_; }
    const SceneFeatures& features() const { return prepared_->features; }
    const DeviceScene& device_scene() const { return prepared_->device_scene; }
    const SceneBuffers& buffers() const { return buffers_; }
    const DeviceProgram& program() const { return program_; }
    cl_kernel kernel(KernelId id) const { return program_.get(id); }

    double prepare_seconds() const { return prepared_->seconds; }  // device layout + BVH
    double upload_seconds() const { return upload_seconds_; }
    double build_seconds() const { return build_seconds_; }  // program build (or cache) + warm-up

    // The tile edge this device renders best with (64 on CPUs, 512 on GPUs) unless
    // settings.tile names one.
    int tile_edge() const;

private:
    const Context& ctx_;
    std::shared_ptr<const PreparedScene> prepared_;
    RenderSettings settings_;
    SceneBuffers buffers_;
    DeviceProgram program_;
    double upload_seconds_ = 0.0, build_seconds_ = 0.0;

    void warm_up();
};

}  // namespace luz
