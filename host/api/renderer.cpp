// luz::api::Renderer (include/luz/luz.h): a scene prepared on the engine Settings::engine names,
// then rendered, over host/render's DeviceSet and reference/. The `luz render` command renders
// through it; render(), render_reference() and verify() are Renderer's too (api/render.cpp).
#include "api/crop.h"
#include "api/renderer_impl.h"

#include "cl/context.h"
#include "cl/device.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

namespace luz::api {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

PacketMode packet_mode(Packets p) {
    return p == Packets::On ? PacketMode::On : p == Packets::Off ? PacketMode::Off : PacketMode::Auto;
}

RenderSettings engine_settings(const Settings& s, Watcher& watch) {
    RenderSettings rs;
    rs.kernel.render_only = true;
    rs.kernel.specialise = !s.kernel.general;
    rs.kernel.fast_math = s.kernel.fast_math;
    rs.kernel.double_precision = s.kernel.double_precision;
    rs.kernel.brute_force = s.kernel.brute_force;
    rs.kernel.universal = s.kernel.universal;
    rs.kernel.primary_only = s.kernel.primary_only;
    rs.kernel.packet_mode = packet_mode(s.kernel.packets);
    rs.tile = s.kernel.tile;
    rs.alpha = s.alpha;
    if (s.crop) rs.region = region_of(*s.crop);
    rs.cache.enabled = s.use_cache;
    rs.progress = s.progress_bar;
    rs.cancel = watch.cancel();
    rs.on_tile_done = [&watch](std::size_t done, std::size_t total) { watch(done, total); };
    rs.cold_start.universal_fallback = s.universal_fallback;
    rs.cold_start.before_build = s.before_build;
    return rs;
}

Preparation describe(const DeviceSet& set) {
    Preparation p;
    const KernelRenderer& first = set.device(0);
    p.features = first.features().describe();
    const BvhStats& b = first.device_scene().bvh;
    p.bvh_primitives = b.primitives, p.bvh_nodes = b.nodes, p.bvh_leaves = b.leaves, p.bvh_depth = b.depth;
    p.bvh_sah_cost = b.sah_cost, p.bvh_seconds = b.build_seconds;
    p.layout_seconds = std::max(0.0, first.prepare_seconds() - b.build_seconds);
    p.build_options = first.program().options;
    p.kernel_source = first.program().source;
    p.device_bytes = first.device_scene().device_bytes();
    for (const KernelRenderer* r : set.devices()) {
        const DeviceInfo& info = r->context().device_info();
        const DeviceProgram& program = r->program();
        PreparedDevice d;
        d.index = info.index, d.name = info.name, d.platform = info.platform_name, d.driver = info.driver_version;
        d.kernel = program_kind_name(program.kind);
        d.from_cache = program.build.from_cache;
        d.cache_file = program.build.cache_file;
        d.build_seconds = r->build_seconds(), d.upload_seconds = r->upload_seconds();
        d.build_log = program.build.log;
        d.warnings = program.build.warnings;
        d.deferred_entry = program.deferred_entry;
        d.universal_entry_missing = program.universal_entry_missing;
        p.devices.push_back(std::move(d));
    }
    return p;
}

}  // namespace

Renderer::Impl::Impl(const Scene& s, const Settings& st)
    : scene(s), settings(st), watch(std::make_unique<Watcher>(st)) {
    if (overrides_scene(settings))
        applied =
            apply_settings(scene.impl().scene, settings, [](const char* f) { return std::string("settings.") + f; });
    const luz::Scene& drawn_scene = drawn();
    if (settings.crop) check_crop(*settings.crop, drawn_scene.camera.width, drawn_scene.camera.height, "settings.crop");
    if (settings.engine == Engine::Reference) {
        if (settings.threads < 0) throw UserError("settings.threads: must be >= 0 (0: one per core)");
        threads = settings.threads > 0 ? settings.threads
                                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        const auto t = std::chrono::steady_clock::now();
        ref::Options options;
        options.alpha = settings.alpha;
        reference = std::make_unique<ref::Renderer<double>>(drawn_scene, options);
        preparation.bvh_seconds = seconds_since(t);
        return;
    }
    set = std::make_unique<DeviceSet>(luz::choose_devices(settings.device), drawn_scene,
                                      engine_settings(settings, *watch));
    preparation = describe(*set);
}

luz::Image Renderer::Impl::film(Stats* stats, const TileDistribution* distribute) const {
    watch->reset();
    Stats s;
    luz::Image image;
    if (reference) {
        // Rows finish on several threads at once: one at a time into the caller's callback.
        std::mutex mutex;
        std::size_t rows_done = 0;
        const luz::Scene& sc = drawn();
        const std::size_t rows =
            static_cast<std::size_t>(sc.camera.height) + (sc.camera.sampling == PixelSampling::SpdCorners ? 1 : 0);
        ref::RayCounts counts;
        const auto t = std::chrono::steady_clock::now();
        image = reference->render(&counts, threads, watch->cancel(), &s.cancelled, [&](int) {
            std::lock_guard<std::mutex> lock(mutex);
            (*watch)(++rows_done, rows);
        });
        s.render_seconds = seconds_since(t);
        s.eye = counts.eye, s.eye_hit = counts.eye_hit, s.shadow = counts.shadow;
        s.reflected = counts.reflected, s.refracted = counts.refracted;
        s.bad_samples = counts.invalid;
        s.bvh_seconds = preparation.bvh_seconds;
        s.engine = "reference";
        s.device = "reference (double, " + std::to_string(threads) + " threads)";
        s.pixels = static_cast<std::size_t>(image.width) * image.height;  // the whole frame: the crop is cut from it
        s.tiles_done = rows_done, s.tiles_total = rows;
        if (settings.crop) image = cut_region(image, *settings.crop);
        if (stats) *stats = s;
        return image;
    }
    KernelRenderStats ks;
    image = distribute ? (*distribute)(*set, ks) : set->render(&ks);
    s.eye = ks.rays.eye, s.eye_hit = ks.rays.eye_hit, s.shadow = ks.rays.shadow;
    s.reflected = ks.rays.reflected, s.refracted = ks.rays.refracted;
    s.bad_samples = ks.bad_samples;
    s.bvh_seconds = preparation.bvh_seconds;
    s.layout_seconds = preparation.layout_seconds;
    s.render_seconds = ks.render_seconds;
    s.engine = "kernels";
    s.kernel = preparation.devices.front().kernel;
    s.cache_hit = true;
    for (const PreparedDevice& d : preparation.devices) {
        s.build_seconds += d.build_seconds;
        s.upload_seconds += d.upload_seconds;
        s.device += (s.device.empty() ? "" : ", ") + d.name;
        s.cache_hit = s.cache_hit && d.from_cache;
    }
    // One entry per device (and MPI rank) that rendered; one device alone has no list.
    if (ks.devices.size() > 1)
        for (const DeviceTally& t : ks.devices)
            s.devices.push_back(DeviceShare{t.index, t.name, t.rank, t.host, t.mpi_seconds, t.tiles, t.rays.total(),
                                            t.seconds, t.failed});
    s.cancelled = ks.cancelled;
    s.pixels = ks.pixels;
    s.tiles_done = ks.tiles_done, s.tiles_total = ks.tiles_total;
    s.warnings = ks.warnings;
    if (stats) *stats = s;
    return image;
}

Image rgba(const luz::Image& film) {
    Image out;
    out.width = film.width;
    out.height = film.height;
    out.rgba.resize(static_cast<std::size_t>(film.width) * film.height * 4);
    for (std::size_t p = 0, n = static_cast<std::size_t>(film.width) * film.height; p < n; ++p) {
        for (int c = 0; c < 3; ++c) out.rgba[p * 4 + c] = film.rgb[p * 3 + c];
        out.rgba[p * 4 + 3] = film.has_alpha() ? film.alpha[p] : 1.0f;
    }
    return out;
}

Renderer::Renderer(const Scene& scene, const Settings& settings)
    : impl_(guarded([&] { return std::make_unique<Impl>(scene, settings); })) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

luz::Image render_film(const Renderer& renderer, Stats* stats) {
    luz::Image film = guarded([&] { return renderer.impl().film(stats); });
    renderer.impl().watch->rethrow();
    return film;
}

Image Renderer::render(Stats* stats) const {
    const luz::Image film = render_film(*this, stats);
    return guarded([&] { return rgba(film); });  // out of memory, too, as api::Error
}

const Preparation& Renderer::preparation() const { return impl_->preparation; }

}  // namespace luz::api
