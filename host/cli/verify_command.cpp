// luz verify [SCENE] [--device SPEC] [--pixels N]: renders with the kernels on the chosen device,
// re-renders a seeded random sample of pixels with the double-precision reference, and judges
// the difference: a one-command check of an OpenCL driver (or of a change to the kernels).
//
// The verdict (docs/crosscheck.md, "luz verify"): a float kernel legitimately differs from the
// double reference where a decision of the pixel's ray tree lies within float rounding of its
// boundary (a silhouette, an edge, a shadow edge, the total-internal-reflection boundary: the
// fragility probe finds these). So verify FAILS when a sampled pixel over 1/255 has no such
// decision (an unexplained difference), or when the PSNR over the non-fragile sampled pixels
// misses 60 dB (50 dB with refraction); a sample PSNR alone failed correct kernels on seeds
// where one legitimately flipped edge pixel was drawn. Under the excuses, two floors nothing
// excuses (verify/sample_floors.h): the share of sampled pixels over 1/255, explained or not,
// and the PSNR over all of them.
#include "cli/commands.h"
#include "cli/first_render.h"
#include "cli/scene_options.h"

#include "luz/luz.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

namespace luz::cli {

namespace {

struct VerifyCommand {
    SceneOptions scene;
    int pixels = 1000;
    unsigned seed = 1;
    double min_psnr = 0.0;  // 0: 60 dB, or 50 dB when the scene refracts
    int worst = 5;
    bool universal = false;
};

void print_report(const api::Scene& scene, const api::PreparedDevice& device, const api::Stats& stats,
                  const api::VerifyResult& v) {
    const std::size_t n = v.sampled;
    // A bug that changes a fraction f of the pixels escapes a sample of n with probability
    // (1 − f)^n: the smallest f caught 99 % of the time.
    const double caught = 1.0 - std::pow(0.01, 1.0 / static_cast<double>(n));
    std::cout << "scene: " << scene.source() << " (" << scene.width() << "x" << scene.height() << ")\n";
    std::cout << "device: " << device.name << " (" << device.platform << ", driver " << device.driver << ")\n";
    std::cout << "kernels: " << stats.render_seconds << " s; reference: " << n << " pixels in " << v.reference_seconds
              << " s\n";
    std::printf("max abs error: %.3g at (%d, %d)\n", v.max_abs, v.worst_x, v.worst_y);
    std::printf(
        "RMSE: %.3g  PSNR: %.1f dB over the sample (floor %.1f dB); %.1f dB over its %zu non-fragile pixels (threshold "
        "%.0f dB)\n",
        v.rmse, v.psnr, v.psnr_floor, v.robust_psnr, n - v.fragile, v.min_psnr);
    std::printf(
        "pixels over 1/255: %.2f%% (%zu, floor %.2f%%, explained or not); fragile (a decision within float rounding of "
        "its "
        "boundary): %zu; over 1/255 and not fragile: %zu (must be 0)\n",
        100.0 * v.fraction_over, v.over, 100.0 * v.over_floor / static_cast<double>(n), v.fragile, v.unexplained);
    // The probe's verdict on its own, so that a FAIL by the floors alone says what they caught.
    std::printf("the fragility probe alone: %s\n", v.probe_pass ? "PASS (every pixel over 1/255 explained)" : "FAIL");
    if (!v.within_floors)
        std::printf("over a floor no fragile decision excuses: %s\n",
                    static_cast<double>(v.over) > v.over_floor
                        ? "too many pixels differ for float rounding to explain"
                        : "the sample's PSNR is under what legitimately flipped pixels can cost");
    if (v.non_finite || v.bad_samples)
        std::printf("non-finite: %zu sampled pixels, %llu kernel samples\n", v.non_finite,
                    static_cast<unsigned long long>(v.bad_samples));
    std::printf("worst pixels (kernel vs reference):\n");
    for (const api::VerifyPixel& e : v.worst)
        std::printf("  (%d, %d) error %.3g: kernel %.5f %.5f %.5f, reference %.5f %.5f %.5f%s%s\n", e.x, e.y, e.error,
                    e.kernel[0], e.kernel[1], e.kernel[2], e.reference[0], e.reference[1], e.reference[2],
                    e.fragile ? " — fragile: " : (e.error > 1.0 / 255.0 ? " — UNEXPLAINED" : ""),
                    e.fragile ? (e.cause + ", " + e.detail).c_str() : "");
    std::printf(
        "a bug changing more than %.2f%% of the pixels fails this check 99%% of the time (--pixels raises it)\n",
        100.0 * caught);
    std::cout << (v.pass ? "PASS" : "FAIL") << '\n';
}

// --verbose: what the kernels being judged were built for and from, on stderr (as luz render --verbose).
void print_preparation(const api::Preparation& p) {
    for (const std::string& line : p.features) std::cerr << "features: " << line << '\n';
    std::cerr << "bvh: " << p.bvh_primitives << " primitives, " << p.bvh_nodes << " nodes, " << p.bvh_leaves
              << " leaves, depth " << p.bvh_depth << ", SAH cost " << p.bvh_sah_cost << ", " << p.bvh_seconds << " s\n";
    std::cerr << "build options: " << p.build_options << '\n';
    for (const api::PreparedDevice& d : p.devices)
        std::cerr << "program: the " << d.kernel << " kernel, "
                  << (d.from_cache ? "from the binary cache " + d.cache_file : "built from source") << ", "
                  << d.build_seconds << " s\n";
}

int run(const VerifyCommand& c) {
    double load_seconds = 0;
    const api::Scene scene = load_scene_for(c.scene, &load_seconds);
    // One device, named by its index for the Renderer: a list is refused as before.
    const api::Device device = api::choose_device(c.scene.device);
    api::Settings settings;
    settings.device = std::to_string(device.index);
    settings.kernel.universal = c.universal;
    settings.use_cache = !c.scene.no_cache;
    settings.progress_bar = !c.scene.quiet;
    settings.before_build =
        cold_start(c.universal, false, c.scene.quiet).before_build;  // verify judges the kernels it names
    const api::Renderer renderer(scene, settings);
    // What the program build has to say (a sphere float or double cannot place, a corrupt cache
    // entry), as luz render says it.
    const api::PreparedDevice& prepared = renderer.preparation().devices.front();
    for (const std::string& w : prepared.warnings)
        if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    if (c.scene.verbose) print_preparation(renderer.preparation());
    api::VerifyOptions options;
    options.pixels = c.pixels;
    options.seed = c.seed;
    options.min_psnr = c.min_psnr;
    options.worst = std::max(0, c.worst);
    api::Stats stats;
    const api::VerifyResult v = api::verify(renderer, options, &stats);
    print_report(scene, prepared, stats, v);
    return v.pass ? 0 : 3;
}

}  // namespace

void add_verify_command(CLI::App& app) {
    auto c = std::make_shared<VerifyCommand>();
    CLI::App* cmd =
        app.add_subcommand("verify", "Check the kernels on a device against the double-precision reference");
    cmd->footer(
        "\nPrints the metrics, the worst pixels and PASS or FAIL; exit code 0 on PASS, 3 on FAIL "
        "(docs/crosscheck.md, \"luz verify\", says how it judges).");
    add_scene_options(*cmd, c->scene);
    cmd->add_option("--pixels", c->pixels, "Pixels re-rendered by the reference (seeded random sample)")
        ->check(CLI::Range(1, 1 << 26))
        ->capture_default_str();
    cmd->add_option("--seed", c->seed, "Seed of the pixel sample")->capture_default_str();
    cmd->add_option("--min-psnr", c->min_psnr, "PSNR threshold in dB (default 60, or 50 when the scene refracts)")
        ->check([](const std::string& s) {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);  // NaN fails v > 0
            return end != s.c_str() && *end == '\0' && v > 0 ? std::string()
                                                             : "must be a positive number of dB, not " + s;
        });
    cmd->add_option("--worst", c->worst, "How many of the worst pixels to list")->capture_default_str();
    cmd->add_flag("--universal", c->universal, "Verify the universal kernel (what renders a new feature set at first)");
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
