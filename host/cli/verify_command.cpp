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

#include "api/scene_impl.h"

#include "cl/context.h"
#include "cl/device.h"
#include "image/metrics.h"
#include "reference/reference.h"
#include "render/renderer.h"
#include "verify/judge.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>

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

int run(const VerifyCommand& c) {
    double load_seconds = 0;
    const api::Scene loaded = load_scene_for(c.scene, &load_seconds);
    const Scene& scene = loaded.impl().scene;
    Context ctx(choose_device(c.scene.device));
    RenderSettings settings;
    settings.kernel.render_only = true;
    settings.kernel.universal = c.universal;
    settings.cache.enabled = !c.scene.no_cache;
    settings.progress = !c.scene.quiet;
    settings.cold_start = cold_start(c.universal, false, c.scene.quiet);  // verify judges the kernels it names
    KernelRenderer renderer(ctx, scene, settings);
    // What the program build has to say (a sphere float or double cannot place, a corrupt cache
    // entry), as luz render says it.
    for (const std::string& w : renderer.program().build.warnings)
        if (!c.scene.quiet) std::cerr << "warning: " << w << '\n';
    KernelRenderStats stats;
    const Image image = renderer.render(&stats);

    const int w = scene.camera.width, h = scene.camera.height;
    const Judgement j = judge_kernel_image(scene, image, stats.bad_samples, c.pixels, c.seed, c.min_psnr);
    const std::size_t n = j.sampled, fragile = j.fragile, unexplained = j.unexplained;
    const ErrorMetrics &m = j.all, &mr = j.robust;
    const double min_psnr = j.min_psnr, reference_seconds = j.reference_seconds;
    const bool pass = j.pass;
    const std::vector<JudgedPixel>& errors = j.pixels;
    const std::size_t over = j.over;
    const double over_floor = j.over_floor, sample_psnr_floor = j.psnr_floor;
    const bool within_floors = j.within_floors;
    // A bug that changes a fraction f of the pixels escapes a sample of n with probability
    // (1 − f)^n: the smallest f caught 99 % of the time.
    const double caught = 1.0 - std::pow(0.01, 1.0 / static_cast<double>(n));
    std::cout << "scene: " << scene.source << " (" << w << "x" << h << ")\n";
    std::cout << "device: " << ctx.device_info().name << " (" << ctx.device_info().platform_name << ", driver "
              << ctx.device_info().driver_version << ")\n";
    std::cout << "kernels: " << stats.render_seconds << " s; reference: " << n << " pixels in " << reference_seconds << " s\n";
    std::printf("max abs error: %.3g at (%d, %d)\n", m.max_abs, m.worst_x, m.worst_y);
    std::printf("RMSE: %.3g  PSNR: %.1f dB over the sample (floor %.1f dB); %.1f dB over its %zu non-fragile pixels (threshold %.0f dB)\n",
                m.rmse, m.psnr, sample_psnr_floor, mr.psnr, n - fragile, min_psnr);
    std::printf("pixels over 1/255: %.2f%% (%zu, floor %.2f%%, explained or not); fragile (a decision within float rounding of its "
                "boundary): %zu; over 1/255 and not fragile: %zu (must be 0)\n",
                100.0 * m.fraction_over, over, 100.0 * over_floor / static_cast<double>(n), fragile, unexplained);
    if (!within_floors)
        std::printf("over a floor no fragile decision excuses: %s\n",
                    static_cast<double>(over) > over_floor ? "too many pixels differ for float rounding to explain"
                                                           : "the sample's PSNR is under what legitimately flipped pixels can cost");
    if (m.non_finite || stats.bad_samples)
        std::printf("non-finite: %zu sampled pixels, %llu kernel samples\n", m.non_finite,
                    static_cast<unsigned long long>(stats.bad_samples));
    std::printf("worst pixels (kernel vs reference):\n");
    for (int i = 0; i < c.worst && i < static_cast<int>(errors.size()); ++i) {
        const JudgedPixel& e = errors[static_cast<std::size_t>(i)];
        std::printf("  (%d, %d) error %.3g: kernel %.5f %.5f %.5f, reference %.5f %.5f %.5f%s%s\n", e.x, e.y, e.error, e.kernel[0],
                    e.kernel[1], e.kernel[2], e.reference[0], e.reference[1], e.reference[2],
                    e.why.fragile() ? " — fragile: " : (e.error > 1.0 / 255.0 ? " — UNEXPLAINED" : ""),
                    e.why.fragile() ? (std::string(cause_name(e.why.cause)) + ", " + e.why.detail).c_str() : "");
    }
    std::printf("a bug changing more than %.2f%% of the pixels fails this check 99%% of the time (--pixels raises it)\n",
                100.0 * caught);
    std::cout << (pass ? "PASS" : "FAIL") << '\n';
    return pass ? 0 : 3;
}

}  // namespace

void add_verify_command(CLI::App& app) {
    auto c = std::make_shared<VerifyCommand>();
    CLI::App* cmd = app.add_subcommand("verify", "Check the kernels on a device against the double-precision reference");
    add_scene_options(*cmd, c->scene);
    cmd->add_option("--pixels", c->pixels, "Pixels re-rendered by the reference (seeded random sample)")
        ->check(CLI::Range(1, 1 << 26))
        ->capture_default_str();
    cmd->add_option("--seed", c->seed, "Seed of the pixel sample")->capture_default_str();
    cmd->add_option("--min-psnr", c->min_psnr, "PSNR threshold in dB (default 60, or 50 when the scene refracts)")
        ->check([](const std::string& s) {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);  // NaN fails v > 0
            return end != s.c_str() && *end == '\0' && v > 0 ? std::string() : "must be a positive number of dB, not " + s;
        });
    cmd->add_option("--worst", c->worst, "How many of the worst pixels to list")->capture_default_str();
    cmd->add_flag("--universal", c->universal, "Verify the universal kernel (what renders a new feature set at first)");
    cmd->callback([c] { exit_code() = run(*c); });
}

}  // namespace luz::cli
