// luz bench [--device SPEC] [--json] [--quick] [--size N] [--repeat R]: luz::api::bench
// (include/luz/bench.h) printed as a table or JSON. The standard scenes rendered on each device
// chosen, one device at a time, each image judged as `luz verify` judges one before its speed
// counts; per device a score, the geometric mean of the validated scenes' Mrays/s, with each
// scene's PSNR and max abs error beside it. What LuxMark is for LuxCore: one command to compare
// devices and drivers.
#include "cli/commands.h"

#include "luz/luz.h"

#include <nlohmann/json.hpp>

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

void print_table(const std::vector<api::BenchDevice>& results, int size, int repeat) {
    std::printf(
        "luz bench: %zu scenes at %dx%d, the fastest of %d renders each, every image judged as luz verify judges it\n",
        api::bench_scenes(size).size(), size, size, repeat);
    for (const api::BenchDevice& d : results) {
        std::printf("\ndevice %u: %s (%s, driver %s)\n", d.device.index, d.device.name.c_str(),
                    d.device.platform.c_str(), d.device.driver.c_str());
        std::printf("  %-8s %12s %10s %9s %9s %9s  %s\n", "scene", "rays", "seconds", "Mrays/s", "PSNR dB", "max abs",
                    "verify");
        for (const api::BenchSceneResult& s : d.scenes)
            std::printf("  %-8s %12llu %10.4f %9.2f %9.1f %9.3g  %s\n", s.scene.name.c_str(),
                        static_cast<unsigned long long>(s.stats.total()), s.seconds, s.mrays_per_s, s.verdict.psnr,
                        s.verdict.max_abs, s.verdict.pass ? "PASS" : "FAIL (not counted)");
        std::printf("  score: %.2f Mrays/s (geometric mean of %zu of %zu scenes validated)\n", d.score, d.validated,
                    d.scenes.size());
    }
}

void print_json(const std::vector<api::BenchDevice>& results, int size, int repeat) {
    nlohmann::ordered_json j;
    j["size"] = {size, size};
    j["repeat"] = repeat;
    j["verify_pixels"] = kVerifyPixels;
    nlohmann::ordered_json devices = nlohmann::ordered_json::array();
    for (const api::BenchDevice& d : results) {
        nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
        for (const api::BenchSceneResult& s : d.scenes) {
            const api::Stats& r = s.stats;
            scenes.push_back({{"name", s.scene.name},
                              {"file", s.scene.file},
                              {"render_command", "luz render " + s.scene.command},
                              {"rays",
                               {{"eye", r.eye},
                                {"eye_hit", r.eye_hit},
                                {"shadow", r.shadow},
                                {"reflected", r.reflected},
                                {"refracted", r.refracted},
                                {"total", r.total()}}},
                              {"seconds", s.seconds},
                              {"mrays_per_s", s.mrays_per_s},
                              {"pass", s.verdict.pass},
                              {"psnr", s.verdict.psnr},
                              {"max_abs", s.verdict.max_abs},
                              {"unexplained", s.verdict.unexplained}});
        }
        devices.push_back({{"index", d.device.index},
                           {"name", d.device.name},
                           {"platform", d.device.platform},
                           {"driver", d.device.driver},
                           {"scenes", scenes},
                           {"validated", d.validated},
                           {"score", d.score}});
    }
    j["devices"] = devices;
    std::cout << j.dump(2) << std::endl;
}

int run(const BenchCommand& c) {
    api::BenchOptions o;
    o.size = c.size > 0 ? c.size : c.quick ? kQuickSize : kStandardSize;
    o.repeat = c.repeat > 0 ? c.repeat : c.quick ? 1 : 3;
    o.device = c.device.empty() ? "all" : c.device;
    o.verify_pixels = kVerifyPixels;
    o.use_cache = !c.no_cache;
    if (!c.quiet)
        o.on_scene = [](const api::BenchScene& b, const api::Device& d) {
            std::cerr << "luz bench: " << b.name << " on " << d.name << " ...\n";
        };
    const std::vector<api::BenchDevice> results = api::bench(o);
    bool all_pass = true;
    for (const api::BenchDevice& d : results)
        for (const api::BenchSceneResult& s : d.scenes) all_pass = all_pass && s.verdict.pass;
    if (c.json)
        print_json(results, o.size, o.repeat);
    else
        print_table(results, o.size, o.repeat);
    return all_pass ? 0 : 3;
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto c = std::make_shared<BenchCommand>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Benchmark devices: Mrays/s on the embedded standard scenes, each image verified, a score per device");
    cmd->footer(
        "\nThe embedded standard scenes (SPD balls_s3, teapot_s3, tetra_s4 with the SPD profile, the Cornell box mesh) "
        "at "
        "512x512, each the fastest of 3 renders after a warm-up, each image checked as luz verify checks one; a score "
        "per "
        "device, the geometric mean of its validated Mrays/s. Some seconds a device on a 2-core CPU once the kernels "
        "are "
        "cached; the first run on a device builds them (10-20 s a scene on PoCL, under a minute in all); --quick: "
        "64x64, "
        "one render. Exit code 3 when an image fails its check (it is not counted).");
    cmd->add_option("--device", c->device,
                    "Devices: an index, a name substring, cpu, gpu, a comma-separated list, or all (default)");
    cmd->add_flag("--json", c->json, "One JSON document on stdout instead of the table");
    cmd->add_flag("--quick", c->quick, "64x64 and one render a scene (a smoke test, not a measurement)");
    cmd->add_option("--size", c->size, "Image edge in pixels (default 512; 64 with --quick)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--repeat", c->repeat, "Timed renders a scene, after one warm-up (default 3; 1 with --quick)")
        ->check(CLI::Range(1, 100));
    cmd->add_flag("--no-cache", c->no_cache, "Build the kernels from source, bypassing the binary cache");
    cmd->add_flag("-q,--quiet", c->quiet, "Nothing on stderr but errors");
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
