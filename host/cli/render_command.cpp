// luz render [SCENE] [-o FILE] [--width W] [--height H] [--engine kernels|reference]
//            [--device SPEC] [--spd] [--linear] [--stats] [--quiet] [--verbose] ...
#include "cli/background_build.h"
#include "cli/commands.h"
#include "cli/crop.h"
#include "cli/first_render.h"
#include "cli/interrupt.h"
#include "cli/leave_on_interrupt.h"
#include "cli/scene_options.h"
#include "cli/stdout_image.h"

#include "cl/context.h"
#include "cl/device.h"
#include "cl/error.h"
#include "image/image_io.h"
#include "mpi/launch.h"
#include "reference/reference.h"
#include "render/device_set.h"
#include "render/renderer.h"
#include "util/error.h"

#ifdef LUZ_WITH_MPI
#include "mpi/render.h"
#endif

#include <nlohmann/json.hpp>

#include <cerrno>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace luz::cli {

namespace {

struct RenderCommand {
    SceneOptions scene;
    std::string output = "luz.png";
    std::string format;  // -o -: the format on standard output
    std::string crop;    // "X0,Y0,X1,Y1" of the full frame
    bool alpha = false;  // an alpha channel: each pixel's coverage (0 where only the background was seen)
    std::string engine = "kernels";
    WriteOptions image;
    bool stats = false;
    std::string dump_kernel;
    bool general = false;
    bool fast_math = false;
    bool double_precision = false;
    bool brute_force = false;
    bool universal = false;
    std::string packets = "auto";
    bool primary_only = false;
    int tile = 0;
    bool wait_for_kernels = false;
    int threads = 0;
    std::string build_kernels;  // hidden: this process is a background builder (background_build.h)
};

struct Outcome {
    std::string engine, device;
    RayCounts rays;
    std::size_t pixels = 0;  // of the frame, those rendered (the kernels render only --crop's)
    std::uint64_t bad_samples = 0;
    double load = 0, bvh = 0, build = 0, upload = 0, render = 0;
    double parse = 0;   // of load: reading and converting the files (the rest validates)
    double layout = 0;  // the device layout around the BVH (kernels only)
    bool cache_hit = false;
    std::string kernel;  // program_kind_name
    bool cancelled = false;
    std::vector<DeviceTally> devices;  // several devices (or ranks): each one's share
};

void print_stats(const Outcome& o, const Scene& scene, const std::optional<Crop>& crop) {
    nlohmann::ordered_json j;
    j["engine"] = o.engine;
    j["device"] = o.device;
    j["width"] = scene.camera.width;  // the frame's, --crop or not
    j["height"] = scene.camera.height;
    if (crop) j["crop"] = {crop->x0, crop->y0, crop->x1, crop->y1};
    j["pixels_rendered"] = o.pixels;
    j["rays"] = {{"eye", o.rays.eye},           {"eye_hit", o.rays.eye_hit},     {"shadow", o.rays.shadow},
                 {"reflected", o.rays.reflected}, {"refracted", o.rays.refracted}, {"total", o.rays.total()}};
    // The keys of docs (CLI.md) first; then where the load and the preparation went.
    j["seconds"] = {{"load", o.load},     {"bvh", o.bvh},      {"build", o.build},  {"upload", o.upload},
                    {"render", o.render}, {"parse", o.parse}, {"validate", o.load - o.parse}, {"layout", o.layout}};
    j["mrays_per_s"] = o.render > 0 ? static_cast<double>(o.rays.total()) / o.render / 1e6 : 0.0;
    j["bad_samples"] = o.bad_samples;
    if (o.engine == "kernels") {
        j["cache_hit"] = o.cache_hit;
        j["kernel"] = o.kernel;
    }
    j["cancelled"] = o.cancelled;
    if (!o.devices.empty()) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const DeviceTally& d : o.devices) {
            nlohmann::ordered_json e = {{"name", d.name}, {"index", d.index}, {"rank", d.rank}};
            if (!d.host.empty()) e["host"] = d.host;  // MPI ranks
            e["tiles"] = d.tiles;
            e["rays"] = d.rays.total();
            e["seconds"] = d.seconds;
            if (d.rank != 0) e["mpi_seconds"] = d.mpi_seconds;
            e["failed"] = d.failed;
            list.push_back(e);
        }
        j["devices"] = list;
    }
    std::cout << j.dump() << std::endl;
}

RenderSettings kernel_settings(const RenderCommand& c) {
    RenderSettings settings;
    settings.kernel.specialise = !c.general;
    settings.kernel.fast_math = c.fast_math;
    settings.kernel.double_precision = c.double_precision;
    settings.kernel.brute_force = c.brute_force;
    settings.kernel.render_only = true;
    settings.kernel.universal = c.universal || c.build_kernels == kBuildUniversal;
    settings.kernel.primary_only = c.primary_only;
    settings.tile = c.tile;
    settings.alpha = c.alpha;
    Crop crop;
    if (parse_crop(c.crop, crop)) settings.region = PixelRegion{crop.x0, crop.y0, crop.x1, crop.y1};
    settings.kernel.packet_mode = c.packets == "on" ? PacketMode::On : c.packets == "off" ? PacketMode::Off : PacketMode::Auto;
    settings.cache.enabled = !c.scene.no_cache;
    return settings;
}

// A background builder: the program through the cache and its warm-up launch, then exit. For
// a device list, every device's (those already cached cost a look-up).
int build_kernels_only(const RenderCommand& c) {
    lower_build_priority();
    const Scene scene = load_scene_for(c.scene, nullptr);
    const DeviceSet set(choose_devices(c.scene.device), scene, kernel_settings(c));
    for (const KernelRenderer* d : set.devices()) release_build_lock(d->program().build.cache_file);
    return 0;
}

// "pthread-skylake" or, for several devices, "pthread-skylake, NVIDIA H100".
std::string device_names(const DeviceSet& set) {
    std::string names;
    for (const KernelRenderer* d : set.devices()) names += (names.empty() ? "" : ", ") + d->context().device_info().name;
    return names;
}

// Ctrl-C before the first tile: leave at once, writing nothing (leave_on_interrupt.h).
LeaveOnInterrupt interrupt_guard(const RenderCommand& c) {
    return LeaveOnInterrupt(install_interrupt_handler(), c.output, c.scene.quiet, c.scene.verbose);
}

// Cancelled before any tile (or row) finished: the image is all black, and must not replace
// the user's file.
bool nothing_rendered(const Outcome& o) { return o.cancelled && o.rays.eye == 0; }

// How the prepared devices render the image: by themselves (DeviceSet::render), or as one MPI
// rank among several (run_mpi).
using RenderOn = std::function<Image(const DeviceSet& set, KernelRenderStats& stats)>;

Image render_alone(const DeviceSet& set, KernelRenderStats& stats) { return set.render(&stats); }

Image render_with_kernels(const RenderCommand& c, const Scene& scene, Outcome& out, const RenderOn& render_on = render_alone) {
    if (!c.scene.quiet && c.threads > 0) std::cerr << "warning: --threads applies to --engine reference only\n";
    const std::vector<DeviceInfo> chosen = choose_devices(c.scene.device);
    out.engine = "kernels";
    RenderSettings settings = kernel_settings(c);
    settings.progress = !c.scene.quiet;
    settings.cancel = &install_interrupt_handler();
    // Without the cache there is nothing to fall back on, nor to build for.
    const bool wait = wait_for_kernels(c.wait_for_kernels);
    settings.cold_start = cold_start(c.universal, !c.scene.no_cache && !wait, c.scene.quiet);
    const auto prepared = interrupt_guard(c).run("preparing the device (BVH, upload, kernel build)",
                                                 [&] { return std::make_unique<DeviceSet>(chosen, scene, settings); });
    DeviceSet& set = *prepared;
    out.device = device_names(set);
    const KernelRenderer& renderer = set.device(0);
    const DeviceProgram& program = renderer.program();
    for (const KernelRenderer* d : set.devices()) {
        if (!wait) build_for_next_time(d->program(), c.scene.quiet);
        for (const std::string& w : d->program().build.warnings)
            if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    }
    if (c.scene.verbose) {
        for (const KernelRenderer* d : set.devices())
            std::cerr << "device: " << d->context().device_info().name << " (" << d->context().device_info().platform_name << ")\n";
        for (const std::string& line : renderer.features().describe()) std::cerr << "features: " << line << '\n';
        const BvhStats& b = renderer.device_scene().bvh;
        std::cerr << "bvh: " << b.primitives << " primitives, " << b.nodes << " nodes, " << b.leaves << " leaves, depth "
                  << b.depth << ", SAH cost " << b.sah_cost << ", " << b.build_seconds << " s\n";
        std::cerr << "build options: " << program.options << '\n';
        for (const KernelRenderer* d : set.devices()) {
            const DeviceProgram& p = d->program();
            std::cerr << "program: the " << program_kind_name(p.kind) << " kernel"
                      << (set.size() > 1 ? " on " + d->context().device_info().name : std::string()) << ", "
                      << (p.build.from_cache ? "from the binary cache " + p.build.cache_file : "built from source") << ", "
                      << d->build_seconds() << " s\n";
            if (!p.build.log.empty()) std::cerr << "build log:\n" << p.build.log << '\n';
        }
        std::cerr << "device memory: " << renderer.device_scene().device_bytes() << " bytes"
                  << (set.size() > 1 ? " per device" : "") << "\n";
    }
    if (!c.dump_kernel.empty()) {
        std::ofstream f(c.dump_kernel, std::ios::binary);
        f << "// luz: kernel source for " << scene.source << "\n// build options: " << program.options << "\n" << program.source;
        if (!f) throw UserError(c.dump_kernel, 0, std::string("cannot write the kernel source: ") + std::strerror(errno));
    }
    KernelRenderStats stats;
    Image image = render_on(set, stats);
    for (const std::string& w : stats.warnings)
        if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    out.rays = stats.rays;
    out.pixels = stats.pixels;
    out.bad_samples = stats.bad_samples;
    out.bvh = renderer.device_scene().bvh.build_seconds;
    out.layout = std::max(0.0, renderer.prepare_seconds() - out.bvh);
    for (const KernelRenderer* d : set.devices()) {
        out.build += d->build_seconds();
        out.upload += d->upload_seconds();
    }
    out.render = stats.render_seconds;
    out.cache_hit = true;
    for (const KernelRenderer* d : set.devices()) out.cache_hit = out.cache_hit && d->program().build.from_cache;
    out.kernel = program_kind_name(program.kind);
    out.cancelled = stats.cancelled;
    if (stats.devices.size() > 1) out.devices = stats.devices;
    int ranks = 1;
    for (const DeviceTally& d : stats.devices) ranks = std::max(ranks, d.rank + 1);
    if (ranks > 1) out.device += " (rank 0) and " + std::to_string(ranks - 1) + " more MPI rank" + (ranks > 2 ? "s" : "");
    if (stats.cancelled && !nothing_rendered(out) && !c.scene.quiet)
        std::cerr << "interrupted: " << stats.tiles_done << " of " << stats.tiles_total << " tiles rendered, the rest of the image is black\n";
    return image;
}

Image render_with_reference(const RenderCommand& c, const Scene& scene, Outcome& out) {
    if (!c.scene.quiet && !c.scene.device.empty())
        std::cerr << "warning: --device is ignored with --engine reference (it runs on the CPU)\n";
    const int threads = c.threads > 0 ? c.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    out.engine = "reference";
    out.device = "reference (double, " + std::to_string(threads) + " threads)";
    auto t = std::chrono::steady_clock::now();
    ref::Options options;
    options.alpha = c.alpha;
    const ref::Renderer<double> renderer =
        interrupt_guard(c).run("building the reference's BVH", [&] { return ref::Renderer<double>(scene, options); });
    out.bvh = seconds_since(t);
    t = std::chrono::steady_clock::now();
    ref::RayCounts counts;
    Image image = renderer.render(&counts, threads, &install_interrupt_handler(), &out.cancelled);
    out.render = seconds_since(t);
    out.rays = RayCounts{counts.eye, counts.eye_hit, counts.shadow, counts.reflected, counts.refracted};
    out.pixels = static_cast<std::size_t>(image.width) * image.height;  // the whole frame: --crop cuts it afterwards
    if (out.cancelled && !nothing_rendered(out) && !c.scene.quiet)
        std::cerr << "interrupted: the rows rendered so far are kept, the rest are black\n";
    out.bad_samples = counts.invalid;
    return image;
}

// -o (a file, /dev/null, or - with --format), --alpha and --crop, checked before anything renders.
void check_output(const RenderCommand& c, const Scene& scene) {
    if (c.output == "-") {
        if (c.stats) throw UserError("--stats: prints on standard output, which -o - holds for the image");
        check_stdout_image(c.format, c.image);
        if (c.alpha && !format_holds_alpha(stdout_image_name(c.format)))
            throw UserError("--alpha: the format " + c.format + " cannot hold an alpha channel (png, exr and tiff can)");
    } else {
        if (!c.format.empty()) throw UserError("--format: applies to -o - only (a file's extension names its format)");
        check_output_path(c.output, c.image);
        if (c.alpha && c.output != "/dev/null" && !format_holds_alpha(c.output))
            throw UserError("--alpha: " + c.output + " cannot hold an alpha channel (.png, .exr and .tif can)");
    }
    Crop crop;
    if (parse_crop(c.crop, crop)) check_crop(crop, scene.camera.width, scene.camera.height);
}

// The render and what follows it: the image written, the summary line, the stats.
int render_and_write(const RenderCommand& c, const RenderOn& render_on) {
    Outcome out;
    const Scene scene = interrupt_guard(c).run("loading the scene", [&] { return load_scene_for(c.scene, &out.load, &out.parse); });
    check_output(c, scene);  // before the render, not after it
    Image image = c.engine == "reference" ? render_with_reference(c, scene, out) : render_with_kernels(c, scene, out, render_on);
    if (nothing_rendered(out)) {
        interrupt_guard(c).say_nothing_rendered("as the render began");
        return 130;
    }
    // The kernels rendered the region alone (RenderSettings::region); the reference, the frame.
    std::optional<Crop> crop;
    if (Crop r; parse_crop(c.crop, r)) crop = r;
    if (crop && c.engine == "reference") image = crop_image(image, *crop);
    if (c.output == "-")
        write_image_to_stdout(c.format, image, c.image);
    else
        write_image(c.output, image, c.image);
    if (!c.scene.quiet) {
        std::cerr << (c.output == "/dev/null" ? std::string("rendered")
                      : c.output == "-"       ? "wrote " + c.format + " to standard output"
                                              : "wrote " + c.output)
                  << " (" << image.width << "x"
                  << image.height << ", " << out.engine << " on " << out.device << ", " << out.render << " s";
        if (out.render > 0) std::cerr << ", " << static_cast<double>(out.rays.total()) / out.render / 1e6 << " Mrays/s";
        std::cerr << ")\n";
        if (out.bad_samples)
            std::cerr << "warning: " << out.bad_samples << " samples were NaN or Inf and were written as black\n";
    }
    if (c.stats) print_stats(out, scene, crop);
    return out.cancelled ? 130 : 0;
}

#ifdef LUZ_WITH_MPI
// One rank of `mpirun -np N luz render`: rank 0 renders and writes as a single process would,
// with the other ranks' tiles; they load the scene, prepare their devices and render what rank
// 0 hands them, silently. An error on a worker goes to rank 0, which names the rank and host;
// an error on rank 0 ends every rank. Neither leaves anything over the output file.
int run_mpi(const RenderCommand& c) {
    mpi::Session session;
    try {
        if (c.engine == "reference") throw UserError("--engine reference: renders in one process, not across MPI ranks");
        if (session.rank() == 0) {
            const int code = render_and_write(c, [&](const DeviceSet& set, KernelRenderStats& stats) {
                return mpi::render_coordinator(session, set, set.settings(), &stats);
            });
            return code;
        }
        RenderCommand worker = c;
        worker.scene.quiet = true;
        worker.stats = false;
        worker.dump_kernel.clear();
        Outcome out;
        const Scene scene = load_scene_for(worker.scene, &out.load, &out.parse);
        render_with_kernels(worker, scene, out, [&](const DeviceSet& set, KernelRenderStats&) {
            mpi::render_worker(session, set, set.settings());
            return Image();
        });
        return 0;
    } catch (const std::exception& e) {
        const int code = dynamic_cast<const UserError*>(&e) ? 1 : 2;
        if (session.rank() != 0) session.fail(e.what());
        // As main() words it; a failed rank's message names the rank and host itself.
        const bool plain = code == 1 || dynamic_cast<const ClBuildError*>(&e) || dynamic_cast<const mpi::RankFailure*>(&e);
        // One write: mpirun forwards rank 0's stderr in the pieces it was written in, and its
        // own abort banner may land between them.
        const std::string line = std::string("luz: ") + (plain ? "" : "internal error: ") + e.what() + "\n";
        std::fwrite(line.data(), 1, line.size(), stderr);
        std::fflush(stderr);
        session.abort(code);
    }
}
#endif

int run(const RenderCommand& c) {
    if (!c.build_kernels.empty()) return build_kernels_only(c);
    const mpi::Launch launch = mpi::launched();
    if (launch.size > 1) {
#ifdef LUZ_WITH_MPI
        return run_mpi(c);
#else
        if (launch.rank != 0) return 1;  // rank 0 says why
        throw UserError("this luz was built without MPI, so each of the " + std::to_string(launch.size) +
                        " mpirun ranks would render the whole image (install libopenmpi-dev and configure again: README)");
#endif
    }
    return render_and_write(c, render_alone);
}

}  // namespace

void add_render_command(CLI::App& app) {
    auto c = std::make_shared<RenderCommand>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene to an image");
    add_scene_options(*cmd, c->scene);
    cmd->add_option("-o,--output", c->output, "Output image: .png (8-bit sRGB) or .exr (linear float); /dev/null writes nothing")
        ->capture_default_str();
    cmd->add_option("--format", c->format, "With -o -: the format on standard output (png, exr, or another image extension)");
    cmd->add_option("--crop", c->crop,
                    "Render and write only the pixels [X0,X1)x[Y0,Y1) of the full frame (the same pixels as the full "
                    "render; --engine reference renders the frame and cuts them)")
        ->check(CLI::Validator(check_crop_text, "X0,Y0,X1,Y1"));
    cmd->add_flag("--alpha", c->alpha,
                  "An alpha channel: the fraction of each pixel's eye rays that hit a surface (0 on the background); "
                  "PNG (RGBA), EXR and TIFF only");
    cmd->add_option("--bit-depth", c->image.bit_depth, "Bits per sample: PNG 8 (default) or 16, EXR 16 (half) or 32 (default)")
        ->check(CLI::IsMember({8, 16, 32}));
    cmd->add_option("--engine", c->engine, "kernels (OpenCL) or reference (the double-precision oracle)")
        ->check(CLI::IsMember({"kernels", "reference"}))
        ->capture_default_str();
    cmd->add_flag("--linear", c->image.linear, "PNG holds linear values round(255*clamp(c,0,1)) instead of sRGB-encoded ones");
    cmd->add_flag("--stats", c->stats, "Print the ray counts and timings as one JSON line on stdout");
    cmd->add_option("--dump-kernel", c->dump_kernel, "Write the kernel source (with its build options) to this file");
    cmd->add_flag("--general", c->general, "Compile every feature into the kernel instead of only what the scene uses");
    cmd->add_flag("--fast-math", c->fast_math, "Build the kernels with -cl-fast-relaxed-math (faster, less accurate)");
    cmd->add_flag("--double", c->double_precision, "Kernels compute in double (needs cl_khr_fp64): what float precision costs");
    cmd->add_flag("--brute-force", c->brute_force, "Test every primitive for every ray, no BVH: what the BVH buys");
    cmd->add_flag("--universal", c->universal,
                  "Render with the universal kernel (every feature, any scene), which stands in while a new "
                  "feature set's own kernels build");
    cmd->add_option("--packets", c->packets,
                    "Trace 4x4 blocks of samples together, SIMD across rays: auto (CPU devices), on, off; the "
                    "same image either way")
        ->check(CLI::IsMember({"auto", "on", "off"}))
        ->capture_default_str();
    cmd->add_option("--tile", c->tile, "Tile edge in samples, one kernel launch each (default: 64 on CPUs, 512 on GPUs)")
        ->check(CLI::Range(4, 16384));
    cmd->add_flag("--primary-only", c->primary_only,
                  "Benchmarking: trace the eye rays only, each pixel the diffuse colour of what it hits (as "
                  "embree_anchor --mode primary)");
    cmd->add_flag("--wait-for-kernels", c->wait_for_kernels,
                  "Render with the scene's own kernels even when they must be built first, and start no background "
                  "build (for timings; LUZ_WAIT_FOR_KERNELS=1 the same)");
    cmd->add_option(kBuildKernelsOption, c->build_kernels)
        ->check(CLI::IsMember({kBuildSpecialised, kBuildUniversal}))
        ->group("");  // hidden: how a render starts its background builder
    cmd->add_option("--threads", c->threads, "Reference engine: threads (default: one per core)")->check(CLI::Range(1, 1024));
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
