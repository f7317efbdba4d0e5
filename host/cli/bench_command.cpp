// luz bench [--device SPEC] [--json] [--quick] [--size N] [--repeat R]: the standard scenes
// (bench_scenes.h) rendered on each device chosen, one device at a time, each image judged as
// `luz verify` judges one (verify/judge.h) before its speed counts; per device a score, the
// geometric mean of the validated scenes' Mrays/s, with each scene's PSNR and max abs error
// beside it. What LuxMark is for LuxCore: one command to compare devices and drivers.
//
// Each scene is rendered once to warm the device, then `repeat` times; its Mrays/s is its rays
// (the same every time: checked) over the fastest render (the render alone, as --stats counts
// it: not the load, the BVH or the kernel build).
#include "cli/bench_scenes.h"
#include "cli/commands.h"

#include "cl/context.h"
#include "cl/device.h"
#include "render/renderer.h"
#include "util/error.h"
#include "verify/judge.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace luz::cli {

namespace {

constexpr int kQuickSize = 64;       // --quick: the tests' size
constexpr int kStandardSize = 512;   // the SPD size; seconds a device on a 2-core CPU with the kernels cached
constexpr int kVerifyPixels = 1000;  // luz verify's default sample

struct BenchCommand {
    std::string device;
    bool json = false, quick = false, no_cache = false, quiet = false;
    int size = 0;    // 0: kStandardSize, or kQuickSize with --quick
    int repeat = 0;  // 0: 3, or 1 with --quick
};

struct SceneResult {
    BenchScene scene;
    RayCounts rays;
    double seconds = 0;  // the fastest render
    double mrays = 0;
    Judgement verdict;
};

struct DeviceResult {
    DeviceInfo device;
    std::vector<SceneResult> scenes;
    std::size_t validated = 0;
    double score = 0;  // geometric mean of the validated scenes' Mrays/s; 0 when none
};

bool same(const RayCounts& a, const RayCounts& b) {
    return a.eye == b.eye && a.eye_hit == b.eye_hit && a.shadow == b.shadow && a.reflected == b.reflected &&
           a.refracted == b.refracted;
}

SceneResult run_scene(const Context& ctx, const BenchScene& b, const BenchCommand& c, int size, int repeat) {
    SceneResult r;
    r.scene = b;
    const Scene scene = load_bench_scene(b, size);
    RenderSettings settings;
    settings.kernel.render_only = true;  // as luz render and luz verify build them
    settings.cache.enabled = !c.no_cache;
    KernelRenderer renderer(ctx, scene, settings);  // the scene's own kernels, built or cached
    KernelRenderStats stats;
    Image image = renderer.render(&stats);  // the warm-up render
    r.rays = stats.rays;
    r.seconds = stats.render_seconds;
    for (int i = 0; i < repeat; ++i) {
        KernelRenderStats again;
        image = renderer.render(&again);
        if (!same(again.rays, r.rays))
            throw InternalError("luz bench: " + b.name + " traced different rays on two renders on " + ctx.device_info().name);
        r.seconds = i == 0 ? again.render_seconds : std::min(r.seconds, again.render_seconds);
    }
    r.mrays = r.seconds > 0 ? static_cast<double>(r.rays.total()) / r.seconds / 1e6 : 0.0;
    r.verdict = judge_kernel_image(scene, image, stats.bad_samples, kVerifyPixels, 1, 0.0);
    return r;
}

void print_table(const std::vector<DeviceResult>& results, int size, int repeat) {
    std::printf("luz bench: %zu scenes at %dx%d, the fastest of %d renders each, every image judged as luz verify judges it\n",
                bench_scenes(size).size(), size, size, repeat);
    for (const DeviceResult& d : results) {
        std::printf("\ndevice %u: %s (%s, driver %s)\n", d.device.index, d.device.name.c_str(), d.device.platform_name.c_str(),
                    d.device.driver_version.c_str());
        std::printf("  %-8s %12s %10s %9s %9s %9s  %s\n", "scene", "rays", "seconds", "Mrays/s", "PSNR dB", "max abs", "verify");
        for (const SceneResult& s : d.scenes)
            std::printf("  %-8s %12llu %10.4f %9.2f %9.1f %9.3g  %s\n", s.scene.name.c_str(),
                        static_cast<unsigned long long>(s.rays.total()), s.seconds, s.mrays, s.verdict.all.psnr, s.verdict.all.max_abs,
                        s.verdict.pass ? "PASS" : "FAIL (not counted)");
        std::printf("  score: %.2f Mrays/s (geometric mean of %zu of %zu scenes validated)\n", d.score, d.validated, d.scenes.size());
    }
}

void print_json(const std::vector<DeviceResult>& results, int size, int repeat) {
    nlohmann::ordered_json j;
    j["size"] = {size, size};
    j["repeat"] = repeat;
    j["verify_pixels"] = kVerifyPixels;
    nlohmann::ordered_json devices = nlohmann::ordered_json::array();
    for (const DeviceResult& d : results) {
        nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
        for (const SceneResult& s : d.scenes)
            scenes.push_back({{"name", s.scene.name},
                              {"file", s.scene.file},
                              {"render_command", "luz render " + s.scene.command},
                              {"rays", {{"eye", s.rays.eye}, {"eye_hit", s.rays.eye_hit}, {"shadow", s.rays.shadow},
                                        {"reflected", s.rays.reflected}, {"refracted", s.rays.refracted}, {"total", s.rays.total()}}},
                              {"seconds", s.seconds},
                              {"mrays_per_s", s.mrays},
                              {"pass", s.verdict.pass},
                              {"psnr", s.verdict.all.psnr},
                              {"max_abs", s.verdict.all.max_abs},
                              {"unexplained", s.verdict.unexplained}});
        devices.push_back({{"index", d.device.index},
                           {"name", d.device.name},
                           {"platform", d.device.platform_name},
                           {"driver", d.device.driver_version},
                           {"scenes", scenes},
                           {"validated", d.validated},
                           {"score", d.score}});
    }
    j["devices"] = devices;
    std::cout << j.dump(2) << std::endl;
}

int run(const BenchCommand& c) {
    const int size = c.size > 0 ? c.size : c.quick ? kQuickSize : kStandardSize;
    const int repeat = c.repeat > 0 ? c.repeat : c.quick ? 1 : 3;
    const std::vector<DeviceInfo> chosen = choose_devices(c.device.empty() ? "all" : c.device);
    std::vector<DeviceResult> results;
    bool all_pass = true;
    for (const DeviceInfo& d : chosen) {
        DeviceResult dr;
        dr.device = d;
        const Context ctx(d);
        double log_sum = 0;
        for (const BenchScene& b : bench_scenes(size)) {
            if (!c.quiet) std::cerr << "luz bench: " << b.name << " on " << d.name << " ...\n";
            SceneResult s = run_scene(ctx, b, c, size, repeat);
            if (s.verdict.pass && s.mrays > 0) {
                ++dr.validated;
                log_sum += std::log(s.mrays);
            }
            all_pass = all_pass && s.verdict.pass;
            dr.scenes.push_back(std::move(s));
        }
        dr.score = dr.validated ? std::exp(log_sum / static_cast<double>(dr.validated)) : 0.0;
        results.push_back(std::move(dr));
    }
    if (c.json)
        print_json(results, size, repeat);
    else
        print_table(results, size, repeat);
    return all_pass ? 0 : 3;
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto c = std::make_shared<BenchCommand>();
    CLI::App* cmd = app.add_subcommand(
        "bench",
        "Benchmark devices: the embedded standard scenes (SPD balls_s3, teapot_s3, tetra_s4 with the SPD profile, the Cornell "
        "box mesh) at 512x512, each the fastest of 3 renders after a warm-up, each image checked as luz verify checks one; "
        "a score per device, the geometric mean of its validated Mrays/s. Some seconds a device on a 2-core CPU once the "
        "kernels are cached; the first run on a device builds them (10-20 s a scene on PoCL, under a minute in all); "
        "--quick: 64x64, one render");
    cmd->add_option("--device", c->device, "Devices: an index, a name substring, cpu, gpu, a comma-separated list, or all (default)");
    cmd->add_flag("--json", c->json, "One JSON document on stdout instead of the table");
    cmd->add_flag("--quick", c->quick, "64x64 and one render a scene (a smoke test, not a measurement)");
    cmd->add_option("--size", c->size, "Image edge in pixels (default 512; 64 with --quick)")->check(CLI::Range(8, 4096));
    cmd->add_option("--repeat", c->repeat, "Timed renders a scene, after one warm-up (default 3; 1 with --quick)")
        ->check(CLI::Range(1, 100));
    cmd->add_flag("--no-cache", c->no_cache, "Build the kernels from source, bypassing the binary cache");
    cmd->add_flag("-q,--quiet", c->quiet, "Nothing on stderr but errors");
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
