// The Embree side-by-side tracer's scene and its per-ray building blocks (internal to bench/).
//
// What it must reproduce is Luz's ray tree, not Luz's code: the camera rule, the local model
// with a shadow ray only where <N,L> > 0, the combination weights (LuzMaterial, resolved from
// scene.h's table by the host's device_material), the depth limit, the weight cut-off, total
// internal reflection folding the transmitted weight into the mirror ray, and spawned rays
// offset off the surface by the hit point's error bound (pbrt-v4's rule and the kernels' bounds
// per kind: kernels/geom/offset.h itself, through support/float_offset.h). Intersection is Embree's: triangles and
// spheres (RTC_GEOMETRY_TYPE_SPHERE_POINT) natively, cones as user geometry, infinite planes tested outside Embree as
// Luz tests them outside its BVH.
#pragma once

#include "geom/cone.h"  // kernels/: cone_surface, compiled as C++
#include "scene/scene.h"
#include "shared/types.h"
#include "support/float_offset.h"

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace luz::bench::embree {

using v3 = glm::vec3;

// Geometry ids are the LUZ_KIND_* of the primitive kind, so a hit's kind is its geomID.
inline constexpr unsigned kGeomSphere = LUZ_KIND_SPHERE, kGeomTriangle = LUZ_KIND_TRIANGLE, kGeomCone = LUZ_KIND_CONE;
inline constexpr float kInf = std::numeric_limits<float>::infinity();

struct LightPoint {
    v3 position{0.0f};   // at_infinity: the unit direction towards the light
    v3 intensity{0.0f};  // Il of this point (the light's over its sample count)
    v3 attenuation{1.0f, 0.0f, 0.0f};
    bool at_infinity = false;
};

struct SphereData {
    v3 centre;
    float radius;
    int material;
};
struct TriangleData {
    v3 p0, p1, p2;
    int normal[3];  // vertex-normal indices, or -1
    int material;
};
struct ConeData {
    v3 base, axis;        // axis unit
    float height, r0, k;  // radius r0 + k·s at height s
    float base_radius, apex_radius;
    v3 apex;
    int material;
};
struct PlaneData {
    v3 normal;
    float offset;  // dot(normal, point)
    int material;
};

struct World {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<SphereData> spheres;      // scene order (Embree's primID)
    std::vector<TriangleData> triangles;  // Scene::meshes flattened (one Embree geometry)
    std::vector<v3> normals;
    std::vector<ConeData> cones;
    std::vector<PlaneData> planes;
    std::vector<LuzMaterial> materials;
    std::vector<LightPoint> lights;
    LuzGlobals globals{};  // the camera as Luz uploads it
    v3 background{0.0f}, ambient{0.0f};
    int max_depth = 1;
    float cutoff = 0.0f;
    bool transparent_shadows = false;      // some occluder lets light through (and not opaque_shadows)
    std::vector<char> material_transmits;  // per material: shadow_trans has a positive channel
};

struct THit {
    float t = 0.0f, u = 0.0f, v = 0.0f;
    int kind = -1;  // -1: miss
    int index = 0;
};

// ---- rays --------------------------------------------------------------------------------

inline v3 camera_direction(const LuzGlobals& g, float sx, float sy) {
    const float x = 2.0f * sx / static_cast<float>(g.width) - 1.0f;
    const float y = 1.0f - 2.0f * sy / static_cast<float>(g.height);
    const v3 d = v3(g.forward.x, g.forward.y, g.forward.z) + v3(g.right.x, g.right.y, g.right.z) * x +
                 v3(g.up.x, g.up.y, g.up.z) * y;
    return d * (1.0f / std::sqrt(glm::dot(d, d)));
}

inline v3 safe_normalize(v3 v) {
    const float l2 = glm::dot(v, v);
    return l2 > 0.0f ? v * (1.0f / std::sqrt(l2)) : v;
}

inline float max3(v3 v) { return std::fmax(v.x, std::fmax(v.y, v.z)); }

using luz::bench::offset_origin;

inline v3 spawn_origin(v3 p, v3 ng, v3 err, v3 dir) {
    return offset_origin(p, glm::dot(dir, ng) >= 0.0f ? ng : -ng, err);
}

inline void init_ray(RTCRay& r, v3 o, v3 d, float tmax) {
    r.org_x = o.x;
    r.org_y = o.y;
    r.org_z = o.z;
    r.tnear = 0.0f;
    r.dir_x = d.x;
    r.dir_y = d.y;
    r.dir_z = d.z;
    r.time = 0.0f;
    r.tfar = tmax;
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
}

// ---- planes (outside Embree) --------------------------------------------------------------

inline bool plane_t(const PlaneData& p, v3 o, v3 d, float tmax, float* t) {
    const float denom = glm::dot(p.normal, d);
    if (denom == 0.0f) return false;
    const float tt = (p.offset - glm::dot(p.normal, o)) / denom;
    if (!(tt > 0.0f && tt < tmax)) return false;
    *t = tt;
    return true;
}

inline void planes_closest(const World& w, v3 o, v3 d, THit& h, float tmax) {
    for (std::size_t i = 0; i < w.planes.size(); ++i) {
        float t;
        if (plane_t(w.planes[i], o, d, tmax, &t)) {
            tmax = t;
            h.t = t;
            h.u = h.v = 0.0f;
            h.kind = LUZ_KIND_PLANE;
            h.index = static_cast<int>(i);
        }
    }
}

inline bool planes_block(const World& w, v3 o, v3 d, float tmax) {
    for (const PlaneData& p : w.planes) {
        float t;
        if (plane_t(p, o, d, tmax, &t)) return true;
    }
    return false;
}

// ---- single-ray queries -----------------------------------------------------------------

inline THit closest1(const World& w, RTCIntersectContext* ctx, v3 o, v3 d, float tmax) {
    RTCRayHit rh;
    init_ray(rh.ray, o, d, tmax);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(w.scene, ctx, &rh);
    THit h;
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        h.t = rh.ray.tfar;
        h.u = rh.hit.u;
        h.v = rh.hit.v;
        h.kind = static_cast<int>(rh.hit.geomID);
        h.index = static_cast<int>(rh.hit.primID);
        tmax = h.t;
    }
    if (!w.planes.empty()) planes_closest(w, o, d, h, tmax);
    return h;
}

inline bool occluded1(const World& w, RTCIntersectContext* ctx, v3 o, v3 d, float tmax) {
    if (!w.planes.empty() && planes_block(w, o, d, tmax)) return true;
    RTCRay r;
    init_ray(r, o, d, tmax);
    rtcOccluded1(w.scene, ctx, &r);
    return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

// ---- surfaces -----------------------------------------------------------------------------

struct Surface {
    v3 p, ng, ns, err;  // err: p's error bound (geom/offset.h)
    int material = 0;
    bool entering = true;
    int kind = 0, index = 0;
    float b1 = 0.0f, b2 = 0.0f;
};

inline float3 to_float3(v3 v) { return make_float3(v.x, v.y, v.z); }

inline Surface surface_at(const World& w, v3 o, v3 d, const THit& h) {
    Surface sf;
    sf.kind = h.kind;
    sf.index = h.index;
    sf.b1 = h.u;
    sf.b2 = h.v;
    v3 n(0.0f, 0.0f, 1.0f), ns;
    switch (h.kind) {
        case LUZ_KIND_SPHERE: {
            const SphereData& s = w.spheres[static_cast<std::size_t>(h.index)];
            n = safe_normalize(o + d * h.t - s.centre);  // re-projected, as Luz does
            sf.p = s.centre + n * s.radius;
            sf.err = sphere_point_error(sf.p, n, s.radius);
            ns = n;
            sf.material = s.material;
            break;
        }
        case LUZ_KIND_TRIANGLE: {
            const TriangleData& t = w.triangles[static_cast<std::size_t>(h.index)];
            const float b0 = 1.0f - h.u - h.v;
            sf.p = t.p0 * b0 + t.p1 * h.u + t.p2 * h.v;
            sf.err = triangle_point_error(t.p0, t.p1, t.p2);
            n = safe_normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
            ns = n;
            sf.material = t.material;
            if (t.normal[0] >= 0 && w.materials[static_cast<std::size_t>(t.material)].shading != LUZ_SHADE_FLAT) {
                const v3 i = safe_normalize(w.normals[static_cast<std::size_t>(t.normal[0])] * b0 +
                                            w.normals[static_cast<std::size_t>(t.normal[1])] * h.u +
                                            w.normals[static_cast<std::size_t>(t.normal[2])] * h.v);
                if (glm::dot(i, i) > 0.0f) ns = i;
            }
            break;
        }
        case LUZ_KIND_CONE: {
            const ConeData& c = w.cones[static_cast<std::size_t>(h.index)];
            // Put back onto the cone as the kernels do (geom/cone.h, compiled as C++).
            float3 cn;
            const float3 q =
                ::cone_surface(make_float4(c.base.x, c.base.y, c.base.z, c.base_radius),
                               make_float4(c.apex.x, c.apex.y, c.apex.z, c.apex_radius), to_float3(o + d * h.t), &cn);
            sf.p = v3(q.x, q.y, q.z);
            sf.err = cone_point_error(c.base, c.apex, c.base_radius, c.apex_radius);
            n = v3(cn.x, cn.y, cn.z);
            ns = n;
            sf.material = c.material;
            break;
        }
        default: {  // plane
            const PlaneData& pl = w.planes[static_cast<std::size_t>(h.index)];
            n = pl.normal;
            const v3 p = o + d * h.t;
            sf.p = p - n * (glm::dot(n, p) - pl.offset);
            sf.err = plane_point_error(sf.p);
            ns = n;
            sf.material = pl.material;
            break;
        }
    }
    sf.entering = glm::dot(n, d) < 0.0f;
    sf.ng = sf.entering ? n : -n;
    sf.ns = sf.entering ? ns : -ns;
    return sf;
}

// ---- local shading ------------------------------------------------------------------------

inline float specular_term(int model, float ns, v3 n, v3 l, v3 v) {
    float c;
    if (model == LUZ_SPEC_BLINN) {
        const v3 h = l + v;
        const float h2 = glm::dot(h, h);
        if (!(h2 > 1e-30f)) return 0.0f;
        c = glm::dot(n, h) / std::sqrt(h2);
    } else {
        const v3 r = n * (2.0f * glm::dot(n, l)) - l;
        c = glm::dot(r, v);
    }
    if (!(c > 0.0f)) return 0.0f;
    return std::exp2(ns * std::log2(std::fmin(c, 1.0f)));
}

inline v3 xyz(const float4& f) { return v3(f.x, f.y, f.z); }

// What reaches `origin` from the light along dir up to tmax, walking transparent occluders as
// Luz does (each segment one shadow ray). Single rays only.
inline v3 shadow_walk(const World& w, RTCIntersectContext* ctx, v3 o, v3 d, float tmax, std::uint64_t* shadow_rays) {
    v3 through(1.0f);
    for (int hop = 0; hop < 64; ++hop) {
        ++*shadow_rays;
        const THit h = closest1(w, ctx, o, d, tmax);
        if (h.kind < 0) return through;
        const Surface sf = surface_at(w, o, d, h);
        through *= xyz(w.materials[static_cast<std::size_t>(sf.material)].shadow_trans);
        if (!(max3(through) > 0.0f)) return v3(0.0f);
        const v3 next = spawn_origin(sf.p, sf.ng, sf.err, d);
        tmax -= glm::dot(next - o, d);
        o = next;
        if (!(tmax > 0.0f)) return through;
    }
    return through;
}

// The Sink receives every shadow ray: `Immediate` sinks trace it now and return what gets
// through (the term is then evaluated only for lit samples, as Luz does); deferred sinks queue
// it with its unblocked contribution for a packet query later.
//   struct Sink { static constexpr bool kImmediate; v3 trace(o, d, tmax); void defer(o, d, tmax, v3 c); };
template <class Sink>
inline v3 illuminate(const World& w, const LuzMaterial& m, v3 p, v3 n, v3 ng, v3 err, v3 v, v3 scale, Sink& sink) {
    const v3 colour = xyz(m.ka) * w.ambient * scale;
    const v3 front = offset_origin(p, ng, err), back = offset_origin(p, -ng, err);
    const bool specular = m.ks.x > 0.0f || m.ks.y > 0.0f || m.ks.z > 0.0f;
    for (const LightPoint& l : w.lights) {
        v3 to_light;
        float dist;
        if (l.at_infinity) {
            to_light = l.position;
            dist = kInf;
        } else {
            to_light = l.position - p;
            dist = std::sqrt(glm::dot(to_light, to_light));
            if (!(dist > 0.0f)) continue;
            to_light *= 1.0f / dist;
        }
        const float ndotl = glm::dot(n, to_light);
        if (!(ndotl > 0.0f)) continue;
        const v3 origin = glm::dot(to_light, ng) >= 0.0f ? front : back;
        const float tmax = dist * kShadowEnd;
        auto contribution = [&] {
            v3 term = xyz(m.kd) * ndotl;
            if (specular) term += xyz(m.ks) * specular_term(m.specular, m.ka.w, n, to_light, v);
            float f = 1.0f;
            if (!l.at_infinity) {
                const float denom = l.attenuation.x + l.attenuation.y * dist + l.attenuation.z * dist * dist;
                f = denom > 1.0f ? 1.0f / denom : 1.0f;
            }
            return l.intensity * term * f * scale;
        };
        if constexpr (Sink::kImmediate) {
            const v3 through = sink.trace(origin, to_light, tmax);
            if (max3(through) > 0.0f) sink.add(through * contribution());
        } else {
            sink.defer(origin, to_light, tmax, contribution());
        }
    }
    return colour;
}

// Local shading of a hit (Gouraud at the three vertices, as Luz and the reference do).
template <class Sink>
inline v3 shade_local(const World& w, const Surface& sf, v3 ray_o, v3 ray_d, v3 scale, Sink& sink) {
    const LuzMaterial& m = w.materials[static_cast<std::size_t>(sf.material)];
    if (sf.kind == LUZ_KIND_TRIANGLE && m.shading == LUZ_SHADE_GOURAUD) {
        const TriangleData& t = w.triangles[static_cast<std::size_t>(sf.index)];
        if (t.normal[0] >= 0) {
            const v3 p[3] = {t.p0, t.p1, t.p2};
            const float b[3] = {1.0f - sf.b1 - sf.b2, sf.b1, sf.b2};
            const float side = sf.entering ? 1.0f : -1.0f;
            v3 colour(0.0f);
            for (int k = 0; k < 3; ++k) {
                const v3 nk = w.normals[static_cast<std::size_t>(t.normal[k])] * side;
                colour += illuminate(w, m, p[k], nk, sf.ng, sf.err, safe_normalize(ray_o - p[k]), scale * b[k], sink);
            }
            return colour;
        }
    }
    return illuminate(w, m, sf.p, sf.ns, sf.ng, sf.err, -ray_d, scale, sink);
}

// ---- the ray tree -------------------------------------------------------------------------

inline bool worth_tracing(const World& w, v3 weight) {
    const float m = max3(weight);
    return m > 0.0f && (w.cutoff > 0.0f ? m >= w.cutoff : true);
}

struct Child {
    v3 o, d, weight;
};

// The mirror and transmitted rays of a hit whose ray had accumulated weight `weight`, as Luz's
// trace loop spawns them (the caller checks the depth limit first).
template <class Push>
inline void spawn_children(const World& w, const Surface& sf, v3 d, v3 weight, Push&& push, std::uint64_t* reflected,
                           std::uint64_t* refracted) {
    const LuzMaterial& m = w.materials[static_cast<std::size_t>(sf.material)];
    v3 mirror_weight = xyz(m.w_mirror);
    if (m.transmission != LUZ_TRANS_NONE) {
        v3 dir = d;
        bool transmitted = true;
        if (m.transmission == LUZ_TRANS_REFRACT) {
            const float eta = sf.entering ? 1.0f / m.ks.w : m.ks.w;
            const float cos_i = -glm::dot(sf.ns, d);
            const float k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
            transmitted = k >= 0.0f;
            if (transmitted)
                dir = safe_normalize(d * eta + sf.ns * (eta * cos_i - std::sqrt(k)));
            else
                mirror_weight += xyz(m.w_trans);  // total internal reflection
        }
        const v3 wt = weight * xyz(m.w_trans);
        if (transmitted && worth_tracing(w, wt)) {
            push(Child{spawn_origin(sf.p, sf.ng, sf.err, dir), dir, wt});
            ++*refracted;
        }
    }
    const v3 wm = weight * mirror_weight;
    if (worth_tracing(w, wm)) {
        const v3 dir = safe_normalize(d - sf.ns * (2.0f * glm::dot(sf.ns, d)));
        push(Child{spawn_origin(sf.p, sf.ng, sf.err, dir), dir, wm});
        ++*reflected;
    }
}

}  // namespace luz::bench::embree
