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
#include "image/image_io.h"
#include "reference/reference.h"
#include "render/renderer.h"
#include "util/error.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace luz::cli {

namespace {

struct RenderCommand {
    SceneOptions scene;
    std::string output = "luz.png";
    std::string format;  // -o -: the format on standard output
    std::string crop;    // "X0,Y0,X1,Y1" of the full frame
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
    std::uint64_t bad_samples = 0;
    double load = 0, bvh = 0, build = 0, upload = 0, render = 0;
    double parse = 0;   // of load: reading and converting the files (the rest validates)
    double layout = 0;  // the device layout around the BVH (kernels only)
    bool cache_hit = false;
    std::string kernel;  // program_kind_name
    bool cancelled = false;
};

void print_stats(const Outcome& o, const Scene& scene) {
    nlohmann::ordered_json j;
    j["engine"] = o.engine;
    j["device"] = o.device;
    j["width"] = scene.camera.width;
    j["height"] = scene.camera.height;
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
    settings.kernel.packet_mode = c.packets == "on" ? PacketMode::On : c.packets == "off" ? PacketMode::Off : PacketMode::Auto;
    settings.cache.enabled = !c.scene.no_cache;
    return settings;
}

// A background builder: the program through the cache and its warm-up launch, then exit.
int build_kernels_only(const RenderCommand& c) {
    lower_build_priority();
    const Scene scene = load_scene_for(c.scene, nullptr);
    Context ctx(choose_device(c.scene.device));
    const KernelRenderer renderer(ctx, scene, kernel_settings(c));
    release_build_lock(renderer.program().build.cache_file);
    return 0;
}

// Ctrl-C before the first tile: leave at once, writing nothing (leave_on_interrupt.h).
LeaveOnInterrupt interrupt_guard(const RenderCommand& c) {
    return LeaveOnInterrupt(install_interrupt_handler(), c.output, c.scene.quiet, c.scene.verbose);
}

// Cancelled before any tile (or row) finished: the image is all black, and must not replace
// the user's file.
bool nothing_rendered(const Outcome& o) { return o.cancelled && o.rays.eye == 0; }

Image render_with_kernels(const RenderCommand& c, const Scene& scene, Outcome& out) {
    if (!c.scene.quiet && c.threads > 0) std::cerr << "warning: --threads applies to --engine reference only\n";
    Context ctx(choose_device(c.scene.device));
    out.engine = "kernels";
    out.device = ctx.device_info().name;
    RenderSettings settings = kernel_settings(c);
    settings.progress = !c.scene.quiet;
    settings.cancel = &install_interrupt_handler();
    // Without the cache there is nothing to fall back on, nor to build for.
    const bool wait = wait_for_kernels(c.wait_for_kernels);
    settings.cold_start = cold_start(c.universal, !c.scene.no_cache && !wait, c.scene.quiet);
    const auto prepared = interrupt_guard(c).run("preparing the device (BVH, upload, kernel build)",
                                                 [&] { return std::make_unique<KernelRenderer>(ctx, scene, settings); });
    KernelRenderer& renderer = *prepared;
    const DeviceProgram& program = renderer.program();
    if (!wait) build_for_next_time(program, c.scene.quiet);
    for (const std::string& w : program.build.warnings)
        if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    if (c.scene.verbose) {
        std::cerr << "device: " << ctx.device_info().name << " (" << ctx.device_info().platform_name << ")\n";
        for (const std::string& line : renderer.features().describe()) std::cerr << "features: " << line << '\n';
        const BvhStats& b = renderer.device_scene().bvh;
        std::cerr << "bvh: " << b.primitives << " primitives, " << b.nodes << " nodes, " << b.leaves << " leaves, depth "
                  << b.depth << ", SAH cost " << b.sah_cost << ", " << b.build_seconds << " s\n";
        std::cerr << "build options: " << program.options << '\n';
        std::cerr << "program: the " << program_kind_name(program.kind) << " kernel, "
                  << (program.build.from_cache ? "from the binary cache " + program.build.cache_file : "built from source") << ", "
                  << renderer.build_seconds() << " s\n";
        if (!program.build.log.empty()) std::cerr << "build log:\n" << program.build.log << '\n';
        std::cerr << "device memory: " << renderer.device_scene().device_bytes() << " bytes\n";
    }
    if (!c.dump_kernel.empty()) {
        std::ofstream f(c.dump_kernel, std::ios::binary);
        f << "// luz: kernel source for " << scene.source << "\n// build options: " << program.options << "\n" << program.source;
        if (!f) throw UserError(c.dump_kernel, 0, std::string("cannot write the kernel source: ") + std::strerror(errno));
    }
    KernelRenderStats stats;
    Image image = renderer.render(&stats);
    out.rays = stats.rays;
    out.bad_samples = stats.bad_samples;
    out.bvh = renderer.device_scene().bvh.build_seconds;
    out.layout = std::max(0.0, renderer.prepare_seconds() - out.bvh);
    out.build = renderer.build_seconds();
    out.upload = renderer.upload_seconds();
    out.render = stats.render_seconds;
    out.cache_hit = program.build.from_cache;
    out.kernel = program_kind_name(program.kind);
    out.cancelled = stats.cancelled;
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
    const ref::Renderer<double> renderer =
        interrupt_guard(c).run("building the reference's BVH", [&] { return ref::Renderer<double>(scene); });
    out.bvh = seconds_since(t);
    t = std::chrono::steady_clock::now();
    ref::RayCounts counts;
    Image image = renderer.render(&counts, threads, &install_interrupt_handler(), &out.cancelled);
    out.render = seconds_since(t);
    out.rays = RayCounts{counts.eye, counts.eye_hit, counts.shadow, counts.reflected, counts.refracted};
    if (out.cancelled && !nothing_rendered(out) && !c.scene.quiet)
        std::cerr << "interrupted: the rows rendered so far are kept, the rest are black\n";
    out.bad_samples = counts.invalid;
    return image;
}

// -o (a file, /dev/null, or - with --format) and --crop, checked before anything renders.
void check_output(const RenderCommand& c, const Scene& scene) {
    if (c.output == "-") {
        if (c.stats) throw UserError("--stats: prints on standard output, which -o - holds for the image");
        check_stdout_image(c.format, c.image);
    } else {
        if (!c.format.empty()) throw UserError("--format: applies to -o - only (a file's extension names its format)");
        check_output_path(c.output, c.image);
    }
    Crop crop;
    if (parse_crop(c.crop, crop)) check_crop(crop, scene.camera.width, scene.camera.height);
}

int run(const RenderCommand& c) {
    if (!c.build_kernels.empty()) return build_kernels_only(c);
    Outcome out;
    const Scene scene = interrupt_guard(c).run("loading the scene", [&] { return load_scene_for(c.scene, &out.load, &out.parse); });
    check_output(c, scene);  // before the render, not after it
    Image image = c.engine == "reference" ? render_with_reference(c, scene, out) : render_with_kernels(c, scene, out);
    if (nothing_rendered(out)) {
        interrupt_guard(c).say_nothing_rendered("as the render began");
        return 130;
    }
    Crop crop;
    if (parse_crop(c.crop, crop)) image = crop_image(image, crop);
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
    if (c.stats) print_stats(out, scene);
    return out.cancelled ? 130 : 0;
}

}  // namespace

void add_render_command(CLI::App& app) {
    auto c = std::make_shared<RenderCommand>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene to an image");
    add_scene_options(*cmd, c->scene);
    cmd->add_option("-o,--output", c->output, "Output image: .png (8-bit sRGB) or .exr (linear float); /dev/null writes nothing")
        ->capture_default_str();
    cmd->add_option("--format", c->format, "With -o -: the format on standard output (png, exr, or another image extension)");
    cmd->add_option("--crop", c->crop, "Keep the pixels [X0,X1)x[Y0,Y1) of the full frame")
        ->check(CLI::Validator(check_crop_text, "X0,Y0,X1,Y1"));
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
