// Several OpenCL devices rendering one image: each with its own context and queue, its own
// program (through the binary cache, keyed per device) and its own copy of the scene, prepared
// from one BVH; the tiles handed out one at a time from one pool (a faster device takes more);
// the film assembled on the host and finished (SPD corners resolved, read out) on one device.
//   luz::DeviceSet set(luz::choose_devices("all"), scene, settings);
//   luz::KernelRenderStats stats;          // totals, and stats.devices: each device's share
//   luz::Image image = set.render(&stats);
// The image and the ray counts are those of one device of the kind, bit for bit (the tests).
#pragma once

#include "render/renderer.h"
#include "render/tile_loop.h"
#include "render/tile_pool.h"

#include <memory>
#include <vector>

namespace luz {

class DeviceSet {
public:
    DeviceSet(const std::vector<DeviceInfo>& devices, const Scene& scene, const RenderSettings& settings);

    Image render(KernelRenderStats* stats = nullptr) const;

    std::size_t size() const { return renderers_.size(); }
    const KernelRenderer& device(std::size_t i) const { return *renderers_[i]; }
    std::vector<const KernelRenderer*> devices() const;
    const PreparedScene& prepared() const { return *prepared_; }
    const RenderSettings& settings() const { return settings_; }

private:
    std::shared_ptr<PreparedScene> prepared_;
    std::vector<std::unique_ptr<Context>> contexts_;
    std::vector<std::unique_ptr<KernelRenderer>> renderers_;
    RenderSettings settings_;
};

// The engine under DeviceSet and KernelRenderer::render: the image that the given devices,
// prepared for the same scene, render together (one device: its own film, nothing through the
// host). A device whose OpenCL calls fail mid-render is left out with a warning in
// stats->warnings, its unfinished tiles re-run on the others; when none is left, its error is
// thrown.
// helpers: others rendering tiles of the same image beside these devices (the MPI
// coordinator, which serves the other ranks): run on a thread of their own with the tile pool
// and the job (its host film, and `finished` for each tile they bring in), returning their
// devices' shares. Their exception ends the render.
using Helpers = std::function<std::vector<DeviceTally>(TilePool& pool, const TileLoopJob& job)>;
Image render_on_devices(const std::vector<const KernelRenderer*>& devices, const RenderSettings& settings,
                        KernelRenderStats* stats, const Helpers* helpers = nullptr);

// The tile edge of a render on these devices: settings.tile, else the smallest of their own
// (a CPU's 64 beside a GPU's 512: the CPU's share stays fine-grained).
int shared_tile_edge(const std::vector<const KernelRenderer*>& devices, const RenderSettings& settings);

// The film of samples (samples_wide × samples_high float4) made into the camera's image on this
// device: SPD corners averaged four per pixel by its resolve kernel, RGB read out (and, with
// settings.alpha, the coverage); with settings.region, that region's pixels alone, into `image`
// (zero, of the region's size, with alpha when asked). A host film, when given, is first
// written into `film`.
Image finish_film(const KernelRenderer& device, const DeviceBuffer<float4>& film, const std::vector<float4>* host_film,
                  Image image);

}  // namespace luz
