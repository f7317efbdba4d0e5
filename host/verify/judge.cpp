#include "verify/judge.h"

#include "reference/reference.h"
#include "scene/features.h"
#include "verify/sample_floors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

namespace luz {

namespace {

// A seeded sample of n distinct pixel indices (all of them when n covers the image).
std::vector<std::size_t> sample_pixels(std::size_t total, std::size_t n, unsigned seed) {
    std::vector<std::size_t> all(total);
    std::iota(all.begin(), all.end(), 0);
    if (n == total) return all;
    std::mt19937_64 rng(seed);
    for (std::size_t i = 0; i < n; ++i) std::swap(all[i], all[i + rng() % (total - i)]);
    all.resize(n);
    return all;
}

}  // namespace

Judgement judge_kernel_image(const Scene& scene, const Image& image, std::uint64_t bad_samples, int pixels,
                             unsigned seed, double min_psnr, const ProbeOptions& probe_options) {
    Judgement j;
    j.min_psnr = min_psnr > 0 ? min_psnr : (analyse_features(scene).refraction ? 50.0 : 60.0);
    const int w = scene.camera.width, h = scene.camera.height;
    const std::size_t total = static_cast<std::size_t>(w) * h;
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(pixels, 1)), total);

    const auto t = std::chrono::steady_clock::now();
    const FragilityProbe probe(scene, probe_options);
    const ref::Renderer<double>& reference = probe.reference();
    ErrorAccumulator all, robust;
    for (std::size_t i : sample_pixels(total, n, seed)) {
        const int x = static_cast<int>(i % static_cast<std::size_t>(w)),
                  y = static_cast<int>(i / static_cast<std::size_t>(w));
        const Color r = reference.render_pixel(x, y);
        const float rf[3] = {static_cast<float>(r.r), static_cast<float>(r.g), static_cast<float>(r.b)};
        const float* k = image.pixel(x, y);
        all.add(x, y, k, rf);
        double e = 0;
        for (int ch = 0; ch < 3; ++ch) e = std::max(e, std::fabs(static_cast<double>(k[ch]) - rf[ch]));
        JudgedPixel pe{x, y, e, {k[0], k[1], k[2]}, {rf[0], rf[1], rf[2]}, probe.pixel(x, y)};
        if (pe.why.fragile()) {
            ++j.fragile;
        } else {
            robust.add(x, y, k, rf);
            if (!(e <= 1.0 / 255.0)) ++j.unexplained;  // NaN counts as unexplained
        }
        j.pixels.push_back(pe);
    }
    j.reference_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    j.sampled = n;
    j.all = all.result();
    j.robust = robust.result();
    std::sort(j.pixels.begin(), j.pixels.end(),
              [](const JudgedPixel& a, const JudgedPixel& b) { return a.error > b.error; });
    j.over = static_cast<std::size_t>(std::llround(j.all.fraction_over * static_cast<double>(n)));
    j.over_floor = share_floor_count(n);
    j.psnr_floor = psnr_floor(n);
    j.within_floors = static_cast<double>(j.over) <= j.over_floor && j.all.psnr >= j.psnr_floor;  // NaN PSNR fails
    j.probe_pass = j.all.non_finite == 0 && bad_samples == 0 && j.unexplained == 0 && j.robust.psnr >= j.min_psnr;
    j.pass = j.probe_pass && j.within_floors;
    return j;
}

}  // namespace luz
