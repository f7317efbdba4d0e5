#include "support/checks.h"

#include "image/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace luz::bench {

namespace {

std::string format(const char* fmt, auto... args) {
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

}  // namespace

SceneHit from_luz(const LuzHit& h, const DeviceScene& ds) {
    SceneHit s;
    if (h.prim == LUZ_NO_HIT) return s;
    s.kind = h.prim & 3;
    s.index = h.prim >> 2;
    if (s.kind != LUZ_KIND_PLANE)
        s.index = ds.order[static_cast<std::size_t>(s.kind)][static_cast<std::size_t>(s.index)];
    s.t = h.t;
    return s;
}

SceneHit from_reference(const std::optional<ref::Hit<double>>& h) {
    SceneHit s;
    if (!h) return s;
    s.kind = static_cast<int>(h->kind);  // ref::Kind is ordered as LUZ_KIND_*
    s.index = h->index;
    s.t = static_cast<float>(h->t);
    return s;
}

Check check_hits(const std::vector<SceneHit>& got, const std::vector<SceneHit>& reference) {
    Check c;
    if (got.size() != reference.size()) return Check{false, "hit records: different ray counts"};
    std::size_t hit_miss = 0, prim = 0, agree = 0, t_off = 0, hits = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        const bool a = got[i].kind >= 0, b = reference[i].kind >= 0;
        hits += b;
        if (a != b) {
            ++hit_miss;
            continue;
        }
        if (!a) continue;
        if (got[i].kind != reference[i].kind || got[i].index != reference[i].index) {
            ++prim;
            continue;
        }
        ++agree;
        const double rel =
            std::fabs(double(got[i].t) - double(reference[i].t)) / std::max(1e-30, double(std::fabs(reference[i].t)));
        worst = std::max(worst, rel);
        if (!(rel <= 1e-3)) ++t_off;
    }
    const double n = static_cast<double>(std::max<std::size_t>(got.size(), 1));
    c.ok = hit_miss <= 0.001 * n && prim <= 0.001 * n &&
           t_off <= 0.001 * static_cast<double>(std::max<std::size_t>(agree, 1));
    c.what =
        format("%zu rays, %zu hits: hit/miss differ %zu, primitive differs %zu, t off by > 1e-3 rel %zu (worst %.2g)",
               got.size(), hits, hit_miss, prim, t_off, worst);
    return c;
}

Check check_occlusion(const std::vector<int>& got, const std::vector<int>& reference) {
    if (got.size() != reference.size()) return Check{false, "occlusion: different ray counts"};
    std::size_t differ = 0, blocked = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        differ += (got[i] != 0) != (reference[i] != 0);
        blocked += reference[i] != 0;
    }
    Check c;
    c.ok = differ <= 0.001 * static_cast<double>(std::max<std::size_t>(got.size(), 1));
    c.what = format("%zu shadow rays, %zu blocked: %zu answers differ", got.size(), blocked, differ);
    return c;
}

Check check_counts(const RayCounts& got, const RayCounts& expected, const std::string& label) {
    Check c;
    auto close = [](std::uint64_t a, std::uint64_t b) {
        const double d = std::fabs(double(a) - double(b));
        return d <= 0.002 * double(b) + 8.0 && ((a == 0) == (b == 0));
    };
    c.ok = close(got.eye, expected.eye) && close(got.eye_hit, expected.eye_hit) && close(got.shadow, expected.shadow) &&
           close(got.reflected, expected.reflected) && close(got.refracted, expected.refracted);
    auto rel = [](std::uint64_t a, std::uint64_t b) { return b ? 100.0 * (double(a) - double(b)) / double(b) : 0.0; };
    c.what = label +
             format(": eye %+.3f%%, eye hits %+.3f%%, shadow %+.3f%%, reflected %+.3f%%, refracted %+.3f%% (%s vs %s)",
                    rel(got.eye, expected.eye), rel(got.eye_hit, expected.eye_hit), rel(got.shadow, expected.shadow),
                    rel(got.reflected, expected.reflected), rel(got.refracted, expected.refracted),
                    describe(got).c_str(), describe(expected).c_str());
    return c;
}

Check check_colours(const std::vector<float4>& got, const std::vector<float4>& reference,
                    const std::vector<char>& comparable) {
    std::size_t compared = 0, off = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        if (!comparable[i]) continue;
        ++compared;
        const double d = std::max({std::fabs(got[i].x - reference[i].x), std::fabs(got[i].y - reference[i].y),
                                   std::fabs(got[i].z - reference[i].z)});
        if (!(d <= 1e-3)) ++off;
        worst = std::max(worst, std::isfinite(d) ? d : 1e30);
    }
    Check c;
    c.ok = compared > 0 && off <= 0.005 * static_cast<double>(compared);
    c.what = format("%zu local colours compared: %zu off by > 1e-3 (worst %.3g)", compared, off, worst);
    return c;
}

Check check_image(const Image& got, const Image& reference, double min_psnr, const std::string& label) {
    const ErrorMetrics m = compare_images(got, reference);
    Check c;
    c.ok = m.non_finite == 0 && m.psnr >= min_psnr;
    c.what = label + ": " + m.summary();
    return c;
}

RayCounts to_counts(const ref::RayCounts& c) {
    RayCounts r;
    r.eye = c.eye;
    r.eye_hit = c.eye_hit;
    r.shadow = c.shadow;
    r.reflected = c.reflected;
    r.refracted = c.refracted;
    return r;
}

std::string describe(const RayCounts& c) {
    return format("%llu eye, %llu hits, %llu shadow, %llu reflected, %llu refracted", (unsigned long long)c.eye,
                  (unsigned long long)c.eye_hit, (unsigned long long)c.shadow, (unsigned long long)c.reflected,
                  (unsigned long long)c.refracted);
}

}  // namespace luz::bench
