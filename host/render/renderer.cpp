#include "render/renderer.h"

#include "cl/error.h"
#include "cl/launch.h"
#include "render/launch_args.h"
#include "render/progress.h"

#include <algorithm>
#include <chrono>
#include <deque>

namespace luz {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Work-group size: 8×8 measured within a few percent of the best on PoCL, and a safe size on
// GPUs; the global size is rounded up to it and the kernel ignores the overhang. A packet
// work-item covers a 4×4 block of samples: 4×4 of them make the same 16×16 samples a group.
constexpr std::size_t kGroup = 8;
constexpr std::size_t kPacketGroup = 4;
constexpr std::size_t kPacketBlock = 4;

std::size_t round_up(std::size_t v, std::size_t m) { return (v + m - 1) / m * m; }

struct Tile {
    int x0, y0, x1, y1;
};

// Rows [0, rows) of a width-wide float4 film into the image's RGB, a band at a time, so that the
// host holds a few MiB besides the image instead of a second copy of the whole film (at
// 16384×16384 that copy was 4 GiB and most of the time after the last tile). Each band is
// mapped, not read: on a CPU device the map is the buffer's own memory (no staging copy, whose
// fresh pages cost 4 ms of a 512×512 render), elsewhere the driver copies the band as a read would.
void read_rows_into(const Context& ctx, const DeviceBuffer<float4>& film, int width, int rows, Image& image) {
    const std::size_t w = static_cast<std::size_t>(width);
    const std::size_t band = std::max<std::size_t>(1, (std::size_t{1} << 20) / w);  // 16 MiB of float4
    for (std::size_t y = 0; y < static_cast<std::size_t>(rows); y += band) {
        const std::size_t n = std::min(band, static_cast<std::size_t>(rows) - y) * w;
        cl_int err = CL_SUCCESS;
        void* mapped = clEnqueueMapBuffer(ctx.queue(), film.get(), CL_TRUE, CL_MAP_READ, y * w * sizeof(float4),
                                          n * sizeof(float4), 0, nullptr, nullptr, &err);
        if (err != CL_SUCCESS) throw ClError("clEnqueueMapBuffer", err, "\"" + film.name() + "\", rows from " + std::to_string(y));
        const float4* in = static_cast<const float4*>(mapped);
        float* out = &image.rgb[y * w * 3];
        for (std::size_t i = 0; i < n; ++i) {
            out[3 * i] = in[i].x;
            out[3 * i + 1] = in[i].y;
            out[3 * i + 2] = in[i].z;
        }
        LUZ_CL_CHECK(clEnqueueUnmapMemObject(ctx.queue(), film.get(), mapped, 0, nullptr, nullptr));
    }
    LUZ_CL_CHECK(clFinish(ctx.queue()));  // the unmaps done before the film is released
}

}  // namespace

KernelRenderer::KernelRenderer(const Context& ctx, const Scene& scene, const RenderSettings& settings)
    : ctx_(ctx), scene_(scene), settings_(settings) {
    auto t = Clock::now();
    features_ = analyse_features(scene_);
    device_scene_ = make_device_scene(scene_);
    prepare_seconds_ = since(t);

    t = Clock::now();
    buffers_ = upload_scene(ctx_, device_scene_);
    upload_seconds_ = since(t);

    t = Clock::now();
    program_ = build_device_program(ctx_, features_, features_.ray_stack_depth, device_scene_.bvh_stack,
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

// PoCL (and some GPU drivers) finish compiling a kernel for its work-group size at the first
// launch. An empty launch here moves that cost into the build, out of the render time.
void KernelRenderer::warm_up() {
    cl_kernel k = kernel(KernelId::Render);
    DeviceBuffer<float4> film = create_buffer<float4>(ctx_, "warm-up film", CL_MEM_WRITE_ONLY, 1);
    DeviceBuffer<cl_uint> counts = create_buffer<cl_uint>(ctx_, "warm-up counts", CL_MEM_WRITE_ONLY, LUZ_COUNTED_KINDS);
    // x_end = 0: every work-item returns
    set_render_args(k, buffers_, RenderArgs{.x0 = 0, .y0 = 0, .x_end = 0, .y_end = 0, .film_width = 1, .film = film,
                                            .counts = counts, .counts_offset = 0, .per_sample_counts = 0});
    const std::size_t group = program_.packets ? kPacketGroup : kGroup;
    const std::size_t global[2] = {group, group}, local[2] = {group, group};
    launch(ctx_, k, "luz_render (warm-up)", 2, global, local, nullptr);
    ctx_.finish();
}

Image KernelRenderer::render(KernelRenderStats* stats_out) {
    KernelRenderStats stats;
    const auto start = Clock::now();
    const Camera& cam = scene_.camera;
    const bool corners = cam.sampling == PixelSampling::SpdCorners;
    const int sw = corners ? cam.width + 1 : cam.width;  // sample grid
    const int sh = corners ? cam.height + 1 : cam.height;

    std::vector<Tile> tiles;
    const int edge = tile_edge();
    for (int y = 0; y < sh; y += edge)
        for (int x = 0; x < sw; x += edge) tiles.push_back(Tile{x, y, std::min(x + edge, sw), std::min(y + edge, sh)});
    stats.tiles_total = tiles.size();

    const std::size_t samples = static_cast<std::size_t>(sw) * sh;
    DeviceBuffer<float4> film = create_buffer<float4>(ctx_, "film", CL_MEM_READ_WRITE, samples);
    const float4 zero4 = make_float4(0, 0, 0, 0);
    LUZ_CL_CHECK(clEnqueueFillBuffer(ctx_.queue(), film.get(), &zero4, sizeof zero4, 0, film.bytes(), 0, nullptr, nullptr));

    // A few tiles in flight keep the device busy while the host waits on the oldest. Each slot
    // of the ring holds one tile's ray counts, a record per work-item (kernels/luz.cl,
    // store_counts: a sample's, or a packet item's 16 samples summed), read back behind its
    // kernel on the in-order queue and summed here in 64 bits, so the counts need memory for
    // the tiles in flight only.
    constexpr std::size_t kInFlight = 4;
    // A packet work-item covers a block×block square of samples.
    const std::size_t block = program_.packets ? kPacketBlock : 1;
    const std::size_t group = program_.packets ? kPacketGroup : kGroup;
    const auto items = [block](int samples) { return (static_cast<std::size_t>(samples) + block - 1) / block; };
    const std::size_t slot_size = static_cast<std::size_t>(LUZ_COUNTED_KINDS) * items(edge) * items(edge);
    DeviceBuffer<cl_uint> counts = create_buffer<cl_uint>(ctx_, "ray counts", CL_MEM_READ_WRITE, kInFlight * slot_size);
    std::vector<std::vector<cl_uint>> staging(kInFlight, std::vector<cl_uint>(slot_size));
    std::uint64_t totals[LUZ_COUNTED_KINDS] = {};

    cl_kernel k = kernel(KernelId::Render);
    const unsigned first_tile_arg = set_scene_args(k, buffers_);
    Progress progress(settings_.progress, tiles.size());
    struct InFlight {
        Event read;
        std::size_t slot, records;
    };
    std::deque<InFlight> in_flight;
    std::size_t next = 0;
    while (next < tiles.size() || !in_flight.empty()) {
        const bool cancelled = settings_.cancel && settings_.cancel->load();
        if (next < tiles.size() && in_flight.size() < kInFlight && !cancelled) {
            const Tile& t = tiles[next];
            const std::size_t slot = next % kInFlight;
            const std::size_t tile_records = items(t.x1 - t.x0) * items(t.y1 - t.y0);
            set_render_args(k, first_tile_arg, RenderArgs{.x0 = t.x0, .y0 = t.y0, .x_end = t.x1, .y_end = t.y1, .film_width = sw,
                                                          .film = film, .counts = counts,
                                                          .counts_offset = static_cast<int>(slot * slot_size),
                                                          .per_sample_counts = 0});
            const std::size_t global[2] = {round_up(items(t.x1 - t.x0), group), round_up(items(t.y1 - t.y0), group)};
            const std::size_t local[2] = {group, group};
            launch(ctx_, k, "luz_render", 2, global, local, nullptr);
            cl_event read = nullptr;
            LUZ_CL_CHECK(clEnqueueReadBuffer(ctx_.queue(), counts.get(), CL_FALSE, slot * slot_size * sizeof(cl_uint),
                                             LUZ_COUNTED_KINDS * tile_records * sizeof(cl_uint), staging[slot].data(), 0,
                                             nullptr, &read));
            in_flight.push_back(InFlight{Event(read), slot, tile_records});
            ++next;
            continue;
        }
        if (in_flight.empty()) break;  // cancelled with nothing left running
        const cl_event e = in_flight.front().read.get();
        LUZ_CL_CHECK(clWaitForEvents(1, &e));
        const InFlight done = std::move(in_flight.front());
        in_flight.pop_front();
        const cl_uint* c = staging[done.slot].data();
        for (int kind = 0; kind < LUZ_COUNTED_KINDS; ++kind)
            for (std::size_t i = 0; i < done.records; ++i) totals[kind] += c[static_cast<std::size_t>(kind) * done.records + i];
        ++stats.tiles_done;
        progress.update(stats.tiles_done);
        if (settings_.on_tile_done) settings_.on_tile_done(stats.tiles_done, tiles.size());
    }
    progress.finish();
    stats.cancelled = stats.tiles_done < tiles.size();

    // Every tile launched has finished, so the sample rows down to the last launched tile's band
    // hold finished tiles (those after it in its band stay as filled: black). A cancelled render
    // reads only those rows; the image below them stays black (in the SPD corner mode the pixels
    // next to an unrendered tile average rendered corners with black ones).
    const int sample_rows = next < tiles.size() ? (next == 0 ? 0 : tiles[next - 1].y1) : sh;
    Image image(cam.width, cam.height);
    if (corners) {
        // A pixel averages its four corners: it needs its two corner rows.
        const int pixel_rows = std::clamp(sample_rows - 1, 0, cam.height);
        if (pixel_rows > 0) {
            DeviceBuffer<float4> resolved = create_buffer<float4>(ctx_, "resolved film", CL_MEM_WRITE_ONLY,
                                                                  static_cast<std::size_t>(cam.width) * cam.height);
            cl_kernel r = kernel(KernelId::ResolveCorners);
            set_resolve_corners_args(r, film, cam.width, cam.height, resolved);
            const std::size_t global[2] = {round_up(static_cast<std::size_t>(cam.width), kGroup),
                                           round_up(static_cast<std::size_t>(cam.height), kGroup)};
            const std::size_t local[2] = {kGroup, kGroup};
            launch(ctx_, r, "luz_resolve_corners", 2, global, local, nullptr);
            read_rows_into(ctx_, resolved, cam.width, pixel_rows, image);
        }
    } else {
        read_rows_into(ctx_, film, cam.width, sample_rows, image);
    }
    stats.rays.eye = totals[LUZ_COUNT_EYE];
    stats.rays.eye_hit = totals[LUZ_COUNT_EYE_HIT];
    stats.rays.shadow = totals[LUZ_COUNT_SHADOW];
    stats.rays.reflected = totals[LUZ_COUNT_REFLECTED];
    stats.rays.refracted = totals[LUZ_COUNT_REFRACTED];
    stats.bad_samples = totals[LUZ_COUNT_BAD_SAMPLES];
    stats.render_seconds = since(start);
    if (stats_out) *stats_out = stats;
    return image;
}

}  // namespace luz
