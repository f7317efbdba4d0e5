// luz_kernel_ab: A/B timing of kernel variants against each other and against Embree, in ONE
// process, round-robin, so that a change in the machine's load (2 shared cores) hits every
// variant alike. For prototyping kernel changes in copies of kernels/ (docs/bench.md, "What
// limits Luz"):
//
//   build-bench/luz_kernel_ab [--rounds N] [--median] SCENE... -- KERNEL_DIR...
//
// Each KERNEL_DIR is a folder laid out like kernels/ (what LUZ_KERNEL_DIR takes); "embedded"
// names the kernels built into the binary. Per scene and variant it prints the closest-hit stage
// (eye rays), the any-hit stage (the shadow rays of the eye hits) and the Whitted render in ns per
// ray, with the speed-up over the first variant, then Embree (default device, and the 4-wide
// bvh4.triangle4 accel that is Luz's shape) on the same rays. Every variant's Whitted image must
// match the reference (PSNR >= 40 dB) before it is timed. The estimator is the minimum over the
// rounds (the least-disturbed run; --median for the median): on this machine an A/A comparison
// of identical kernels came out within 2 % with the minimum of 21 rounds, and within 15 % with
// the median of 11.
#include "bench_fixture.h"
#include "util/error.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using namespace luz;
using namespace luz::bench;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double estimate(std::vector<double> v, bool use_median) {
    std::sort(v.begin(), v.end());
    return use_median ? v[v.size() / 2] : v.front();
}

struct Variant {
    std::string name;
    std::unique_ptr<KernelRenderer> renderer;
    std::unique_ptr<LuzStages> stages;
#ifdef LUZ_HAVE_EMBREE
    std::unique_ptr<EmbreeTracer> embree;
#endif
    std::vector<double> closest, any, whitted;
    std::uint64_t whitted_rays = 0;
};

void run_scene(const std::string& scene, const std::vector<std::string>& dirs, int rounds, bool use_median) {
    std::string why;
    SceneFixture* f = SceneFixture::get(scene, &why);
    if (!f) {
        std::printf("%s: skipped: %s\n", scene.c_str(), why.c_str());
        return;
    }
    const ShadowRaySet& shadows = f->shadow_set();
    const std::vector<LuzRay>& eye = f->eye_rays();
    std::vector<Variant> vs;
    const char* saved = std::getenv("LUZ_KERNEL_DIR");
    const std::string saved_dir = saved ? saved : "";
    for (const std::string& dir : dirs) {
        if (dir == "embedded")
            unsetenv("LUZ_KERNEL_DIR");
        else
            setenv("LUZ_KERNEL_DIR", dir.c_str(), 1);
        Variant v;
        v.name = dir;
        v.renderer = std::make_unique<KernelRenderer>(bench_context(), f->scene(), bench_settings(true));
        const Check c = check_image(v.renderer->render(), f->reference_image(), 40.0, "image vs reference");
        if (!c.ok) throw UserError(dir + " on " + scene + ": " + c.what);
        v.stages = std::make_unique<LuzStages>(*v.renderer);
        v.stages->generate(f->points());
        v.stages->set_shadow_rays(shadows.rays, shadows.pixels);
        vs.push_back(std::move(v));
    }
    if (saved)
        setenv("LUZ_KERNEL_DIR", saved_dir.c_str(), 1);
    else
        unsetenv("LUZ_KERNEL_DIR");
#ifdef LUZ_HAVE_EMBREE
    for (const char* config : {"", "tri_accel=bvh4.triangle4"}) {
        setenv("LUZ_EMBREE_CONFIG", config, 1);
        Variant v;
        v.name = *config ? std::string("Embree 1-ray, ") + config : "Embree 1-ray";
        v.embree = std::make_unique<EmbreeTracer>(f->scene());
        vs.push_back(std::move(v));
    }
    unsetenv("LUZ_EMBREE_CONFIG");
#endif
    KernelRenderStats stats;
    RayCounts counts;
    for (int round = -1; round < rounds; ++round) {  // round -1: warm-up, not recorded
        for (std::size_t k = 0; k < vs.size(); ++k) {
            Variant& v = vs[(k + static_cast<std::size_t>(std::max(round, 0))) % vs.size()];
            double c, a, w;
            if (v.renderer) {
                auto t = Clock::now();
                v.stages->closest();
                c = seconds_since(t);
                t = Clock::now();
                v.stages->any();
                a = seconds_since(t);
                t = Clock::now();
                v.renderer->render(&stats);
                w = seconds_since(t);
                v.whitted_rays = stats.rays.total();
            } else {
#ifdef LUZ_HAVE_EMBREE
                auto t = Clock::now();
                v.embree->closest(eye, 1, 0);
                c = seconds_since(t);
                t = Clock::now();
                v.embree->occluded(shadows.rays, 1, 0);
                a = seconds_since(t);
                t = Clock::now();
                v.embree->render(TraceMode::Whitted, 1, 0, &counts);
                w = seconds_since(t);
                v.whitted_rays = counts.total();
#endif
            }
            if (round < 0) continue;
            v.closest.push_back(c);
            v.any.push_back(a);
            v.whitted.push_back(w);
        }
    }
    const double n_eye = static_cast<double>(eye.size()),
                 n_shadow = static_cast<double>(std::max<std::size_t>(shadows.rays.size(), 1));
    const Variant& base = vs.front();
    auto ns = [&](const std::vector<double>& t, double n) { return estimate(t, use_median) / n * 1e9; };
    for (const Variant& v : vs) {
        const double c = ns(v.closest, n_eye), a = ns(v.any, n_shadow),
                     w = ns(v.whitted, static_cast<double>(v.whitted_rays));
        std::printf("%-11s %-40s closest %7.1f ns (%.2fx)  any %7.1f ns (%.2fx)  whitted %7.1f ns/ray (%.2fx)\n",
                    scene.c_str(), v.name.c_str(), c, ns(base.closest, n_eye) / c, a, ns(base.any, n_shadow) / a, w,
                    ns(base.whitted, static_cast<double>(base.whitted_rays)) / w);
    }
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    int rounds = 21;
    bool use_median = false;
    std::vector<std::string> scenes, dirs;
    bool after = false;
    for (int i = 1; i < argc; ++i) {
        if (!after && !std::strcmp(argv[i], "--rounds") && i + 1 < argc)
            rounds = std::max(1, std::atoi(argv[++i]));
        else if (!after && !std::strcmp(argv[i], "--median"))
            use_median = true;
        else if (!std::strcmp(argv[i], "--"))
            after = true;
        else
            (after ? dirs : scenes).push_back(argv[i]);
    }
    if (scenes.empty() || dirs.empty()) {
        std::fprintf(stderr,
                     "usage: luz_kernel_ab [--rounds N] [--median] SCENE... -- KERNEL_DIR... (\"embedded\" for the "
                     "built-in kernels)\n");
        return 1;
    }
    try {
        for (const std::string& s : scenes) run_scene(s, dirs, rounds, use_median);
        return 0;
    } catch (const UserError& e) {
        std::fprintf(stderr, "luz_kernel_ab: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "luz_kernel_ab: internal error: %s\n", e.what());
        return 2;
    }
}
