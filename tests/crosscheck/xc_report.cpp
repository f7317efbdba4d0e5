// xc_report: the tables of docs/crosscheck.md, measured. For every catalogue scene (tests/util/
// scenes.h) it renders with the kernels (on the test device) and with ref::Renderer<double> and
// ref::Renderer<float>, and prints, as Markdown:
//   1. kernels vs double reference: max abs, RMSE, PSNR, pixels over 1/255;
//   2. the precision split: ref<float> vs ref<double> beside kernels vs ref<double>;
//   3. the ray counts of both engines and their differences.
// Usage: xc_report [--scene SUBSTRING]... [--threads N] [--save]
//   --save writes the kernel, reference and difference images under LUZ_TEST_OUTPUT_DIR/xc_report/.   (scripts/crosscheck-report.sh runs it)
#include "reference/reference.h"
#include "util/device.h"
#include "util/image_check.h"
#include "util/scenes.h"

#include "image/metrics.h"
#include "render/renderer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace luz;

struct Row {
    std::string name;
    int w = 0, h = 0;
    ErrorMetrics kernel, precision;
    RayCounts k;
    ref::RayCounts r;
    std::uint64_t bad = 0, invalid = 0;
    double kernel_s = 0, ref_s = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

long long diff(std::uint64_t a, std::uint64_t b) { return static_cast<long long>(a) - static_cast<long long>(b); }

std::string psnr(double p) {
    char b[32];
    if (std::isinf(p)) return "inf";
    std::snprintf(b, sizeof b, "%.1f", p);
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> filters;
    int threads = 0;
    bool save = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--scene") && i + 1 < argc) filters.push_back(argv[++i]);
        else if (!std::strcmp(argv[i], "--save")) save = true;
        else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "usage: xc_report [--scene SUBSTRING]... [--threads N]\n");
            return 1;
        }
    }
    std::vector<Row> rows;
    const Context& ctx = test::test_device();
    for (const test::CatalogueScene& cs : test::catalogue()) {
        bool wanted = filters.empty();
        for (const std::string& f : filters) wanted |= cs.name.find(f) != std::string::npos;
        if (!wanted) continue;
        const Scene scene = test::load_catalogue_scene(cs);
        Row row;
        row.name = cs.name;
        row.w = scene.camera.width;
        row.h = scene.camera.height;
        KernelRenderer kr(ctx, scene, test::test_settings());
        KernelRenderStats ks;
        auto t = std::chrono::steady_clock::now();
        const Image ki = kr.render(&ks);
        row.kernel_s = seconds_since(t);
        t = std::chrono::steady_clock::now();
        const ref::Renderer<double> rd(scene);
        const Image ri = rd.render(&row.r, threads);
        row.ref_s = seconds_since(t);
        const ref::Renderer<float> rf(scene);
        const Image fi = rf.render(nullptr, threads);
        row.kernel = compare_images(ki, ri);
        if (save) {
            const std::string stem = test::identifier(cs.name);
            std::fprintf(stderr, "%s\n", test::save_comparison("xc_report", stem, ki, ri).c_str());
            test::save_comparison("xc_report", stem + ".float", fi, ri);
        }
        row.precision = compare_images(fi, ri);
        row.k = ks.rays;
        row.bad = ks.bad_samples;
        row.invalid = row.r.invalid;
        if (test::non_finite_values(ki) || test::non_finite_values(ri)) row.bad += 1000000000;
        std::fprintf(stderr, "%s: %s\n", cs.name.c_str(), row.kernel.summary().c_str());
        rows.push_back(row);
    }

    std::printf("Device: %s (%s, driver %s)\n\n", ctx.device_info().name.c_str(), ctx.device_info().platform_name.c_str(),
                ctx.device_info().driver_version.c_str());
    std::printf("| scene | size | max abs | RMSE | PSNR dB | px > 1/255 | ref<float> max abs | ref<float> RMSE | ref<float> PSNR dB | ref<float> px > 1/255 |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows)
        std::printf("| %s | %dx%d | %.3g | %.3g | %s | %.3f %% (%zu) | %.3g | %.3g | %s | %.3f %% (%zu) |\n", r.name.c_str(), r.w, r.h,
                    r.kernel.max_abs, r.kernel.rmse, psnr(r.kernel.psnr).c_str(), 100 * r.kernel.fraction_over,
                    static_cast<std::size_t>(std::llround(r.kernel.fraction_over * double(r.kernel.pixels))), r.precision.max_abs,
                    r.precision.rmse, psnr(r.precision.psnr).c_str(), 100 * r.precision.fraction_over,
                    static_cast<std::size_t>(std::llround(r.precision.fraction_over * double(r.precision.pixels))));
    std::printf("\n| scene | eye | eye_hit (k−r) | shadow (k−r) | reflected (k−r) | refracted (k−r) | bad/invalid | kernel s | ref s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows)
        std::printf("| %s | %llu | %llu (%+lld) | %llu (%+lld) | %llu (%+lld) | %llu (%+lld) | %llu/%llu | %.2f | %.2f |\n", r.name.c_str(),
                    static_cast<unsigned long long>(r.k.eye), static_cast<unsigned long long>(r.k.eye_hit), diff(r.k.eye_hit, r.r.eye_hit),
                    static_cast<unsigned long long>(r.k.shadow), diff(r.k.shadow, r.r.shadow),
                    static_cast<unsigned long long>(r.k.reflected), diff(r.k.reflected, r.r.reflected),
                    static_cast<unsigned long long>(r.k.refracted), diff(r.k.refracted, r.r.refracted),
                    static_cast<unsigned long long>(r.bad), static_cast<unsigned long long>(r.invalid), r.kernel_s, r.ref_s);
    return 0;
}
