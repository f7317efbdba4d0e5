// luz render [SCENE] [-o FILE] [--width W] [--height H] [--engine kernels|reference]
//            [--device SPEC] [--spd] [--linear] [--stats] [--quiet] [--verbose] ...
#include "cli/background_build.h"
#include "cli/commands.h"
#include "cli/crop.h"
#include "cli/engine_errors.h"
#include "cli/first_render.h"
#include "cli/interrupt.h"
#include "cli/leave_on_interrupt.h"
#include "cli/scene_options.h"
#include "cli/stdout_image.h"

#include "api/renderer_impl.h"
#include "cl/error.h"
#include "image/image_io.h"
#include "mpi/launch.h"
#include "util/error.h"

#ifdef LUZ_WITH_MPI
#include "mpi/render.h"
#endif

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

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

// What a render reports: the API's stats, and the load the command timed itself.
struct Outcome {
    double load = 0;
    double parse = 0;  // of load: reading and converting the files (the rest validates)
    api::Stats stats;
};

void print_stats(const Outcome& o, const api::Scene& scene, const std::optional<api::Crop>& crop) {
    const api::Stats& s = o.stats;
    nlohmann::ordered_json j;
    j["engine"] = s.engine;
    j["device"] = s.device;
    j["width"] = scene.width();  // the frame's, --crop or not
    j["height"] = scene.height();
    if (crop) j["crop"] = {crop->x0, crop->y0, crop->x1, crop->y1};
    j["pixels_rendered"] = s.pixels;
    j["rays"] = {{"eye", s.eye},
                 {"eye_hit", s.eye_hit},
                 {"shadow", s.shadow},
                 {"reflected", s.reflected},
                 {"refracted", s.refracted},
                 {"total", s.total()}};
    // The keys of docs (CLI.md) first; then where the load and the preparation went.
    j["seconds"] = {{"load", o.load},
                    {"bvh", s.bvh_seconds},
                    {"build", s.build_seconds},
                    {"upload", s.upload_seconds},
                    {"render", s.render_seconds},
                    {"parse", o.parse},
                    {"validate", o.load - o.parse},
                    {"layout", s.layout_seconds}};
    j["mrays_per_s"] = s.mrays_per_s();
    j["bad_samples"] = s.bad_samples;
    if (s.engine == "kernels") {
        j["cache_hit"] = s.cache_hit;
        j["kernel"] = s.kernel;
    }
    j["cancelled"] = s.cancelled;
    if (!s.devices.empty()) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const api::DeviceShare& d : s.devices) {
            nlohmann::ordered_json e = {{"name", d.name}, {"index", d.index}, {"rank", d.rank}};
            if (!d.host.empty()) e["host"] = d.host;  // MPI ranks
            e["tiles"] = d.tiles;
            e["rays"] = d.rays;
            e["seconds"] = d.seconds;
            if (d.rank != 0) e["mpi_seconds"] = d.mpi_seconds;
            e["failed"] = d.failed;
            list.push_back(e);
        }
        j["devices"] = list;
    }
    std::cout << j.dump() << std::endl;
}

// The command's options as the API's settings. The scene's overrides (--width, --samples, ...)
// are not among them: load_scene_for has applied them, naming the options in its errors.
api::Settings render_settings(const RenderCommand& c) {
    api::Settings s;
    s.engine = c.engine == "reference" ? api::Engine::Reference : api::Engine::Kernels;
    s.device = c.scene.device;
    s.use_cache = !c.scene.no_cache;
    s.alpha = c.alpha;
    if (api::Crop crop; parse_crop(c.crop, crop)) s.crop = crop;
    s.threads = c.threads;
    s.kernel.general = c.general;
    s.kernel.fast_math = c.fast_math;
    s.kernel.double_precision = c.double_precision;
    s.kernel.brute_force = c.brute_force;
    s.kernel.universal = c.universal || c.build_kernels == kBuildUniversal;
    s.kernel.primary_only = c.primary_only;
    s.kernel.packets = c.packets == "on"    ? api::Packets::On
                       : c.packets == "off" ? api::Packets::Off
                                            : api::Packets::Auto;
    s.kernel.tile = c.tile;
    return s;
}

// A background builder: the program through the cache and its warm-up launch, then exit. For
// a device list, every device's (those already cached cost a look-up).
int build_kernels_only(const RenderCommand& c) {
    lower_build_priority();
    const api::Scene scene = load_scene_for(c.scene, nullptr);
    const api::Renderer renderer(scene, render_settings(c));
    for (const api::PreparedDevice& d : renderer.preparation().devices) release_build_lock(d.cache_file);
    return 0;
}

// Ctrl-C before the first tile: leave at once, writing nothing (leave_on_interrupt.h).
LeaveOnInterrupt interrupt_guard(const RenderCommand& c) {
    return LeaveOnInterrupt(install_interrupt_handler(), c.output, c.scene.quiet, c.scene.verbose);
}

// Cancelled before any tile (or row) finished: the image is all black, and must not replace
// the user's file.
bool nothing_rendered(const api::Stats& s) { return s.cancelled && s.eye == 0; }

// What --verbose and --dump-kernel show of the prepared devices, the builds started for next
// time and the builds' warnings.
void report_preparation(const RenderCommand& c, const api::Scene& scene, const api::Preparation& p, bool wait) {
    for (const api::PreparedDevice& d : p.devices) {
        if (!wait) build_for_next_time(d, c.scene.quiet);
        for (const std::string& w : d.warnings)
            if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    }
    const bool several = p.devices.size() > 1;
    if (c.scene.verbose) {
        for (const api::PreparedDevice& d : p.devices) std::cerr << "device: " << d.name << " (" << d.platform << ")\n";
        for (const std::string& line : p.features) std::cerr << "features: " << line << '\n';
        std::cerr << "bvh: " << p.bvh_primitives << " primitives, " << p.bvh_nodes << " nodes, " << p.bvh_leaves
                  << " leaves, depth " << p.bvh_depth << ", SAH cost " << p.bvh_sah_cost << ", " << p.bvh_seconds
                  << " s\n";
        std::cerr << "build options: " << p.build_options << '\n';
        for (const api::PreparedDevice& d : p.devices) {
            std::cerr << "program: the " << d.kernel << " kernel" << (several ? " on " + d.name : std::string()) << ", "
                      << (d.from_cache ? "from the binary cache " + d.cache_file : "built from source") << ", "
                      << d.build_seconds << " s\n";
            if (!d.build_log.empty()) std::cerr << "build log:\n" << d.build_log << '\n';
        }
        std::cerr << "device memory: " << p.device_bytes << " bytes" << (several ? " per device" : "") << "\n";
    }
    if (!c.dump_kernel.empty()) {
        std::ofstream f(c.dump_kernel, std::ios::binary);
        f << "// luz: kernel source for " << scene.source() << "\n// build options: " << p.build_options << "\n"
          << p.kernel_source;
        if (!f)
            throw UserError(c.dump_kernel, 0, std::string("cannot write the kernel source: ") + std::strerror(errno));
    }
}

// The scene prepared through the API (a worker thread under the Ctrl-C guard: a kernel build
// cannot be stopped half-way) and rendered: by the prepared devices themselves, or, given
// `distribute`, as one MPI rank among several.
Image render_scene(const RenderCommand& c, const api::Scene& scene, Outcome& out,
                   const api::TileDistribution* distribute = nullptr) {
    api::Settings settings = render_settings(c);
    settings.cancel = &install_interrupt_handler();
    std::unique_ptr<api::Renderer> renderer;
    if (settings.engine == api::Engine::Reference) {
        if (!c.scene.quiet && !c.scene.device.empty())
            std::cerr << "warning: --device is ignored with --engine reference (it runs on the CPU)\n";
        renderer = interrupt_guard(c).run("building the reference's BVH",
                                          [&] { return std::make_unique<api::Renderer>(scene, settings); });
    } else {
        if (!c.scene.quiet && c.threads > 0) std::cerr << "warning: --threads applies to --engine reference only\n";
        settings.progress_bar = !c.scene.quiet;
        // Without the cache there is nothing to fall back on, nor to build for.
        const bool wait = wait_for_kernels(c.wait_for_kernels);
        const ColdStart cold = cold_start(c.universal, !c.scene.no_cache && !wait, c.scene.quiet);
        settings.universal_fallback = cold.universal_fallback;
        settings.before_build = cold.before_build;
        renderer = interrupt_guard(c).run("preparing the device (BVH, upload, kernel build)",
                                          [&] { return std::make_unique<api::Renderer>(scene, settings); });
        report_preparation(c, scene, renderer->preparation(), wait);
    }
    api::Stats& stats = out.stats;
    Image image = distribute ? renderer->impl().film(&stats, distribute) : api::render_film(*renderer, &stats);
    for (const std::string& w : stats.warnings)
        if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    int ranks = 1;
    for (const api::DeviceShare& d : stats.devices) ranks = std::max(ranks, d.rank + 1);
    if (ranks > 1)
        stats.device += " (rank 0) and " + std::to_string(ranks - 1) + " more MPI rank" + (ranks > 2 ? "s" : "");
    if (stats.cancelled && !nothing_rendered(stats) && !c.scene.quiet) {
        if (settings.engine == api::Engine::Reference)
            std::cerr << "interrupted: the rows rendered so far are kept, the rest are black\n";
        else
            std::cerr << "interrupted: " << stats.tiles_done << " of " << stats.tiles_total
                      << " tiles rendered, the rest of the image is black\n";
    }
    return image;
}

// -o (a file, /dev/null, or - with --format), --alpha and --crop, checked before anything renders.
void check_output(const RenderCommand& c, const api::Scene& scene) {
    if (c.output == "-") {
        if (c.stats) throw UserError("--stats: prints on standard output, which -o - holds for the image");
        check_stdout_image(c.format, c.image);
        if (c.alpha && !format_holds_alpha(stdout_image_name(c.format)))
            throw UserError("--alpha: the format " + c.format +
                            " cannot hold an alpha channel (png, exr and tiff can)");
    } else {
        if (!c.format.empty()) throw UserError("--format: applies to -o - only (a file's extension names its format)");
        check_output_path(c.output, c.image);
        if (c.alpha && c.output != "/dev/null" && !format_holds_alpha(c.output))
            throw UserError("--alpha: " + c.output + " cannot hold an alpha channel (.png, .exr and .tif can)");
    }
    api::Crop crop;
    if (parse_crop(c.crop, crop)) check_crop(crop, scene.width(), scene.height());
}

// The render and what follows it: the image written, the summary line, the stats.
int render_and_write(const RenderCommand& c, const api::TileDistribution* distribute = nullptr) {
    Outcome out;
    const api::Scene scene =
        interrupt_guard(c).run("loading the scene", [&] { return load_scene_for(c.scene, &out.load, &out.parse); });
    check_output(c, scene);  // before the render, not after it
    const Image image = render_scene(c, scene, out, distribute);
    const api::Stats& s = out.stats;
    if (nothing_rendered(s)) {
        interrupt_guard(c).say_nothing_rendered("as the render began");
        return 130;
    }
    if (c.output == "-")
        write_image_to_stdout(c.format, image, c.image);
    else
        write_image(c.output, image, c.image);
    if (!c.scene.quiet) {
        std::cerr << (c.output == "/dev/null" ? std::string("rendered")
                      : c.output == "-"       ? "wrote " + c.format + " to standard output"
                                              : "wrote " + c.output)
                  << " (" << image.width << "x" << image.height << ", " << s.engine << " on " << s.device << ", "
                  << s.render_seconds << " s";
        if (s.render_seconds > 0) std::cerr << ", " << s.mrays_per_s() << " Mrays/s";
        std::cerr << ")\n";
        if (s.bad_samples)
            std::cerr << "warning: " << s.bad_samples << " samples were NaN or Inf and were written as black\n";
    }
    std::optional<api::Crop> crop;
    if (api::Crop r; parse_crop(c.crop, r)) crop = r;
    if (c.stats) print_stats(out, scene, crop);
    return s.cancelled ? 130 : 0;
}

#ifdef LUZ_WITH_MPI
// One rank of `mpirun -np N luz render`: rank 0 renders and writes as a single process would,
// with the other ranks' tiles; they load the scene, prepare their devices and render what rank
// 0 hands them, silently. An error on a worker goes to rank 0, which names the rank and host;
// an error on rank 0 ends every rank. Neither leaves anything over the output file.
int run_mpi(const RenderCommand& c) {
    mpi::Session session;
    try {
        return engine_errors([&] {
            if (c.engine == "reference")
                throw UserError("--engine reference: renders in one process, not across MPI ranks");
            if (session.rank() == 0) {
                const api::TileDistribution coordinate = [&](const DeviceSet& set, KernelRenderStats& stats) {
                    return mpi::render_coordinator(session, set, set.settings(), &stats);
                };
                return render_and_write(c, &coordinate);
            }
            RenderCommand worker = c;
            worker.scene.quiet = true;
            worker.stats = false;
            worker.dump_kernel.clear();
            Outcome out;
            const api::Scene scene = load_scene_for(worker.scene, &out.load, &out.parse);
            const api::TileDistribution serve = [&](const DeviceSet& set, KernelRenderStats&) {
                mpi::render_worker(session, set, set.settings());
                return Image();
            };
            render_scene(worker, scene, out, &serve);
            return 0;
        });
    } catch (const std::exception& e) {
        const int code = dynamic_cast<const UserError*>(&e) ? 1 : 2;
        if (session.rank() != 0) session.fail(e.what());
        // As main() words it; a failed rank's message names the rank and host itself.
        const bool plain =
            code == 1 || dynamic_cast<const ClBuildError*>(&e) || dynamic_cast<const mpi::RankFailure*>(&e);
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
        throw UserError(
            "this luz was built without MPI, so each of the " + std::to_string(launch.size) +
            " mpirun ranks would render the whole image (install libopenmpi-dev and configure again: README)");
#endif
    }
    return render_and_write(c);
}

}  // namespace

void add_render_command(CLI::App& app) {
    auto c = std::make_shared<RenderCommand>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene to an image");
    add_scene_options(*cmd, c->scene);
    cmd->add_option("-o,--output", c->output,
                    "Output image: .png (sRGB, 8 or 16 bits: --bit-depth), .exr (linear float), another extension "
                    "(.tif, .jpg, ...) "
                    "through OpenImageIO; - for standard output (with --format); /dev/null writes nothing")
        ->capture_default_str();
    cmd->add_option("--format", c->format,
                    "With -o -: the format on standard output (png, exr, or another image extension)");
    cmd->add_option("--crop", c->crop,
                    "Render and write only the pixels [X0,X1)x[Y0,Y1) of the full frame (the same pixels as the full "
                    "render; --engine reference renders the frame and cuts them)")
        ->check(CLI::Validator(check_crop_text, "X0,Y0,X1,Y1"));
    cmd->add_flag("--alpha", c->alpha,
                  "An alpha channel: the fraction of each pixel's eye rays that hit a surface (0 on the background); "
                  "PNG (RGBA), EXR and TIFF only");
    cmd->add_option("--bit-depth", c->image.bit_depth,
                    "Bits per sample: PNG 8 (default) or 16, EXR 16 (half) or 32 (default)")
        ->check(CLI::IsMember({8, 16, 32}));
    cmd->add_option("--engine", c->engine, "kernels (OpenCL) or reference (the double-precision oracle)")
        ->check(CLI::IsMember({"kernels", "reference"}))
        ->capture_default_str();
    cmd->add_flag("--linear", c->image.linear,
                  "PNG holds linear values round(255*clamp(c,0,1)) instead of sRGB-encoded ones");
    cmd->add_flag("--stats", c->stats, "Print the ray counts and timings as one JSON line on stdout");
    cmd->add_option("--dump-kernel", c->dump_kernel, "Write the kernel source (with its build options) to this file");
    cmd->add_flag("--general", c->general, "Compile every feature into the kernel instead of only what the scene uses");
    cmd->add_flag("--fast-math", c->fast_math, "Build the kernels with -cl-fast-relaxed-math (faster, less accurate)");
    cmd->add_flag("--double", c->double_precision,
                  "Kernels compute in double (needs cl_khr_fp64): what float precision costs");
    cmd->add_flag("--brute-force", c->brute_force, "Test every primitive for every ray, no BVH: what the BVH buys");
    cmd->add_flag("--universal", c->universal,
                  "Render with the universal kernel (every feature, any scene), which stands in while a new "
                  "feature set's own kernels build");
    cmd->add_option("--packets", c->packets,
                    "Trace 4x4 blocks of samples together, SIMD across rays: auto (CPU devices), on, off; the "
                    "same image either way")
        ->check(CLI::IsMember({"auto", "on", "off"}))
        ->capture_default_str();
    cmd->add_option("--tile", c->tile,
                    "Tile edge in samples, one kernel launch each (default: 64 on CPUs, 512 on GPUs)")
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
    cmd->add_option("--threads", c->threads, "Reference engine: threads (default: one per core)")
        ->check(CLI::Range(1, 1024));
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
