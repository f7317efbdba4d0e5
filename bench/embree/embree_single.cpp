// One ray at a time: rtcIntersect1 / rtcOccluded1, the ray tree depth-first on a private stack
// (the shape of Luz's per-pixel kernel).
#include "embree/embree_render.h"

#include "util/error.h"

namespace luz::bench::embree {

namespace {

// Traces each shadow ray as it comes (transparent occluders walked segment by segment).
struct ImmediateSink {
    static constexpr bool kImmediate = true;
    const World& w;
    RTCIntersectContext* ctx;
    std::uint64_t* shadow_rays;
    v3 sum{0.0f};

    v3 trace(v3 o, v3 d, float tmax) {
        if (w.transparent_shadows) return shadow_walk(w, ctx, o, d, tmax, shadow_rays);
        ++*shadow_rays;
        return occluded1(w, ctx, o, d, tmax) ? v3(0.0f) : v3(1.0f);
    }
    void add(v3 c) { sum += c; }
    void defer(v3, v3, float, v3) {}
};

// Deep enough for any depth limit the scene validation allows with two children per hit.
constexpr int kStack = 256;

v3 trace_sample(const World& w, RTCIntersectContext* ctx, v3 o, v3 d, bool whitted, RayCounts& c) {
    struct Entry {
        v3 o, d, weight;
        int depth;
    };
    Entry stack[kStack];
    int sp = 0;
    stack[sp++] = Entry{o, d, v3(1.0f), 1};
    v3 colour(0.0f);
    while (sp > 0) {
        const Entry e = stack[--sp];
        const THit h = closest1(w, ctx, e.o, e.d, kInf);
        if (h.kind < 0) {
            colour += e.weight * w.background;
            continue;
        }
        if (e.depth == 1) ++c.eye_hit;
        const Surface sf = surface_at(w, e.o, e.d, h);
        const LuzMaterial& m = w.materials[static_cast<std::size_t>(sf.material)];
        const v3 scale = whitted ? e.weight * xyz(m.w_local) : v3(1.0f);
        ImmediateSink sink{w, ctx, &c.shadow};
        colour += shade_local(w, sf, e.o, e.d, scale, sink);
        colour += sink.sum;
        if (!whitted || e.depth >= w.max_depth) continue;
        spawn_children(
            w, sf, e.d, e.weight,
            [&](const Child& ch) {
                if (sp >= kStack) throw InternalError("Embree tracer: ray stack overflow");
                stack[sp++] = Entry{ch.o, ch.d, ch.weight, e.depth + 1};
            },
            &c.reflected, &c.refracted);
    }
    return colour;
}

}  // namespace

void trace_tile_single(const World& w, TraceMode mode, const Film& film, const Tile& tile, RayCounts& counts) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    const Camera& cam = *film.camera;
    const v3 eye = xyz(w.globals.eye);
    for (int y = tile.y0; y < tile.y1; ++y) {
        for (int x = tile.x0; x < tile.x1; ++x) {
            for (int k = 0; k < film.grid.per_sample; ++k) {
                float sx, sy;
                sample_point(cam, x, y, k, &sx, &sy);
                const v3 d = camera_direction(w.globals, sx, sy);
                const std::size_t i = film_index(film.grid, x, y, k);
                if (mode == TraceMode::Primary) {
                    ++counts.eye;
                    film.hits[i] = closest1(w, &ctx, eye, d, kInf);
                    if (film.hits[i].kind >= 0) ++counts.eye_hit;
                    continue;
                }
                ++counts.eye;
                const v3 c = trace_sample(w, &ctx, eye, d, mode == TraceMode::Whitted, counts);
                film.colours[i] = make_float4(c.x, c.y, c.z, 0.0f);
            }
        }
    }
}

void closest_single(const World& w, const LuzRay* rays, std::size_t count, THit* out) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (std::size_t i = 0; i < count; ++i) {
        const LuzRay& r = rays[i];
        out[i] = closest1(w, &ctx, xyz(r.origin), xyz(r.direction), r.direction.w);
    }
}

void occluded_single(const World& w, const LuzRay* rays, std::size_t count, int* out) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (std::size_t i = 0; i < count; ++i) {
        const LuzRay& r = rays[i];
        out[i] = occluded1(w, &ctx, xyz(r.origin), xyz(r.direction), r.direction.w) ? 1 : 0;
    }
}

}  // namespace luz::bench::embree
