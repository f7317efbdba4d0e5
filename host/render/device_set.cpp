#include "render/device_set.h"

#include "bvh/parallel_for.h"
#include "cl/error.h"
#include "cl/launch.h"
#include "render/launch_args.h"
#include "render/launch_geometry.h"
#include "render/progress.h"
#include "render/tile_loop.h"
#include "render/tile_pool.h"
#include "util/error.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <thread>

namespace luz {

namespace {

using Clock = std::chrono::steady_clock;

std::size_t round_up(std::size_t v, std::size_t m) { return (v + m - 1) / m * m; }

// The pixels `r` of a width-wide float4 film into the image's RGB (and its alpha, when the image
// has one; the image is r's size), a band of rows at a time, so that the
// host holds a few MiB besides the image instead of a second copy of the whole film (at
// 16384×16384 that copy was 4 GiB and most of the time after the last tile). Each band is
// mapped, not read: on a CPU device the map is the buffer's own memory (no staging copy, whose
// fresh pages cost 4 ms of a 512×512 render), elsewhere the driver copies the band as a read would.
void read_region_into(const Context& ctx, const DeviceBuffer<float4>& film, int width, const PixelRegion& r,
                      Image& image) {
    const std::size_t w = static_cast<std::size_t>(width), out_w = static_cast<std::size_t>(r.x1 - r.x0);
    const std::size_t y1 = static_cast<std::size_t>(r.y1);
    const std::size_t band = std::max<std::size_t>(1, (std::size_t{1} << 20) / w);  // 16 MiB of float4
    for (std::size_t y = static_cast<std::size_t>(r.y0); y < y1; y += band) {
        const std::size_t rows = std::min(band, y1 - y);
        cl_int err = CL_SUCCESS;
        void* mapped = clEnqueueMapBuffer(ctx.queue(), film.get(), CL_TRUE, CL_MAP_READ, y * w * sizeof(float4),
                                          rows * w * sizeof(float4), 0, nullptr, nullptr, &err);
        if (err != CL_SUCCESS)
            throw ClError("clEnqueueMapBuffer", err, "\"" + film.name() + "\", rows from " + std::to_string(y));
        const auto convert = [&](std::size_t j0, std::size_t j1) {
            for (std::size_t j = j0; j < j1; ++j) {
                const float4* in = static_cast<const float4*>(mapped) + j * w + static_cast<std::size_t>(r.x0);
                const std::size_t at = (y + j - static_cast<std::size_t>(r.y0)) * out_w;
                float* out = &image.rgb[at * 3];
                for (std::size_t i = 0; i < out_w; ++i) {
                    out[3 * i] = in[i].x;
                    out[3 * i + 1] = in[i].y;
                    out[3 * i + 2] = in[i].z;
                }
                if (image.has_alpha())  // the kernels' coverage (kernels/luz.cl, coverage)
                    for (std::size_t i = 0; i < out_w; ++i) image.alpha[at + i] = in[i].w;
            }
        };
        // Bands of 128k pixels or more are converted on every core: the device is idle by now,
        // and one thread took 2.7 ms a Mpixel here.
        parallel_for(rows, convert, 1,
                     std::max<std::size_t>(1, (std::size_t{1} << 17) / std::max<std::size_t>(1, out_w)));
        LUZ_CL_CHECK(clEnqueueUnmapMemObject(ctx.queue(), film.get(), mapped, 0, nullptr, nullptr));
    }
    LUZ_CL_CHECK(clFinish(ctx.queue()));  // the unmaps done before the film is released
}

// The image a render fills, all zero: made while the tiles render (in a VM its fresh pages cost
// 9 ms a Mpixel to fault in, on one thread, after the last tile otherwise).
Image blank_image(const Camera& cam, const RenderSettings& settings) {
    const PixelRegion region = settings.region.value_or(PixelRegion{0, 0, cam.width, cam.height});
    Image image(region.x1 - region.x0, region.y1 - region.y0);
    if (settings.alpha) image.add_alpha();
    return image;
}

// Zeros over the tiles a cancelled render did not finish: the image shows them black.
void clear_unfinished_tiles(const Context& ctx, const DeviceBuffer<float4>& film, int film_width,
                            const std::vector<Tile>& tiles, const std::vector<char>& finished) {
    std::vector<float4> zeros;
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        if (finished[i]) continue;
        const Tile& t = tiles[i];
        const std::size_t w = static_cast<std::size_t>(t.x1 - t.x0), h = static_cast<std::size_t>(t.y1 - t.y0);
        if (zeros.size() < w * h) zeros.assign(w * h, make_float4(0, 0, 0, 0));
        const std::size_t origin[3] = {static_cast<std::size_t>(t.x0) * sizeof(float4), static_cast<std::size_t>(t.y0),
                                       0};
        const std::size_t region[3] = {w * sizeof(float4), h, 1};
        const std::size_t host_origin[3] = {0, 0, 0};
        LUZ_CL_CHECK(clEnqueueWriteBufferRect(ctx.queue(), film.get(), CL_FALSE, origin, host_origin, region,
                                              static_cast<std::size_t>(film_width) * sizeof(float4), 0, region[0], 0,
                                              zeros.data(), 0, nullptr, nullptr));
    }
    ctx.finish();  // before `zeros` goes
}

std::string device_label(const DeviceInfo& d) { return "device " + std::to_string(d.index) + " (" + d.name + ")"; }

}  // namespace

int shared_tile_edge(const std::vector<const KernelRenderer*>& devices, const RenderSettings& settings) {
    if (settings.tile > 0) return settings.tile;
    int edge = devices.front()->tile_edge();
    for (const KernelRenderer* d : devices) edge = std::min(edge, d->tile_edge());
    return edge;
}

Image finish_film(const KernelRenderer& device, const DeviceBuffer<float4>& film, const std::vector<float4>* host_film,
                  Image image) {
    const Context& ctx = device.context();
    const Camera& cam = device.camera();
    if (host_film)
        LUZ_CL_CHECK(clEnqueueWriteBuffer(ctx.queue(), film.get(), CL_TRUE, 0, film.bytes(), host_film->data(), 0,
                                          nullptr, nullptr));
    const PixelRegion region = device.settings().region.value_or(PixelRegion{0, 0, cam.width, cam.height});
    if (cam.sampling == PixelSampling::SpdCorners) {
        // A pixel averages its four corners (an unrendered tile's corners are black).
        DeviceBuffer<float4> resolved = create_buffer<float4>(ctx, "resolved film", CL_MEM_WRITE_ONLY,
                                                              static_cast<std::size_t>(cam.width) * cam.height);
        cl_kernel r = device.kernel(KernelId::ResolveCorners);
        set_resolve_corners_args(r, film, cam.width, cam.height, resolved);
        const std::size_t global[2] = {round_up(static_cast<std::size_t>(cam.width), kPixelGroup),
                                       round_up(static_cast<std::size_t>(cam.height), kPixelGroup)};
        const std::size_t local[2] = {kPixelGroup, kPixelGroup};
        launch(ctx, r, "luz_resolve_corners", 2, global, local, nullptr);
        read_region_into(ctx, resolved, cam.width, region, image);
    } else {
        read_region_into(ctx, film, cam.width, region, image);
    }
    return image;
}

// The devices' tile loops, one host thread per device (each waits on its own queue), the
// helpers (MPI's ranks) on one more. An error other than a device's own OpenCL failure (the host
// out of memory, a failed MPI rank) ends the whole render.
void run_tile_loops(const std::vector<const KernelRenderer*>& devices, const std::vector<DeviceBuffer<float4>>& films,
                    TilePool& pool, const TileLoopJob& job, const Helpers* helpers,
                    std::vector<TileLoopOutcome>& outcomes, std::vector<DeviceTally>& helped) {
    std::vector<std::exception_ptr> fatal(devices.size() + 1);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < devices.size(); ++i)
        threads.emplace_back([&, i] {
            try {
                outcomes[i] = run_tile_loop(*devices[i], films[i], pool, job);
            } catch (...) {
                fatal[i] = std::current_exception();
                pool.stop();
            }
        });
    if (helpers)
        threads.emplace_back([&] {
            try {
                helped = (*helpers)(pool, job);
            } catch (...) {
                fatal.back() = std::current_exception();
                pool.stop();
            }
        });
    for (std::thread& t : threads) t.join();
    // The helpers' error first: a failed rank is why the devices stopped.
    if (fatal.back()) std::rethrow_exception(fatal.back());
    for (const std::exception_ptr& e : fatal)
        if (e) std::rethrow_exception(e);
}

// What each device did, with a warning for each that failed mid-render.
std::vector<DeviceTally> device_tallies(const std::vector<const KernelRenderer*>& devices,
                                        const std::vector<TileLoopOutcome>& outcomes,
                                        std::vector<std::string>& warnings) {
    std::vector<DeviceTally> tallies;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        const TileLoopOutcome& o = outcomes[i];
        DeviceTally tally;
        tally.index = devices[i]->context().device_info().index;
        tally.name = devices[i]->context().device_info().name;
        tally.tiles = o.tiles;
        tally.rays = ray_counts(o.counts);
        tally.seconds = o.seconds;
        if (o.failure) {
            tally.failed = true;
            tally.failure = exception_message(o.failure);
            warnings.push_back(device_label(devices[i]->context().device_info()) + " failed mid-render (" +
                               tally.failure + "); its unfinished tiles were rendered on the other devices");
        }
        tallies.push_back(tally);
    }
    return tallies;
}

// The image, finished on the first device that still works (host_film: the tiles of several
// devices, gathered); with none left, the last error stands.
Image finish_on_a_working_device(const std::vector<const KernelRenderer*>& devices,
                                 const std::vector<DeviceBuffer<float4>>& films,
                                 const std::vector<TileLoopOutcome>& outcomes, const std::vector<float4>* host_film,
                                 Image blank_film, const RenderSettings& settings, KernelRenderStats& stats) {
    const bool several = host_film != nullptr;
    std::exception_ptr last_failure;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        if (outcomes[i].failure) {
            last_failure = outcomes[i].failure;
            continue;
        }
        try {
            return finish_film(*devices[i], films[i], host_film, std::move(blank_film));
        } catch (const ClError&) {
            if (!several) throw;
            blank_film = blank_image(devices[i]->camera(), settings);  // for the next device: this one had it
            last_failure = std::current_exception();
            stats.devices[i].failed = true;
            stats.devices[i].failure = exception_message(last_failure);
            stats.warnings.push_back(device_label(devices[i]->context().device_info()) +
                                     " failed finishing the image (" + stats.devices[i].failure +
                                     "); another device finished it");
        }
    }
    if (several) stats.warnings.clear();  // the error says it
    std::rethrow_exception(last_failure);
}

namespace {

// The tiles finished so far, wherever they were rendered (the tile loops report from a thread
// each): which, their ray counts summed, and the progress shown.
struct FinishedTiles {
    FinishedTiles(std::size_t total, const RenderSettings& settings)
        : progress(settings.progress, total), on_tile_done(settings.on_tile_done), tile(total, 0) {}

    void add(const TileResult& r) {
        std::lock_guard lock(mutex);
        tile[r.tile] = 1;
        for (int k = 0; k < LUZ_COUNTED_KINDS; ++k) totals[k] += r.counts[k];
        ++count;
        progress.update(count);
        if (on_tile_done) on_tile_done(count, tile.size());
    }

    Progress progress;
    const std::function<void(std::size_t, std::size_t)>& on_tile_done;
    std::mutex mutex;
    std::size_t count = 0;
    std::array<std::uint64_t, LUZ_COUNTED_KINDS> totals{};
    std::vector<char> tile;  // 1: finished
};

// Each device renders into a full film of its own (the kernel addresses the film by sample
// position). The films are not cleared: the tiles write every sample that is read back (a
// crop's tiles cover its region), with several devices the host's film, zero where no tile came
// back, replaces the finishing device's, and a cancelled render clears what it did not reach
// (clear_unfinished_tiles). Clearing 16 MB a Mpixel cost a memset and the buffer's page faults
// on one thread before the first tile (10 ms a Mpixel here); the tiles now fault the pages in on
// every core, on a CPU device a huge page at a time (create_written_buffer).
std::vector<DeviceBuffer<float4>> device_films(const std::vector<const KernelRenderer*>& devices, std::size_t samples) {
    std::vector<DeviceBuffer<float4>> films;
    for (const KernelRenderer* d : devices)
        films.push_back(create_written_buffer<float4>(d->context(), "film", CL_MEM_READ_WRITE, samples));
    return films;
}

// However the render ends (an OpenCL error between a resolve or a clear and its wait, say),
// nothing on the devices' own queues still uses a film when the films go: a film may be host
// memory that goes with it. The tile loops finish their own queues (render/tile_loop.cpp).
struct FinishDeviceQueues {
    const std::vector<const KernelRenderer*>& devices;
    ~FinishDeviceQueues() {
        for (const KernelRenderer* d : devices) clFinish(d->context().queue());
    }
};

}  // namespace

Image render_on_devices(const std::vector<const KernelRenderer*>& devices, const RenderSettings& settings,
                        KernelRenderStats* stats_out, const Helpers* helpers) {
    KernelRenderStats stats;
    TileLoopJob job;
    job.start = Clock::now();
    const Camera& cam = devices.front()->camera();
    const bool corners = cam.sampling == PixelSampling::SpdCorners;
    const int sw = corners ? cam.width + 1 : cam.width;  // sample grid
    const int sh = corners ? cam.height + 1 : cam.height;
    job.tile_edge = shared_tile_edge(devices, settings);
    const std::vector<Tile> tiles = frame_tiles(cam, settings.region, job.tile_edge);
    stats.tiles_total = tiles.size();
    stats.pixels = settings.region ? settings.region->pixels() : static_cast<std::size_t>(cam.width) * cam.height;
    job.tiles = &tiles;
    job.film_width = sw;

    // With several devices each tile comes back into the host's film, whole on any device that
    // survives, and is finished on one of them.
    const std::size_t samples = static_cast<std::size_t>(sw) * sh;
    const bool several = devices.size() > 1 || helpers;
    std::vector<float4> host_film(several ? samples : 0, make_float4(0, 0, 0, 0));
    job.host_film = several ? host_film.data() : nullptr;
    std::vector<DeviceBuffer<float4>> films = device_films(devices, samples);
    const FinishDeviceQueues finish_device_queues{devices};
    std::future<Image> blank = std::async(std::launch::async, blank_image, std::cref(cam), std::cref(settings));

    TilePool pool(tiles.size(), settings.cancel);
    FinishedTiles finished(tiles.size(), settings);
    job.finished = [&finished](const TileResult& r) { finished.add(r); };
    std::vector<TileLoopOutcome> outcomes(devices.size());
    std::vector<DeviceTally> helped;
    if (!several)
        outcomes[0] = run_tile_loop(*devices[0], films[0], pool, job);
    else
        run_tile_loops(devices, films, pool, job, helpers, outcomes, helped);
    finished.progress.finish();

    stats.devices = device_tallies(devices, outcomes, stats.warnings);
    stats.devices.insert(stats.devices.end(), helped.begin(), helped.end());
    stats.tiles_done = pool.done_count();
    stats.cancelled = stats.tiles_done < tiles.size();
    if (!several && finished.count < tiles.size() && !outcomes[0].failure)
        clear_unfinished_tiles(devices[0]->context(), films[0], sw, tiles, finished.tile);
    Image image = finish_on_a_working_device(devices, films, outcomes, several ? &host_film : nullptr, blank.get(),
                                             settings, stats);
    stats.rays = ray_counts(finished.totals);
    stats.bad_samples = finished.totals[LUZ_COUNT_BAD_SAMPLES];
    stats.render_seconds = std::chrono::duration<double>(Clock::now() - job.start).count();
    if (stats_out) *stats_out = stats;
    return image;
}

DeviceSet::DeviceSet(const std::vector<DeviceInfo>& devices, const Scene& scene, const RenderSettings& settings)
    : prepared_(prepare_scene(scene)), settings_(settings) {
    for (const DeviceInfo& d : devices) {
        contexts_.push_back(std::make_unique<Context>(d));
        renderers_.push_back(std::make_unique<KernelRenderer>(*contexts_.back(), prepared_, settings_));
    }
    // Every device has its copy: the host's is not needed to render (its figures are kept).
    prepared_->device_scene.release_arrays();
}

std::vector<const KernelRenderer*> DeviceSet::devices() const {
    std::vector<const KernelRenderer*> out;
    for (const auto& r : renderers_) out.push_back(r.get());
    return out;
}

Image DeviceSet::render(KernelRenderStats* stats) const { return render_on_devices(devices(), settings_, stats); }

}  // namespace luz
