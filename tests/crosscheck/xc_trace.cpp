// xc_trace: where the kernels and the reference part ways, one sample at a time.
//   xc_trace SCENE [--spd] [--size W H] counts
//       every sample (pixel, or corner under SpdCorners) whose ray counts differ between the
//       kernels (luz_render's per-sample counts) and the double reference (trace() per sample);
//   xc_trace SCENE [--spd] [--size W H] fragile N
//       the share of N seeded random samples that the fragility probe calls fragile, by cause;
//   xc_trace SCENE [--spd] [--size W H] trace X Y
//       the reference's ray tree of sample (X, Y), and at each of its rays what the stage
//       kernels answer for the same ray (rounded to float): the hit, the local colour and the
//       shadow rays, with the reference's shading decisions per light point.
// SCENE is a path (relative to LUZ_SOURCE_DIR unless absolute).
#include "reference/reference.h"
#include "util/device.h"
#include "util/scenes.h"
#include "util/stages.h"
#include "verify/fragility.h"

#include "offset.h"  // reference/: where its shadow rays start (for the per-light printout)
#include "world.h"   // reference/: light sample points

#include "scene/load.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace luz;
using RefRay = ref::Ray<double>;

struct Sample {
    double sx, sy;
    int px, py;
};

// The sample positions of scene.h's camera rule: one per work-item of luz_render.
std::vector<Sample> samples_of(const Camera& c, int x, int y) {
    switch (c.sampling) {
        case PixelSampling::Centre:
            return {{x + 0.5, y + 0.5, x, y}};
        case PixelSampling::SpdCorners:
            return {{double(x), double(y), x, y}};
        case PixelSampling::Stratified: {
            std::vector<Sample> s;
            const int n = c.samples_per_axis;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) s.push_back({x + (i + 0.5) / n, y + (j + 0.5) / n, x, y});
            return s;
        }
    }
    return {};
}

LuzRay to_device(const RefRay& r) {
    LuzRay d;
    d.origin = make_float4(float(r.origin.x), float(r.origin.y), float(r.origin.z), float(r.tmin));
    d.direction = make_float4(float(r.direction.x), float(r.direction.y), float(r.direction.z),
                              std::isinf(r.tmax) ? INFINITY : float(r.tmax));
    return d;
}

const char* kind_name(int k) {
    static const char* names[] = {"sphere", "triangle", "cone", "plane"};
    return k >= 0 && k < 4 ? names[k] : "miss";
}

struct Counts {
    std::uint64_t eye_hit = 0, shadow = 0, reflected = 0, refracted = 0;
    bool operator==(const Counts&) const = default;
};

int counts_command(const Scene& scene) {
    const KernelRenderer kr(test::test_device(), scene, test::test_settings());
    const test::StageRunner st(kr);
    const FragilityProbe probe(scene);
    const ref::Renderer<double>& rd = probe.reference();
    const int sw = st.sample_width(), sh = st.sample_height();
    int explained = 0;
    const test::SampleRegion k = st.render_samples(0, 0, sw, sh);
    int differing = 0;
    Counts ktotal, rtotal;
    for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x) {
            // The reference's counts of this work-item's samples (a pixel's N×N together).
            ref::RayCounts c;
            for (const Sample& s : samples_of(scene.camera, x, y))
                rd.trace(rd.camera_ray(s.sx, s.sy), 1, Color(1.0), s.px, s.py, &c);
            const Counts r{c.eye_hit, c.shadow, c.reflected, c.refracted};
            const Counts kc{k.count(LUZ_COUNT_EYE_HIT, x, y), k.count(LUZ_COUNT_SHADOW, x, y),
                            k.count(LUZ_COUNT_REFLECTED, x, y), k.count(LUZ_COUNT_REFRACTED, x, y)};
            ktotal.eye_hit += kc.eye_hit;
            ktotal.shadow += kc.shadow;
            ktotal.reflected += kc.reflected;
            ktotal.refracted += kc.refracted;
            rtotal.eye_hit += r.eye_hit;
            rtotal.shadow += r.shadow;
            rtotal.reflected += r.reflected;
            rtotal.refracted += r.refracted;
            if (kc == r) continue;
            ++differing;
            const Verdict v = probe.work_item(x, y);
            if (v.fragile()) ++explained;
            std::printf(
                "sample (%d, %d): kernel eye_hit %llu shadow %llu reflected %llu refracted %llu | reference %llu %llu "
                "%llu %llu | %s at depth %d: %s\n",
                x, y, (unsigned long long)kc.eye_hit, (unsigned long long)kc.shadow, (unsigned long long)kc.reflected,
                (unsigned long long)kc.refracted, (unsigned long long)r.eye_hit, (unsigned long long)r.shadow,
                (unsigned long long)r.reflected, (unsigned long long)r.refracted, cause_name(v.cause), v.depth,
                v.detail.c_str());
        }
    std::printf(
        "%d samples differ, %d of them fragile; totals kernel %llu %llu %llu %llu, reference %llu %llu %llu %llu\n",
        differing, explained, (unsigned long long)ktotal.eye_hit, (unsigned long long)ktotal.shadow,
        (unsigned long long)ktotal.reflected, (unsigned long long)ktotal.refracted, (unsigned long long)rtotal.eye_hit,
        (unsigned long long)rtotal.shadow, (unsigned long long)rtotal.reflected, (unsigned long long)rtotal.refracted);
    return 0;
}

// The fraction of work-items that are fragile, over a seeded sample of n of them, by cause.
int fragile_command(const Scene& scene, int n) {
    const FragilityProbe probe(scene);
    const int sw = scene.camera.sampling == PixelSampling::SpdCorners ? scene.camera.width + 1 : scene.camera.width;
    const int sh = scene.camera.sampling == PixelSampling::SpdCorners ? scene.camera.height + 1 : scene.camera.height;
    std::uint64_t state = 12345;
    std::map<std::string, int> causes;
    int fragile = 0;
    for (int i = 0; i < n; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const int x = static_cast<int>((state >> 33) % static_cast<std::uint64_t>(sw));
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const int y = static_cast<int>((state >> 33) % static_cast<std::uint64_t>(sh));
        const Verdict v = probe.work_item(x, y);
        if (v.fragile()) {
            if (fragile < 8)
                std::printf("  (%d, %d) %s at depth %d: %s\n", x, y, cause_name(v.cause), v.depth, v.detail.c_str());
            ++fragile;
            ++causes[cause_name(v.cause)];
        }
    }
    std::printf("%d of %d work-items fragile (%.3f %%)\n", fragile, n, 100.0 * fragile / n);
    for (const auto& [c, k] : causes) std::printf("  %s: %d\n", c.c_str(), k);
    return 0;
}

void print_lights(const Scene& scene, const ref::Renderer<double>& rd, const RefRay& ray, const ref::Hit<double>& hit,
                  int px, int py) {
    const double side = glm::dot(ray.direction, hit.geometric_normal) > 0 ? -1.0 : 1.0;
    const glm::dvec3 n = side * hit.shading_normal, ng = side * hit.geometric_normal;
    for (const Light& l : scene.lights)
        for (const ref::LightPoint<double>& lp : ref::sample_light<double>(l)) {
            glm::dvec3 dir = lp.position;
            double d = INFINITY;
            if (!lp.at_infinity) {
                d = glm::length(lp.position - hit.point);
                dir = (lp.position - hit.point) / d;
            }
            const double ndotl = glm::dot(n, dir), ngdotl = glm::dot(ng, dir);
            std::printf("      light point (%.9g, %.9g, %.9g): <N,L> %.3e <Ng,L> %.3e", lp.position.x, lp.position.y,
                        lp.position.z, ndotl, ngdotl);
            if (ndotl > 0) {
                const glm::dvec3 o = ref::offset_origin(hit.point, hit.error, hit.geometric_normal, dir);
                ref::RayCounts c;
                const Color tr = rd.shadow_transmission(o, lp.position, lp.at_infinity, px, py, &c);
                std::printf(" -> transmission %.3g %.3g %.3g (%llu segments)", tr.r, tr.g, tr.b,
                            (unsigned long long)c.shadow);
            }
            std::printf("\n");
        }
}

void trace_ray(const Scene& scene, const ref::Renderer<double>& rd, const test::StageRunner& st, const RefRay& ray,
               int depth, const Color& weight, int px, int py, const std::string& label) {
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    std::printf("%s%s depth %d, weight %.3g %.3g %.3g: o (%.9g, %.9g, %.9g) d (%.9g, %.9g, %.9g)\n", pad.c_str(),
                label.c_str(), depth, weight.r, weight.g, weight.b, ray.origin.x, ray.origin.y, ray.origin.z,
                ray.direction.x, ray.direction.y, ray.direction.z);
    const std::vector<LuzRay> rays = {to_device(ray)};
    const std::vector<int2> pixels = {int2{px, py}};
    const std::vector<LuzHit> kh = st.closest(rays, &pixels);
    const test::ScenePrim kp = st.scene_prim(kh[0]);
    const std::optional<ref::Hit<double>> h = rd.intersect(ray, px, py);
    std::printf("%s  kernel: %s %d t %.9g (u %.6g, v %.6g)", pad.c_str(), kind_name(kp.kind), kp.index, kh[0].t,
                kh[0].u, kh[0].v);
    if (kh[0].prim >= 0) {
        const test::ShadeResult sr = st.shade(rays, kh, &pixels);
        std::printf(" local %.6g %.6g %.6g, %u shadow rays", sr.colours[0].x, sr.colours[0].y, sr.colours[0].z,
                    sr.counters[LUZ_COUNT_SHADOW]);
    }
    std::printf("\n");
    if (!h) {
        std::printf("%s  reference: miss\n", pad.c_str());
        return;
    }
    ref::RayCounts c;
    const Color local = rd.shade_local(ray, *h, px, py, &c);
    std::printf("%s  reference: %s %d t %.17g (u %.9g, v %.9g) local %.6g %.6g %.6g, %llu shadow rays\n", pad.c_str(),
                kind_name(static_cast<int>(h->kind)), h->index, h->t, h->u, h->v, local.r, local.g, local.b,
                (unsigned long long)c.shadow);
    std::printf("%s    point (%.17g, %.17g, %.17g) Ng (%.9g, %.9g, %.9g) Ns (%.9g, %.9g, %.9g) <Ng,D> %.3e\n",
                pad.c_str(), h->point.x, h->point.y, h->point.z, h->geometric_normal.x, h->geometric_normal.y,
                h->geometric_normal.z, h->shading_normal.x, h->shading_normal.y, h->shading_normal.z,
                glm::dot(h->geometric_normal, ray.direction));
    print_lights(scene, rd, ray, *h, px, py);
    const ref::Children<double> kids = rd.children(ray, *h);
    if (kids.total_internal_reflection) std::printf("%s    total internal reflection\n", pad.c_str());
    auto follow = [&](const std::optional<ref::SecondaryRay<double>>& child, const char* what) {
        if (!child) return;
        const Color acc = weight * child->weight;
        if (depth + 1 > scene.max_depth || !(acc.r > 0 || acc.g > 0 || acc.b > 0)) return;
        if (scene.cutoff > 0 && std::max({acc.r, acc.g, acc.b}) < scene.cutoff) return;
        trace_ray(scene, rd, st, child->ray, depth + 1, acc, px, py, what);
    };
    follow(kids.mirror, "mirror");
    follow(kids.transmitted, "transmitted");
}

int trace_command(const Scene& scene, int x, int y) {
    const KernelRenderer kr(test::test_device(), scene, test::full_program_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    const test::SampleRegion b = st.render_samples(x, y, x + 1, y + 1);
    const float4 kc = b.colours[0];
    std::printf("kernel sample (%d, %d): colour %.6g %.6g %.6g; eye_hit %u shadow %u reflected %u refracted %u\n", x, y,
                kc.x, kc.y, kc.z, b.count(LUZ_COUNT_EYE_HIT, x, y), b.count(LUZ_COUNT_SHADOW, x, y),
                b.count(LUZ_COUNT_REFLECTED, x, y), b.count(LUZ_COUNT_REFRACTED, x, y));
    for (const Sample& s : samples_of(scene.camera, x, y)) {
        ref::RayCounts c;
        const Color col = rd.trace(rd.camera_ray(s.sx, s.sy), 1, Color(1.0), s.px, s.py, &c);
        std::printf(
            "reference sample (%g, %g): colour %.6g %.6g %.6g; eye_hit %llu shadow %llu reflected %llu refracted "
            "%llu\n",
            s.sx, s.sy, col.r, col.g, col.b, (unsigned long long)c.eye_hit, (unsigned long long)c.shadow,
            (unsigned long long)c.reflected, (unsigned long long)c.refracted);
        const std::vector<LuzRay> kr_rays =
            st.generate({make_float4(float(s.sx), float(s.sy), float(s.px), float(s.py))});
        const RefRay eye = rd.camera_ray(s.sx, s.sy);
        std::printf("eye ray: kernel d (%.9g, %.9g, %.9g), reference d (%.17g, %.17g, %.17g)\n", kr_rays[0].direction.x,
                    kr_rays[0].direction.y, kr_rays[0].direction.z, eye.direction.x, eye.direction.y, eye.direction.z);
        trace_ray(scene, rd, st, eye, 1, Color(1.0), s.px, s.py, "eye");
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::fprintf(stderr, "usage: xc_trace SCENE [--spd] [--size W H] (counts | fragile N | trace X Y)\n");
        return 1;
    }
    std::string path = args[0];
    if (path[0] != '/') path = test::source_path(path);
    Scene scene = load_scene(path);
    std::size_t i = 1;
    for (; i < args.size(); ++i) {
        if (args[i] == "--spd")
            apply_spd_profile(scene);
        else if (args[i] == "--size" && i + 2 < args.size()) {
            scene.camera.width = std::atoi(args[i + 1].c_str());
            scene.camera.height = std::atoi(args[i + 2].c_str());
            i += 2;
        } else
            break;
    }
    validate_scene(scene);
    if (i < args.size() && args[i] == "counts") return counts_command(scene);
    if (i + 1 < args.size() && args[i] == "fragile") return fragile_command(scene, std::atoi(args[i + 1].c_str()));
    if (i + 2 < args.size() && args[i] == "trace")
        return trace_command(scene, std::atoi(args[i + 1].c_str()), std::atoi(args[i + 2].c_str()));
    std::fprintf(stderr, "usage: xc_trace SCENE [--spd] [--size W H] (counts | fragile N | trace X Y)\n");
    return 1;
}
