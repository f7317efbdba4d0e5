// xc_verify_study: data for the `luz verify` verdict (docs/crosscheck.md, "luz verify"). For every
// catalogue scene it renders the kernels and the reference once, then replays verify's seeded
// pixel sample (std::mt19937_64(seed), a partial Fisher-Yates shuffle, as verify_command.cpp
// does) for many seeds, and reports how often each candidate verdict passes:
//   current:   sample PSNR >= 60 dB (50 with refraction) and <= 1 % of the sample over 1/255;
//   trimmed:   the same PSNR over the sample without its worst 1 % of pixels, <= 1 % over;
//   explained: every sampled pixel over 1/255 is fragile (host/verify/fragility.h), and the PSNR
//              over the sample's other pixels meets the target.
// It does the same for kernels broken on purpose (tests/util/mutations.h), each on the scene
// where its bug shows: a good verdict passes every correct run and fails every broken one.
// Usage: xc_verify_study [--seeds S] [--pixels N] [--scene SUBSTRING]...
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/mutations.h"
#include "util/scenes.h"
#include "verify/fragility.h"

#include "scene/features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace luz;

// verify_command.cpp's sample of n distinct pixels.
std::vector<std::size_t> verify_sample(std::size_t total, std::size_t n, unsigned seed) {
    std::vector<std::size_t> all(total);
    std::iota(all.begin(), all.end(), 0);
    if (n >= total) return all;
    std::mt19937_64 rng(seed);
    for (std::size_t i = 0; i < n; ++i) std::swap(all[i], all[i + rng() % (total - i)]);
    all.resize(n);
    return all;
}

struct Verdicts {
    int runs = 0, current = 0, trimmed = 0, explained = 0;
    double min_psnr = 1e300, min_trimmed = 1e300, min_explained = 1e300;
    int max_over = 0, max_unexplained = 0;
};

double psnr_of(double sum_sq, std::size_t pixels) {
    if (pixels == 0) return INFINITY;
    const double mse = sum_sq / (3.0 * double(pixels));
    return mse > 0 ? 10 * std::log10(1 / mse) : INFINITY;
}

Verdicts study(const Image& k, const Image& r, const FragilityProbe& probe, double target, int seeds, std::size_t n) {
    Verdicts v;
    const std::size_t total = std::size_t(k.width) * std::size_t(k.height);
    std::vector<double> err(total), sq(total);
    for (std::size_t i = 0; i < total; ++i) {
        double e = 0, s = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = std::fabs(double(k.rgb[3 * i + c]) - double(r.rgb[3 * i + c]));
            e = std::max(e, std::isfinite(d) ? d : 1e30);
            s += d * d;
        }
        err[i] = e;
        sq[i] = s;
    }
    std::map<std::size_t, bool> fragile;  // memoised probe verdicts of pixels over 1/255
    auto is_fragile = [&](std::size_t i) {
        auto it = fragile.find(i);
        if (it != fragile.end()) return it->second;
        const bool f = probe.pixel(int(i % std::size_t(k.width)), int(i / std::size_t(k.width))).fragile();
        fragile[i] = f;
        return f;
    };
    for (int seed = 1; seed <= seeds; ++seed) {
        const std::vector<std::size_t> px = verify_sample(total, n, unsigned(seed));
        double sum = 0, sum_steady = 0;
        std::size_t over = 0, unexplained = 0, steady = 0;
        std::vector<double> sorted;
        for (std::size_t i : px) {
            sum += sq[i];
            sorted.push_back(sq[i]);
            const bool is_over = err[i] > 1.0 / 255;
            over += is_over;
            const bool f = is_over && is_fragile(i);
            if (is_over && !f) ++unexplained;
            if (!f) {
                sum_steady += sq[i];
                ++steady;
            }
        }
        std::sort(sorted.begin(), sorted.end());
        const std::size_t keep = px.size() - (px.size() + 99) / 100;
        const double trimmed_sum = std::accumulate(sorted.begin(), sorted.begin() + std::ptrdiff_t(keep), 0.0);
        const double p = psnr_of(sum, px.size()), pt = psnr_of(trimmed_sum, keep), pe = psnr_of(sum_steady, steady);
        const bool few_over = double(over) <= 0.01 * double(px.size());
        ++v.runs;
        v.current += p >= target && few_over;
        v.trimmed += pt >= target && few_over;
        v.explained += unexplained == 0 && pe >= target;
        v.min_psnr = std::min(v.min_psnr, p);
        v.min_trimmed = std::min(v.min_trimmed, pt);
        v.min_explained = std::min(v.min_explained, pe);
        v.max_over = std::max(v.max_over, int(over));
        v.max_unexplained = std::max(v.max_unexplained, int(unexplained));
    }
    return v;
}

void row(const std::string& what, const Verdicts& v) {
    auto pct = [&](int k) { return 100.0 * k / std::max(1, v.runs); };
    auto db = [](double p) {
        return p > 1e299 || std::isinf(p) ? std::string("inf")
                                          : std::to_string(p).substr(0, std::to_string(p).find('.') + 2);
    };
    std::printf("| %s | %.0f %% | %.0f %% | %.0f %% | %s | %s | %s | %d | %d |\n", what.c_str(), pct(v.current),
                pct(v.trimmed), pct(v.explained), db(v.min_psnr).c_str(), db(v.min_trimmed).c_str(),
                db(v.min_explained).c_str(), v.max_over, v.max_unexplained);
}

}  // namespace

int main(int argc, char** argv) {
    int seeds = 200;
    std::size_t n = 1000;
    std::vector<std::string> filters;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc)
            seeds = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--pixels") && i + 1 < argc)
            n = std::size_t(std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--scene") && i + 1 < argc)
            filters.push_back(argv[++i]);
        else {
            std::fprintf(stderr, "usage: xc_verify_study [--seeds S] [--pixels N] [--scene SUBSTRING]...\n");
            return 1;
        }
    }
    const Context& ctx = test::test_device();
    std::printf(
        "%d seeds of %zu pixels each. Columns: the share of runs each verdict passes; the lowest sample PSNR (dB) "
        "each\n"
        "computes; the most sampled pixels over 1/255, and the most of those that are not fragile.\n\n",
        seeds, n);
    std::printf(
        "| run | current | trimmed | explained | min PSNR | min trimmed PSNR | min PSNR (non-fragile) | max over | max "
        "unexplained |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const test::CatalogueScene& cs : test::catalogue()) {
        bool wanted = filters.empty();
        for (const std::string& f : filters) wanted |= cs.name.find(f) != std::string::npos;
        if (!wanted) continue;
        const Scene scene = test::load_catalogue_scene(cs);
        const double target = analyse_features(scene).refraction ? 50.0 : 60.0;
        const test::CrossCheck x = test::cross_check(ctx, scene, test::test_settings());
        const FragilityProbe probe(scene);
        row(cs.name, study(x.kernel, x.reference, probe, target, seeds, n));
        std::fflush(stdout);
        for (const test::Mutation& m : test::mutations()) {
            if (m.scene != cs.name) continue;
            setenv("LUZ_KERNEL_DIR", test::broken_kernels(m).c_str(), 1);
            KernelRenderer broken(ctx, scene, test::test_settings());
            unsetenv("LUZ_KERNEL_DIR");
            const Image bi = broken.render();
            row(cs.name + " with " + m.name + " (" + m.what + ")", study(bi, x.reference, probe, target, seeds, n));
            std::fflush(stdout);
        }
    }
    return 0;
}
