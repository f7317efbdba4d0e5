#include "util/crosscheck.h"

#include "util/stages.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace luz::test {

namespace {

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string values(const float* a, const float* b) {
    std::ostringstream s;
    s << "kernel " << a[0] << " " << a[1] << " " << a[2] << ", reference " << b[0] << " " << b[1] << " " << b[2];
    return s.str();
}

}  // namespace

std::string format_causes(const std::map<std::string, int>& causes) {
    std::string s;
    for (const auto& [c, n] : causes) s += (s.empty() ? "" : "; ") + c + ": " + std::to_string(n);
    return s.empty() ? "-" : s;
}

std::string format_unexplained(const std::vector<Unexplained>& pixels) {
    std::string s = std::to_string(pixels.size()) + " unexplained";
    if (!pixels.empty())
        s += ", first at (" + std::to_string(pixels[0].x) + ", " + std::to_string(pixels[0].y) + ") " + pixels[0].what;
    return s;
}

CrossCheck cross_check(const Context& ctx, const Scene& scene, const RenderSettings& settings,
                       ProbeOptions probe_options, bool count_fragile) {
    CrossCheck out;
    KernelRenderer kr(ctx, scene, settings);
    auto t = std::chrono::steady_clock::now();
    out.kernel = kr.render(&out.stats);
    out.kernel_seconds = since(t);

    const FragilityProbe probe(scene, probe_options);
    t = std::chrono::steady_clock::now();
    const ReferenceSamples ref = render_reference_samples(probe.reference());
    out.reference_seconds = since(t);
    out.reference = ref.image;
    out.ref_totals = ref.totals;
    out.metrics = compare_images(out.kernel, out.reference);

    for (int y = 0; y < out.kernel.height; ++y)
        for (int x = 0; x < out.kernel.width; ++x) {
            const float *a = out.kernel.pixel(x, y), *b = out.reference.pixel(x, y);
            double e = 0;
            for (int c = 0; c < 3; ++c) e = std::max(e, std::fabs(double(a[c]) - double(b[c])));
            const bool over = !(e <= 1.0 / 255);  // NaN pixels count as over
            if (!over && !count_fragile) continue;
            const Verdict v = probe.pixel(x, y);
            if (count_fragile) out.fragile_pixels += v.fragile();
            if (!over) continue;
            ++out.over;
            ++out.over_causes[cause_name(v.cause)];
            if (!v.fragile()) out.unexplained_pixels.push_back({x, y, values(a, b)});
        }

    const StageRunner st(kr);
    const SampleRegion k = st.render_samples(0, 0, st.sample_width(), st.sample_height());
    if (k.x1 != ref.width || k.y1 != ref.height) {
        out.count_mismatches.push_back("sample grids differ");
        return out;
    }
    RayCounts sum;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const SampleCounts& r = ref.at(x, y);
            const SampleCounts kc{k.count(LUZ_COUNT_EYE, x, y),       k.count(LUZ_COUNT_EYE_HIT, x, y),
                                  k.count(LUZ_COUNT_SHADOW, x, y),    k.count(LUZ_COUNT_REFLECTED, x, y),
                                  k.count(LUZ_COUNT_REFRACTED, x, y), r.invalid};
            sum.eye += kc.eye;
            sum.eye_hit += kc.eye_hit;
            sum.shadow += kc.shadow;
            sum.reflected += kc.reflected;
            sum.refracted += kc.refracted;
            if (kc.eye != r.eye)
                out.count_mismatches.push_back("eye rays of work-item (" + std::to_string(x) + ", " +
                                               std::to_string(y) + ")");
            if (kc == r) continue;
            ++out.differing_items;
            const Verdict v = probe.work_item(x, y);
            ++out.count_causes[cause_name(v.cause)];
            if (!v.fragile()) {
                std::ostringstream s;
                s << "kernel eye_hit " << kc.eye_hit << " shadow " << kc.shadow << " reflected " << kc.reflected
                  << " refracted " << kc.refracted << "; reference " << r.eye_hit << " " << r.shadow << " "
                  << r.reflected << " " << r.refracted;
                out.unexplained_counts.push_back({x, y, s.str()});
            }
        }
    // The per-sample counts come from a second launch of the same kernels: their sums must be
    // render()'s totals (the render is deterministic).
    if (sum.total() != out.stats.rays.total() || sum.eye_hit != out.stats.rays.eye_hit)
        out.count_mismatches.push_back("per-sample counts do not sum to render()'s totals");
    return out;
}

}  // namespace luz::test
