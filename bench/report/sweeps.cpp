#include "report/sweeps.h"

#include "reference.h"
#include "render/renderer.h"
#include "report/scaled_scenes.h"
#include "scene/features.h"
#include "scene/load.h"
#include "util/error.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

namespace luz::report {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void log(const char* fmt, auto... args) {
    std::fprintf(stderr, "[luz_report] ");
    std::fprintf(stderr, fmt, args...);
    std::fprintf(stderr, "\n");
}

std::string fraction(double v) {  // 1/256 for cut-offs, "off" for 0
    if (v == 0.0) return "off";
    return "1/" + std::to_string(static_cast<int>(1.0 / v + 0.5));
}

// Shadow-mask pixels dark where the reference's are lit (acne) and lit where they are dark (leaks).
std::pair<std::size_t, std::size_t> mask_differences(const Image& got, const Image& ref) {
    std::size_t acne = 0, leaks = 0;
    for (int y = 0; y < got.height; ++y)
        for (int x = 0; x < got.width; ++x) {
            const float* a = got.pixel(x, y);
            const float* b = ref.pixel(x, y);
            const bool lit = std::max({a[0], a[1], a[2]}) > 0.0f, ref_lit = std::max({b[0], b[1], b[2]}) > 0.0f;
            acne += ref_lit && !lit;
            leaks += lit && !ref_lit;
        }
    return {acne, leaks};
}

// "d3", "L16": built with append (GCC 12 warns falsely on "literal" + std::string, -Wrestrict).
std::string tag(const char* prefix, int n) {
    std::string s(prefix);
    s.append(std::to_string(n));
    return s;
}

struct Rendered {
    double seconds = 0.0;
    std::uint64_t rays = 0;
    Image image;
};

class Sweeper {
public:
    Sweeper(const Context& ctx, const Options& o, const Scene& base) : ctx_(ctx), o_(o), base_(base) {}

    bool wanted(const std::string& sweep) const {
        if (o_.smoke) return sweep == "depth";
        return o_.sweeps.empty() || std::find(o_.sweeps.begin(), o_.sweeps.end(), sweep) != o_.sweeps.end();
    }

    // The kernels: the renderer is built and renders once (its image and ray counts; not timed).
    // It is kept, and timed later with every other setting's renderer, round-robin (time_all), so
    // that a change of the machine's load during the report hits every setting alike.
    Rendered kernels(const Scene& scene, const KernelConfig& config, std::size_t measurement) {
        RenderSettings s;
        s.progress = false;
        s.cache.dir = o_.cache_dir;
        s.cache.enabled = !o_.cache_dir.empty();
        s.kernel = config;
        auto r = std::make_unique<KernelRenderer>(ctx_, scene, s);
        KernelRenderStats stats;
        Rendered out;
        out.image = r->render(&stats);
        if (stats.bad_samples) log("warning: %llu non-finite samples", (unsigned long long)stats.bad_samples);
        out.seconds = stats.render_seconds;
        out.rays = stats.rays.total();
        if (measurement != kNotTimed) timed_.push_back(Timed{std::move(r), measurement, {}});
        return out;
    }

    // `runs` rounds over every kept renderer; each measurement gets the median of its renders.
    void time_all() {
        KernelRenderStats stats;
        for (int round = 0; round < o_.runs; ++round)
            for (std::size_t k = 0; k < timed_.size(); ++k) {
                Timed& t = timed_[(k + static_cast<std::size_t>(round)) % timed_.size()];
                t.renderer->render(&stats);
                t.seconds.push_back(stats.render_seconds);
            }
        for (Timed& t : timed_) out_[t.measurement].seconds = median(t.seconds);
        log("timed %zu settings, %d interleaved rounds", timed_.size(), o_.runs);
    }

    Image reference(const Scene& scene, const char* what) {
        const auto t = Clock::now();
        ref::RayCounts counts;
        Image image = ref::Renderer<double>(scene).render(&counts, 0);
        log("reference (%s): %.1f s, %.2f Mrays", what, std::chrono::duration<double>(Clock::now() - t).count(),
            static_cast<double>(counts.total()) / 1e6);
        return image;
    }

    Measurement measure(const std::string& knob, const std::string& setting, const std::string& label, double x,
                        const Scene& scene, const KernelConfig& config, const Image& ref,
                        const std::string& ref_label) {
        Rendered r = kernels(scene, config, out_.size());
        Measurement m;
        m.knob = knob;
        m.setting = setting;
        m.label = label;
        m.x = x;
        m.seconds = r.seconds;
        m.rays = r.rays;
        m.error = compare_images(r.image, ref);
        m.reference = ref_label;
        log("%s %s: %s", knob.c_str(), setting.c_str(), m.error.summary().c_str());
        out_.push_back(m);
        return m;
    }

    const Image& base_reference() {
        if (!base_ref_) base_ref_ = reference(base_, "the scene as given");
        return *base_ref_;
    }

    // ---- the sweeps ------------------------------------------------------------------------

    void base_check() {
        const Measurement m = measure("precision", "float kernels (specialised)", "float", 0, base_, KernelConfig{},
                                      base_reference(), "reference double, the scene as given");
        if (!(m.error.psnr >= 40.0) || m.error.non_finite)
            throw InternalError("the kernels disagree with the reference on the scene as given (" + m.error.summary() +
                                "): no error figure would mean anything");
    }

    void light_samples() {
        if (!analyse_features(base_).area_lights()) {
            log("light samples: the scene has no area light, nothing to sweep");
            return;
        }
        auto with_samples = [&](int n) {
            Scene s = base_;
            for (Light& l : s.lights)
                if (l.kind == LightKind::Rectangle || l.kind == LightKind::Sphere) l.samples = n;
            return s;
        };
        const Image ref = reference(with_samples(o_.ref_light_samples), "converged light samples");
        const std::string label =
            "reference double, " + std::to_string(o_.ref_light_samples) + " samples per area light";
        for (int n : {1, 4, 16, 64, 256})
            measure("light samples", std::to_string(n), tag("L", n), n, with_samples(n), KernelConfig{}, ref, label);
    }

    void supersampling() {
        auto with_ss = [&](int n) {
            Scene s = base_;
            s.camera.sampling = PixelSampling::Stratified;
            s.camera.samples_per_axis = n;
            return s;
        };
        const int r = o_.ref_supersampling;
        const Image ref = reference(with_ss(r), "converged supersampling");
        const std::string label = "reference double, " + std::to_string(r) + "x" + std::to_string(r) + " stratified";
        for (int n : {1, 2, 4}) {
            if (n >= r) break;
            const std::string ss = std::to_string(n) + "x" + std::to_string(n);
            measure("supersampling", ss, ss, n * n, with_ss(n), KernelConfig{}, ref, label);
        }
    }

    void depth_and_cutoff(bool depth, bool cutoff) {
        auto with = [&](int d, double c) {
            Scene s = base_;
            s.max_depth = d;
            s.cutoff = c;
            return s;
        };
        const Image ref = reference(with(16, 0.0), "untruncated tree");
        const std::string label = "reference double, depth 16, no cut-off";
        if (depth) {
            const int last = o_.smoke ? 3 : 8;
            for (int d = 1; d <= last; ++d)
                measure("depth", std::to_string(d), tag("d", d), d, with(d, 0.0), KernelConfig{}, ref, label);
        }
        if (cutoff)
            for (double c : {0.0, 1.0 / 1024, 1.0 / 256, 1.0 / 64})
                measure("cut-off", fraction(c) + " (depth 16)", fraction(c), c, with(16, c), KernelConfig{}, ref,
                        label);
    }

    void offsets() {
        const std::string label = "reference double, the scene as given";
        for (double eps : {0.0, 1e-3, 1e-4, 1e-5}) {
            KernelConfig k;
            k.fixed_offset = eps;
            char name[32];
            std::snprintf(name, sizeof name, "fixed %.0e", eps);
            measure("offset", eps == 0.0 ? "robust (integer ULPs)" : name, eps == 0.0 ? "robust" : name + 6, eps, base_,
                    k, base_reference(), label);
        }
    }

    void precision() {
        const std::string label = "reference double, the scene as given";
        KernelConfig general;
        general.specialise = false;
        measure("precision", "general kernel (every feature)", "general", 1, base_, general, base_reference(), label);
        KernelConfig fast;
        fast.fast_math = true;
        measure("precision", "-cl-fast-relaxed-math", "fast-math", 2, base_, fast, base_reference(), label);
        if (ctx_.device_info().fp64) {
            KernelConfig dbl;
            dbl.double_precision = true;
            measure("precision", "double kernels (cl_khr_fp64)", "double", 4, base_, dbl, base_reference(), label);
        } else {
            log("precision: the device has no cl_khr_fp64, no double kernels");
        }
        // The reference in float: what precision alone costs, with no kernel in the way.
        const ref::Renderer<float> rf(base_);
        std::vector<double> times;
        Image image;
        ref::RayCounts counts;
        for (int i = 0; i < std::max(1, o_.runs); ++i) {
            counts = ref::RayCounts{};
            const auto t = Clock::now();
            image = rf.render(&counts, 0);
            times.push_back(std::chrono::duration<double>(Clock::now() - t).count());
        }
        Measurement m;
        m.knob = "precision";
        m.setting = "reference in float (no kernel)";
        m.label = "ref float";
        m.x = 3;
        m.engine = "reference float";
        m.seconds = median(times);
        m.rays = counts.total();
        m.error = compare_images(image, base_reference());
        m.reference = label;
        log("precision %s: %.2f ms, %s", m.setting.c_str(), m.seconds * 1e3, m.error.summary().c_str());
        out_.push_back(m);
    }

    void scaled() {
        const int w = 160, h = 120;  // fixed: the acne counts compare across scenes and runs
        for (const Placement& p : standard_placements()) {
            const Scene scene = offset_test_scene(p, w, h);
            const Scene mask = shadow_mask_scene(scene);
            const Image ref = reference(scene, p.name.c_str());
            const Image ref_mask = reference(mask, (p.name + ", shadow mask").c_str());
            // The floor that float precision alone sets here: the reference itself in float.
            {
                Measurement m;
                m.knob = "scaled";
                m.scene = p.name;
                m.setting = "reference in float (precision alone)";
                m.engine = "reference float";
                m.x = -1;
                const auto t = Clock::now();
                ref::RayCounts counts;
                const Image f = ref::Renderer<float>(scene).render(&counts, 0);
                m.seconds = std::chrono::duration<double>(Clock::now() - t).count();
                m.rays = counts.total();
                m.error = compare_images(f, ref);
                m.reference = "reference double, the same scene";
                const Image fm = ref::Renderer<float>(mask).render(nullptr, 0);
                const auto [acne, leaks] = mask_differences(fm, ref_mask);
                m.acne = acne;
                m.leaks = leaks;
                log("scaled %s, %s: %s, acne %zu, leaks %zu px", p.name.c_str(), m.setting.c_str(),
                    m.error.summary().c_str(), acne, leaks);
                out_.push_back(m);
            }
            for (double eps : {0.0, 1e-3, 1e-4, 1e-5}) {
                KernelConfig k;
                k.fixed_offset = eps;
                char name[32];
                std::snprintf(name, sizeof name, "fixed %.0e", eps);
                Rendered r = kernels(scene, k, out_.size());
                const Rendered rm = kernels(mask, k, kNotTimed);
                Measurement m;
                m.knob = "scaled";
                m.scene = p.name;
                m.setting = eps == 0.0 ? "robust (integer ULPs)" : name;
                m.x = eps;
                m.seconds = r.seconds;
                m.rays = r.rays;
                m.error = compare_images(r.image, ref);
                m.reference = "reference double, the same scene";
                const auto [acne, leaks] = mask_differences(rm.image, ref_mask);
                m.acne = acne;
                m.leaks = leaks;
                log("scaled %s, %s: %s, acne %zu, leaks %zu px", p.name.c_str(), m.setting.c_str(),
                    m.error.summary().c_str(), acne, leaks);
                out_.push_back(m);
            }
        }
    }

    std::vector<Measurement> run() {
        base_check();
        if (wanted("sampling")) {
            light_samples();
            supersampling();
        }
        if (wanted("depth") || wanted("cutoff")) depth_and_cutoff(wanted("depth"), wanted("cutoff"));
        if (wanted("offset")) offsets();
        if (wanted("precision")) precision();
        if (wanted("scaled")) scaled();
        time_all();
        return out_;
    }

private:
    static constexpr std::size_t kNotTimed = ~std::size_t(0);
    struct Timed {
        std::unique_ptr<KernelRenderer> renderer;
        std::size_t measurement;  // index into out_
        std::vector<double> seconds;
    };
    const Context& ctx_;
    const Options& o_;
    const Scene& base_;
    std::optional<Image> base_ref_;
    std::vector<Measurement> out_;
    std::vector<Timed> timed_;
};

}  // namespace

std::vector<Measurement> run_sweeps(const Context& ctx, const Options& options, const Scene& scene) {
    Sweeper s(ctx, options, scene);
    return s.run();
}

void mark_pareto(std::vector<Measurement>& m) {
    for (Measurement& a : m) {
        if (!a.scene.empty()) continue;
        a.pareto = true;
        for (const Measurement& b : m) {
            if (!b.scene.empty() || &a == &b) continue;
            const bool no_worse = b.seconds <= a.seconds && b.error.rmse <= a.error.rmse;
            const bool better = b.seconds < a.seconds || b.error.rmse < a.error.rmse;
            if (no_worse && better) {
                a.pareto = false;
                break;
            }
        }
    }
}

}  // namespace luz::report
