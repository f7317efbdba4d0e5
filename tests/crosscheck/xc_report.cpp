// xc_report: the tables of docs/crosscheck.md, measured. For every catalogue scene (tests/util/
// scenes.h) it runs the image cross-check (tests/util/crosscheck.h: the kernels on the test
// device against ref::Renderer<double>, differences sorted into explained and unexplained) and
// renders ref::Renderer<float> too, and prints as Markdown:
//   1. kernels vs double reference: max abs, RMSE, PSNR, pixels over 1/255 and their causes;
//   2. the precision split: ref<float> vs ref<double> and the kernels built in double (where the
//      device has cl_khr_fp64) vs ref<double>, beside kernels vs ref<double>;
//   3. the ray counts: totals of both engines, the work-items whose counts differ and their causes,
//      and the share of work-items the fragility probe calls fragile (a seeded sample).
// Usage: xc_report [--scene SUBSTRING]... [--save]   (scripts/crosscheck-report.sh runs it)
//   --save writes the kernel, reference and difference images under LUZ_TEST_OUTPUT_DIR/xc_report/.
#include "reference/reference.h"
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/image_check.h"
#include "util/scenes.h"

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
    test::CrossCheck x;
    ErrorMetrics precision;       // ref<float> against ref<double>
    ErrorMetrics double_kernels;  // the kernels built in double (LUZ_REAL_IS_DOUBLE) against ref<double>
    bool has_double = false;
    double fragile_share = 0;
};

std::string psnr(double p) {
    char b[32];
    if (std::isinf(p)) return "inf";
    std::snprintf(b, sizeof b, "%.1f", p);
    return b;
}

std::string sci(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}

long long diff(std::uint64_t a, std::uint64_t b) { return static_cast<long long>(a) - static_cast<long long>(b); }

std::size_t over_count(const ErrorMetrics& m) {
    return static_cast<std::size_t>(std::llround(m.fraction_over * double(m.pixels)));
}

// The share of work-items with a fragile decision, over a seeded sample of n.
double fragile_share(const Scene& scene, int n) {
    const FragilityProbe probe(scene);
    const bool corners = scene.camera.sampling == PixelSampling::SpdCorners;
    const int sw = scene.camera.width + (corners ? 1 : 0), sh = scene.camera.height + (corners ? 1 : 0);
    std::uint64_t state = 12345;
    int fragile = 0;
    for (int i = 0; i < n; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const int x = static_cast<int>((state >> 33) % static_cast<std::uint64_t>(sw));
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const int y = static_cast<int>((state >> 33) % static_cast<std::uint64_t>(sh));
        if (probe.work_item(x, y).fragile()) ++fragile;
    }
    return double(fragile) / n;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> filters;
    bool save = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--scene") && i + 1 < argc)
            filters.push_back(argv[++i]);
        else if (!std::strcmp(argv[i], "--save"))
            save = true;
        else {
            std::fprintf(stderr, "usage: xc_report [--scene SUBSTRING]... [--save]\n");
            return 1;
        }
    }
    const Context& ctx = test::test_device();
    std::vector<Row> rows;
    for (const test::CatalogueScene& cs : test::catalogue()) {
        bool wanted = filters.empty();
        for (const std::string& f : filters) wanted |= cs.name.find(f) != std::string::npos;
        if (!wanted) continue;
        const Scene scene = test::load_catalogue_scene(cs);
        Row row;
        row.name = cs.name;
        row.w = scene.camera.width;
        row.h = scene.camera.height;
        row.x = test::cross_check(ctx, scene, test::test_settings());
        const ref::Renderer<float> rf(scene);
        const Image fi = rf.render();
        row.precision = compare_images(fi, row.x.reference);
        if (ctx.device_info().fp64) {
            RenderSettings d = test::test_settings();
            d.kernel.double_precision = true;
            KernelRenderer dk(ctx, scene, d);
            row.double_kernels = compare_images(dk.render(), row.x.reference);
            row.has_double = true;
        }
        row.fragile_share = fragile_share(scene, 20000);
        if (save) {
            const std::string stem = test::identifier(cs.name);
            std::fprintf(stderr, "%s\n",
                         test::save_comparison("xc_report", stem, row.x.kernel, row.x.reference).c_str());
            test::save_comparison("xc_report", stem + ".float", fi, row.x.reference);
        }
        std::fprintf(stderr, "%s: %s\n", cs.name.c_str(), row.x.metrics.summary().c_str());
        rows.push_back(std::move(row));
    }

    std::printf("Device: %s (%s, driver %s)\n\n", ctx.device_info().name.c_str(),
                ctx.device_info().platform_name.c_str(), ctx.device_info().driver_version.c_str());
    std::printf("### Images: kernels against ref::Renderer<double>\n\n");
    std::printf(
        "| scene | size | max abs | RMSE | PSNR dB | pixels > 1/255 | their causes | unexplained "
        "|\n|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows)
        std::printf("| %s | %dx%d | %.3g | %.3g | %s | %zu (%.3f %%) | %s | %zu |\n", r.name.c_str(), r.w, r.h,
                    r.x.metrics.max_abs, r.x.metrics.rmse, psnr(r.x.metrics.psnr).c_str(), r.x.over,
                    100.0 * r.x.metrics.fraction_over, test::format_causes(r.x.over_causes).c_str(),
                    r.x.unexplained_pixels.size());
    std::printf("\n### Precision: how much of the error is float\n\n");
    std::printf(
        "| scene | kernels RMSE | kernels PSNR dB | kernels px > 1/255 | ref<float> RMSE | ref<float> PSNR dB | "
        "ref<float> px > 1/255 | double kernels RMSE | double kernels PSNR dB | double kernels px > 1/255 |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows)
        std::printf("| %s | %.3g | %s | %zu | %.3g | %s | %zu | %s | %s | %s |\n", r.name.c_str(), r.x.metrics.rmse,
                    psnr(r.x.metrics.psnr).c_str(), r.x.over, r.precision.rmse, psnr(r.precision.psnr).c_str(),
                    over_count(r.precision), r.has_double ? sci(r.double_kernels.rmse).c_str() : "-",
                    r.has_double ? psnr(r.double_kernels.psnr).c_str() : "-",
                    r.has_double ? std::to_string(over_count(r.double_kernels)).c_str() : "-");
    std::printf("\n### Ray counts: kernels against the reference\n\n");
    std::printf(
        "| scene | eye | eye_hit (k−r) | shadow (k−r) | reflected (k−r) | refracted (k−r) | work-items that differ | "
        "their causes | unexplained | fragile work-items |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
        const RayCounts& k = r.x.stats.rays;
        const ref::RayCounts& f = r.x.ref_totals;
        std::printf(
            "| %s | %llu | %llu (%+lld) | %llu (%+lld) | %llu (%+lld) | %llu (%+lld) | %zu | %s | %zu | %.2f %% |\n",
            r.name.c_str(), static_cast<unsigned long long>(k.eye), static_cast<unsigned long long>(k.eye_hit),
            diff(k.eye_hit, f.eye_hit), static_cast<unsigned long long>(k.shadow), diff(k.shadow, f.shadow),
            static_cast<unsigned long long>(k.reflected), diff(k.reflected, f.reflected),
            static_cast<unsigned long long>(k.refracted), diff(k.refracted, f.refracted), r.x.differing_items,
            test::format_causes(r.x.count_causes).c_str(), r.x.unexplained_counts.size(), 100.0 * r.fragile_share);
    }
    std::printf(
        "\n### Time (2 cores, this device)\n\n| scene | kernels render s | reference render s |\n|---|---|---|\n");
    for (const Row& r : rows)
        std::printf("| %s | %.2f | %.2f |\n", r.name.c_str(), r.x.kernel_seconds, r.x.reference_seconds);
    return 0;
}
