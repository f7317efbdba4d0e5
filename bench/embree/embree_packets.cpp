// Packets: rtcIntersect4/8/16 and rtcOccluded4/8/16. A tile's eye rays go in packets of
// neighbouring samples (2×2, 4×2, 4×4 blocks: coherent, flagged so); the ray tree is walked
// breadth-first: each generation of rays is intersected packet by packet, shaded lane by lane,
// its shadow rays queued with the colour they carry if unblocked and then answered in packets,
// and its children form the next generation. Colours add up per eye ray, so the order does not
// change a count. Transparent shadow walks (rare, and sequential by nature) stay single rays.
#include "embree/embree_render.h"

#include <algorithm>

namespace luz::bench::embree {

namespace {

template <int N>
struct Api;
template <>
struct Api<4> {
    using RayHit = RTCRayHit4;
    using Ray = RTCRay4;
    static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, RayHit* r) { rtcIntersect4(v, s, c, r); }
    static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, Ray* r) { rtcOccluded4(v, s, c, r); }
    static constexpr int block_w = 2, block_h = 2;
};
template <>
struct Api<8> {
    using RayHit = RTCRayHit8;
    using Ray = RTCRay8;
    static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, RayHit* r) { rtcIntersect8(v, s, c, r); }
    static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, Ray* r) { rtcOccluded8(v, s, c, r); }
    static constexpr int block_w = 4, block_h = 2;
};
template <>
struct Api<16> {
    using RayHit = RTCRayHit16;
    using Ray = RTCRay16;
    static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, RayHit* r) { rtcIntersect16(v, s, c, r); }
    static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, Ray* r) { rtcOccluded16(v, s, c, r); }
    static constexpr int block_w = 4, block_h = 4;
};

template <class R>
void set_lane(R& r, int i, v3 o, v3 d, float tmax) {
    r.org_x[i] = o.x;
    r.org_y[i] = o.y;
    r.org_z[i] = o.z;
    r.tnear[i] = 0.0f;
    r.dir_x[i] = d.x;
    r.dir_y[i] = d.y;
    r.dir_z[i] = d.z;
    r.time[i] = 0.0f;
    r.tfar[i] = tmax;
    r.mask[i] = 0xFFFFFFFFu;
    r.id[i] = static_cast<unsigned>(i);
    r.flags[i] = 0;
}

// A lane the valid mask leaves out still gets a well-formed (empty) ray: on CPUs without
// AVX-512, Embree 3.13.5 runs the 16-wide calls through its 8-wide code, which (in Debian's
// build, assertions on) checked the left-out lanes too and aborted on stale data in them
// (bench.smoke on an AMD EPYC with AVX2: `all(valid, ray.valid())` in rtcOccluded16).
template <class R>
void set_idle_lane(R& r, int i) {
    set_lane(r, i, v3(0.0f), v3(0.0f, 0.0f, 1.0f), 0.0f);
}

struct QRay {
    v3 o, d, weight;
    int depth;
    std::uint32_t film;
};
struct QShadow {
    v3 o, d;
    float tmax;
    v3 contribution;
    std::uint32_t film;
};

struct DeferredSink {
    static constexpr bool kImmediate = false;
    std::vector<QShadow>& out;
    std::uint32_t film;
    std::uint64_t* shadow_rays;
    void defer(v3 o, v3 d, float tmax, v3 c) {
        ++*shadow_rays;
        out.push_back(QShadow{o, d, tmax, c, film});
    }
    v3 trace(v3, v3, float) { return v3(0.0f); }
    void add(v3) {}
};

struct WalkSink {  // transparent shadows: single rays, walked now
    static constexpr bool kImmediate = true;
    const World& w;
    RTCIntersectContext* ctx;
    std::uint64_t* shadow_rays;
    v3 sum{0.0f};
    v3 trace(v3 o, v3 d, float tmax) { return shadow_walk(w, ctx, o, d, tmax, shadow_rays); }
    void add(v3 c) { sum += c; }
    void defer(v3, v3, float, v3) {}
};

template <int N>
struct alignas(64) PacketTracer {
    using A = Api<N>;
    const World& w;
    RayCounts& counts;
    typename A::RayHit rh;
    typename A::Ray sr;
    alignas(64) int valid[N];
    RTCIntersectContext ctx;

    PacketTracer(const World& world, RayCounts& c) : w(world), counts(c) { rtcInitIntersectContext(&ctx); }

    // Closest hits of rays [first, first + n) of a list, with planes per lane.
    template <class Get>
    void intersect(std::size_t n, Get&& get, THit* out, bool coherent) {
        ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        for (int i = 0; i < N; ++i) {
            if (static_cast<std::size_t>(i) < n) {
                v3 o, d;
                float tmax;
                get(static_cast<std::size_t>(i), &o, &d, &tmax);
                set_lane(rh.ray, i, o, d, tmax);
                valid[i] = -1;
            } else {
                set_idle_lane(rh.ray, i);
                valid[i] = 0;
            }
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        }
        A::intersect(valid, w.scene, &ctx, &rh);
        for (std::size_t i = 0; i < n; ++i) {
            THit h;
            if (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) {
                h.t = rh.ray.tfar[i];
                h.u = rh.hit.u[i];
                h.v = rh.hit.v[i];
                h.kind = static_cast<int>(rh.hit.geomID[i]);
                h.index = static_cast<int>(rh.hit.primID[i]);
            }
            if (!w.planes.empty()) {
                const v3 o(rh.ray.org_x[i], rh.ray.org_y[i], rh.ray.org_z[i]);
                const v3 d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
                planes_closest(w, o, d, h, h.kind >= 0 ? h.t : rh.ray.tfar[i]);
            }
            out[i] = h;
        }
    }

    // Occlusion of n rays (planes first per lane; those lanes skip Embree).
    template <class Get>
    void occluded(std::size_t n, Get&& get, bool* blocked) {
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        bool any = false;
        for (int i = 0; i < N; ++i) {
            valid[i] = 0;
            set_idle_lane(sr, i);
            if (static_cast<std::size_t>(i) >= n) continue;
            v3 o, d;
            float tmax;
            get(static_cast<std::size_t>(i), &o, &d, &tmax);
            blocked[i] = !w.planes.empty() && planes_block(w, o, d, tmax);
            if (blocked[i]) continue;
            set_lane(sr, i, o, d, tmax);
            valid[i] = -1;
            any = true;
        }
        if (!any) return;
        A::occluded(valid, w.scene, &ctx, &sr);
        for (std::size_t i = 0; i < n; ++i)
            if (valid[i]) blocked[i] = sr.tfar[i] < 0.0f;
    }
};

template <int N>
void tile_packets(const World& w, TraceMode mode, const Film& film, const Tile& tile, RayCounts& counts) {
    using A = Api<N>;
    PacketTracer<N>* pt = new PacketTracer<N>(w, counts);  // aligned packet storage, off the stack
    std::unique_ptr<PacketTracer<N>> own(pt);
    const Camera& cam = *film.camera;
    const v3 eye = xyz(w.globals.eye);
    const bool whitted = mode == TraceMode::Whitted;

    // Eye rays in blocks of neighbouring samples.
    std::vector<QRay> queue, next;
    for (int by = tile.y0; by < tile.y1; by += A::block_h)
        for (int bx = tile.x0; bx < tile.x1; bx += A::block_w)
            for (int y = by; y < std::min(by + A::block_h, tile.y1); ++y)
                for (int x = bx; x < std::min(bx + A::block_w, tile.x1); ++x)
                    for (int k = 0; k < film.grid.per_sample; ++k) {
                        float sx, sy;
                        sample_point(cam, x, y, k, &sx, &sy);
                        queue.push_back(QRay{eye, camera_direction(w.globals, sx, sy), v3(1.0f), 1,
                                             static_cast<std::uint32_t>(film_index(film.grid, x, y, k))});
                    }
    counts.eye += queue.size();

    THit hits[N];
    std::vector<QShadow> shadows;
    bool coherent = true;
    while (!queue.empty()) {
        next.clear();
        shadows.clear();
        for (std::size_t first = 0; first < queue.size(); first += N) {
            const std::size_t n = std::min<std::size_t>(N, queue.size() - first);
            pt->intersect(
                n,
                [&](std::size_t i, v3* o, v3* d, float* tmax) {
                    *o = queue[first + i].o;
                    *d = queue[first + i].d;
                    *tmax = kInf;
                },
                hits, coherent);
            for (std::size_t i = 0; i < n; ++i) {
                const QRay& r = queue[first + i];
                const THit& h = hits[i];
                if (mode == TraceMode::Primary) {
                    film.hits[r.film] = h;
                    if (h.kind >= 0) ++counts.eye_hit;
                    continue;
                }
                float4& out = film.colours[r.film];
                if (h.kind < 0) {
                    const v3 bg = r.weight * w.background;
                    out.x += bg.x;
                    out.y += bg.y;
                    out.z += bg.z;
                    continue;
                }
                if (r.depth == 1) ++counts.eye_hit;
                const Surface sf = surface_at(w, r.o, r.d, h);
                const LuzMaterial& m = w.materials[static_cast<std::size_t>(sf.material)];
                const v3 scale = whitted ? r.weight * xyz(m.w_local) : v3(1.0f);
                v3 c;
                if (w.transparent_shadows) {
                    WalkSink sink{w, &pt->ctx, &counts.shadow};
                    c = shade_local(w, sf, r.o, r.d, scale, sink) + sink.sum;
                } else {
                    DeferredSink sink{shadows, r.film, &counts.shadow};
                    c = shade_local(w, sf, r.o, r.d, scale, sink);
                }
                out.x += c.x;
                out.y += c.y;
                out.z += c.z;
                if (!whitted || r.depth >= w.max_depth) continue;
                spawn_children(
                    w, sf, r.d, r.weight,
                    [&](const Child& ch) {
                        next.push_back(QRay{ch.o, ch.d, ch.weight, r.depth + 1, r.film});
                    },
                    &counts.reflected, &counts.refracted);
            }
        }
        // The generation's shadow rays, in packets.
        bool blocked[N];
        for (std::size_t first = 0; first < shadows.size(); first += N) {
            const std::size_t n = std::min<std::size_t>(N, shadows.size() - first);
            pt->occluded(
                n,
                [&](std::size_t i, v3* o, v3* d, float* tmax) {
                    *o = shadows[first + i].o;
                    *d = shadows[first + i].d;
                    *tmax = shadows[first + i].tmax;
                },
                blocked);
            for (std::size_t i = 0; i < n; ++i) {
                if (blocked[i]) continue;
                const QShadow& s = shadows[first + i];
                float4& out = film.colours[s.film];
                out.x += s.contribution.x;
                out.y += s.contribution.y;
                out.z += s.contribution.z;
            }
        }
        std::swap(queue, next);
        coherent = false;
    }
}

template <int N>
void closest_list(const World& w, const LuzRay* rays, std::size_t count, THit* out) {
    RayCounts unused;
    std::unique_ptr<PacketTracer<N>> pt(new PacketTracer<N>(w, unused));
    for (std::size_t first = 0; first < count; first += N) {
        const std::size_t n = std::min<std::size_t>(N, count - first);
        pt->intersect(
            n,
            [&](std::size_t i, v3* o, v3* d, float* tmax) {
                const LuzRay& r = rays[first + i];
                *o = xyz(r.origin);
                *d = xyz(r.direction);
                *tmax = r.direction.w;
            },
            out + first, true);
    }
}

template <int N>
void occluded_list(const World& w, const LuzRay* rays, std::size_t count, int* out) {
    RayCounts unused;
    std::unique_ptr<PacketTracer<N>> pt(new PacketTracer<N>(w, unused));
    bool blocked[N];
    for (std::size_t first = 0; first < count; first += N) {
        const std::size_t n = std::min<std::size_t>(N, count - first);
        pt->occluded(
            n,
            [&](std::size_t i, v3* o, v3* d, float* tmax) {
                const LuzRay& r = rays[first + i];
                *o = xyz(r.origin);
                *d = xyz(r.direction);
                *tmax = r.direction.w;
            },
            blocked);
        for (std::size_t i = 0; i < n; ++i) out[first + i] = blocked[i] ? 1 : 0;
    }
}

}  // namespace

void trace_tile_packets(const World& w, TraceMode mode, int packet, const Film& film, const Tile& tile,
                        RayCounts& counts) {
    switch (packet) {
        case 4:
            tile_packets<4>(w, mode, film, tile, counts);
            break;
        case 8:
            tile_packets<8>(w, mode, film, tile, counts);
            break;
        default:
            tile_packets<16>(w, mode, film, tile, counts);
            break;
    }
}

void closest_packets(const World& w, int packet, const LuzRay* rays, std::size_t count, THit* out) {
    switch (packet) {
        case 4:
            closest_list<4>(w, rays, count, out);
            break;
        case 8:
            closest_list<8>(w, rays, count, out);
            break;
        default:
            closest_list<16>(w, rays, count, out);
            break;
    }
}

void occluded_packets(const World& w, int packet, const LuzRay* rays, std::size_t count, int* out) {
    switch (packet) {
        case 4:
            occluded_list<4>(w, rays, count, out);
            break;
        case 8:
            occluded_list<8>(w, rays, count, out);
            break;
        default:
            occluded_list<16>(w, rays, count, out);
            break;
    }
}

}  // namespace luz::bench::embree
