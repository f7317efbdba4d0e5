#include "render/renderer.h"

#include "cl/error.h"
#include "cl/launch.h"
#include "render/device_set.h"
#include "render/launch_args.h"
#include "render/launch_geometry.h"

#include <chrono>

namespace luz {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

std::shared_ptr<PreparedScene> prepare_scene(const Scene& scene) {
    auto p = std::make_shared<PreparedScene>();
    p->camera = scene.camera;
    const auto t = Clock::now();
    p->features = analyse_features(scene);
    p->device_scene = make_device_scene(scene);
    p->seconds = since(t);
    return p;
}

KernelRenderer::KernelRenderer(const Context& ctx, const Scene& scene, const RenderSettings& settings)
    : KernelRenderer(ctx, prepare_scene(scene), settings) {}

KernelRenderer::KernelRenderer(const Context& ctx, std::shared_ptr<const PreparedScene> prepared,
                               const RenderSettings& settings)
    : ctx_(ctx), prepared_(std::move(prepared)), settings_(settings) {
    auto t = Clock::now();
    buffers_ = upload_scene(ctx_, device_scene());
    upload_seconds_ = since(t);

    t = Clock::now();
    program_ = build_device_program(ctx_, features(), features().ray_stack_depth, device_scene().bvh_stack,
                                    settings_.kernel, settings_.cache, settings_.cold_start);
    warm_up();
    build_seconds_ = since(t);
}

int KernelRenderer::tile_edge() const {
    if (settings_.tile > 0) return settings_.tile;
    // CPUs: small tiles (many per core keep both busy, and Ctrl-C and the progress bar stay
    // responsive). GPUs need far more work-items per launch to fill the device.
    return ctx_.device_info().type == "cpu" ? 64 : 512;
}

// Some drivers finish compiling a kernel for its work-group size at the first launch (PoCL did
// until host/cl/driver_settings.cpp turned that off, and still does if the user turns it back on).
// An empty launch here moves that cost into the build, out of the render time.
void KernelRenderer::warm_up() {
    cl_kernel k = kernel(KernelId::Render);
    DeviceBuffer<float4> film = create_buffer<float4>(ctx_, "warm-up film", CL_MEM_WRITE_ONLY, 1);
    DeviceBuffer<cl_uint> counts = create_buffer<cl_uint>(ctx_, "warm-up counts", CL_MEM_WRITE_ONLY, LUZ_COUNTED_KINDS);
    // x_end = 0: every work-item returns
    set_render_args(k, buffers_,
                    RenderArgs{.x0 = 0,
                               .y0 = 0,
                               .x_end = 0,
                               .y_end = 0,
                               .film_width = 1,
                               .film = film,
                               .counts = counts,
                               .counts_offset = 0,
                               .per_sample_counts = 0});
    const std::size_t group = render_group(program_.packets);
    const std::size_t global[2] = {group, group}, local[2] = {group, group};
    launch(ctx_, k, "luz_render (warm-up)", 2, global, local, nullptr);
    ctx_.finish();
}

Image KernelRenderer::render(KernelRenderStats* stats) { return render_on_devices({this}, settings_, stats); }

}  // namespace luz
