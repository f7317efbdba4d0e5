// The Embree scene of a luz::Scene: triangles and spheres as Embree's own geometry, cones as
// user geometry, planes kept outside (embree_world.h), materials and lights in Luz's float form.
#include "embree/embree_scene.h"

#include "render/device_scene.h"
#include "scene/features.h"
#include "util/error.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

namespace luz::bench::embree {

namespace {

v3 f3(const glm::dvec3& v) { return v3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)); }

float radical_inverse2(std::uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x55555555u) << 1) | ((i & 0xAAAAAAAAu) >> 1);
    i = ((i & 0x33333333u) << 2) | ((i & 0xCCCCCCCCu) >> 2);
    i = ((i & 0x0F0F0F0Fu) << 4) | ((i & 0xF0F0F0F0u) >> 4);
    i = ((i & 0x00FF00FFu) << 8) | ((i & 0xFF00FF00u) >> 8);
    return static_cast<float>(i >> 8) * (1.0f / 16777216.0f);
}

// scene.h "Lights": point and directional lights as one point, area lights at their Hammersley
// points with Il/N each (computed in float, as the kernels compute them).
std::vector<LightPoint> light_points(const Scene& scene) {
    std::vector<LightPoint> out;
    for (const Light& l : scene.lights) {
        const v3 atten(static_cast<float>(l.attenuation.a0), static_cast<float>(l.attenuation.a1),
                       static_cast<float>(l.attenuation.a2));
        if (l.kind == LightKind::Point) {
            out.push_back(LightPoint{f3(l.position), f3(l.intensity), atten, false});
            continue;
        }
        if (l.kind == LightKind::Directional) {
            out.push_back(LightPoint{f3(glm::normalize(-l.direction)), f3(l.intensity), atten, true});
            continue;
        }
        const int n = std::max(1, l.samples);
        const v3 il = f3(l.intensity / double(n));
        for (int i = 0; i < n; ++i) {
            const float s = (static_cast<float>(i) + 0.5f) / static_cast<float>(n),
                        t = radical_inverse2(static_cast<std::uint32_t>(i));
            v3 p;
            if (l.kind == LightKind::Rectangle) {
                p = f3(l.position) + f3(l.edge_u) * s + f3(l.edge_v) * t;
            } else {
                const float z = 1.0f - 2.0f * s, r = std::sqrt(std::fmax(0.0f, 1.0f - z * z));
                const float phi = 2.0f * 3.14159265358979f * t;
                p = f3(l.position) + v3(r * std::cos(phi), r * std::sin(phi), z) * static_cast<float>(l.radius);
            }
            out.push_back(LightPoint{p, il, atten, false});
        }
    }
    return out;
}

// ---- cones: user geometry (the stable quadratic of an open truncated cone, in float) -------

bool cone_hit(const ConeData& c, v3 o, v3 d, float tmin, float tmax, float* t_out) {
    const v3 w = o - c.base;
    const float wa = glm::dot(w, c.axis), da = glm::dot(d, c.axis);
    const v3 wp = w - c.axis * wa, dp = d - c.axis * da;
    const float rw = c.r0 + c.k * wa;
    const float qa = glm::dot(dp, dp) - c.k * c.k * da * da;
    const float qb = glm::dot(wp, dp) - c.k * rw * da;
    const float qc = glm::dot(wp, wp) - rw * rw;
    float t0, t1;
    if (qa == 0.0f) {
        if (qb == 0.0f) return false;
        t0 = t1 = -qc / (2.0f * qb);
    } else {
        const float disc = qb * qb - qa * qc;
        if (!(disc >= 0.0f)) return false;
        const float q = -(qb + std::copysign(std::sqrt(disc), qb));
        if (q == 0.0f) {
            t0 = t1 = 0.0f;
        } else {
            t0 = qc / q;
            t1 = q / qa;
        }
        if (t0 > t1) std::swap(t0, t1);
    }
    for (float tc : {t0, t1}) {
        if (!(tc > tmin && tc < tmax)) continue;
        const float s = wa + tc * da;
        if (s < 0.0f || s > c.height || c.r0 + c.k * s < 0.0f) continue;
        *t_out = tc;
        return true;
    }
    return false;
}

void cone_bounds(const RTCBoundsFunctionArguments* args) {
    const World& w = *static_cast<const World*>(args->geometryUserPtr);
    const ConeData& c = w.cones[args->primID];
    const v3 spread = glm::sqrt(glm::max(v3(0.0f), v3(1.0f) - c.axis * c.axis));
    const v3 lo = glm::min(c.base - spread * c.base_radius, c.apex - spread * c.apex_radius);
    const v3 hi = glm::max(c.base + spread * c.base_radius, c.apex + spread * c.apex_radius);
    const v3 pad = 1e-5f * (glm::abs(hi - lo) + glm::abs(lo) + glm::abs(hi));
    RTCBounds* b = args->bounds_o;
    b->lower_x = lo.x - pad.x;
    b->lower_y = lo.y - pad.y;
    b->lower_z = lo.z - pad.z;
    b->upper_x = hi.x + pad.x;
    b->upper_y = hi.y + pad.y;
    b->upper_z = hi.z + pad.z;
}

void cone_intersect(const RTCIntersectFunctionNArguments* args) {
    const World& w = *static_cast<const World*>(args->geometryUserPtr);
    const ConeData& c = w.cones[args->primID];
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const v3 o(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i));
        const v3 d(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i));
        float t;
        if (!cone_hit(c, o, d, RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i), &t)) continue;
        RTCRayN_tfar(ray, args->N, i) = t;
        RTCHitN_Ng_x(hit, args->N, i) = 0.0f;
        RTCHitN_Ng_y(hit, args->N, i) = 0.0f;
        RTCHitN_Ng_z(hit, args->N, i) = 1.0f;
        RTCHitN_u(hit, args->N, i) = 0.0f;
        RTCHitN_v(hit, args->N, i) = 0.0f;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

void cone_occluded(const RTCOccludedFunctionNArguments* args) {
    const World& w = *static_cast<const World*>(args->geometryUserPtr);
    const ConeData& c = w.cones[args->primID];
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const v3 o(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                   RTCRayN_org_z(args->ray, args->N, i));
        const v3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                   RTCRayN_dir_z(args->ray, args->N, i));
        float t;
        if (cone_hit(c, o, d, RTCRayN_tnear(args->ray, args->N, i), RTCRayN_tfar(args->ray, args->N, i), &t))
            RTCRayN_tfar(args->ray, args->N, i) = -kInf;
    }
}

// Embree's allocations, for the memory comparison with Luz's device layout.
bool memory_monitor(void* user, ssize_t bytes, bool /*post*/) {
    static_cast<std::atomic<long long>*>(user)->fetch_add(bytes);
    return true;
}

void check_device(RTCDevice device, const char* what) {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
        throw InternalError(std::string("Embree: ") + what + " failed (RTCError " + std::to_string(int(e)) + ")");
}

}  // namespace

BuiltWorld build_world(const Scene& scene, bool robust, bool high_quality) {
    if (!scene.instances.empty())
        throw UserError(scene.source, 0,
                        "the Embree tracer reads world-space meshes: give it the scene with \"instancing\": false");
    BuiltWorld out;
    out.world = std::make_unique<World>();
    out.memory = std::make_unique<std::atomic<long long>>(0);
    World& w = *out.world;

    for (const Material& m : scene.materials) {
        if (m.transparency == Transparency::Mask && m.kt > 0.0)
            throw UserError(scene.source, 0, "the Embree tracer does not implement screen-door (mask) materials");
        w.materials.push_back(device_material(m, scene));
        const float4 st = w.materials.back().shadow_trans;
        w.material_transmits.push_back(st.x > 0.0f || st.y > 0.0f || st.z > 0.0f);
    }
    w.lights = light_points(scene);
    w.globals = make_globals(scene);
    w.background = f3(scene.background);
    w.ambient = f3(scene.ambient);
    w.max_depth = scene.max_depth;
    w.cutoff = static_cast<float>(scene.cutoff);
    w.transparent_shadows = analyse_features(scene).transparent_shadows;

    // LUZ_EMBREE_CONFIG: an Embree device configuration for experiments (docs/bench.md), e.g.
    // "tri_accel=bvh4.triangle4" (4-wide BVH, as Luz's) or "isa=sse4.2"; unset: Embree's defaults.
    const char* config = std::getenv("LUZ_EMBREE_CONFIG");
    w.device = rtcNewDevice(config && *config ? config : nullptr);
    if (!w.device) throw InternalError("Embree: rtcNewDevice failed");
    rtcSetDeviceMemoryMonitorFunction(w.device, memory_monitor, out.memory.get());
    w.scene = rtcNewScene(w.device);
    const RTCBuildQuality quality = high_quality ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
    rtcSetSceneBuildQuality(w.scene, quality);
    rtcSetSceneFlags(w.scene, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);

    if (!scene.spheres.empty()) {
        RTCGeometry g = rtcNewGeometry(w.device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), scene.spheres.size()));
        for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
            const Sphere& s = scene.spheres[i];
            w.spheres.push_back(SphereData{f3(s.centre), static_cast<float>(s.radius), s.material});
            v[4 * i] = w.spheres.back().centre.x;
            v[4 * i + 1] = w.spheres.back().centre.y;
            v[4 * i + 2] = w.spheres.back().centre.z;
            v[4 * i + 3] = w.spheres.back().radius;
        }
        rtcSetGeometryBuildQuality(g, quality);
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(w.scene, g, kGeomSphere);
        rtcReleaseGeometry(g);
    }

    const std::size_t tri_count = scene.triangle_count();
    if (tri_count > 0) {
        std::size_t vertex_count = 0;
        for (const Mesh& m : scene.meshes) vertex_count += m.positions.size();
        RTCGeometry g = rtcNewGeometry(w.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tri_count));
        std::size_t vbase = 0, t_out = 0;
        for (const Mesh& m : scene.meshes) {
            const int nbase = static_cast<int>(w.normals.size());
            for (const auto& n : m.normals) w.normals.push_back(f3(n));
            for (std::size_t i = 0; i < m.positions.size(); ++i) {
                const v3 p = f3(m.positions[i]);
                v[3 * (vbase + i)] = p.x;
                v[3 * (vbase + i) + 1] = p.y;
                v[3 * (vbase + i) + 2] = p.z;
            }
            for (std::size_t t = 0; t < m.triangles.size(); ++t, ++t_out) {
                const glm::ivec3 tri = m.triangles[t];
                idx[3 * t_out] = static_cast<unsigned>(vbase + static_cast<std::size_t>(tri.x));
                idx[3 * t_out + 1] = static_cast<unsigned>(vbase + static_cast<std::size_t>(tri.y));
                idx[3 * t_out + 2] = static_cast<unsigned>(vbase + static_cast<std::size_t>(tri.z));
                TriangleData d;
                d.p0 = f3(m.positions[static_cast<std::size_t>(tri.x)]);
                d.p1 = f3(m.positions[static_cast<std::size_t>(tri.y)]);
                d.p2 = f3(m.positions[static_cast<std::size_t>(tri.z)]);
                const bool normals = !m.triangle_normals.empty() && m.triangle_normals[t].x >= 0;
                for (int k = 0; k < 3; ++k) d.normal[k] = normals ? nbase + m.triangle_normals[t][k] : -1;
                d.material = m.material;
                w.triangles.push_back(d);
            }
            vbase += m.positions.size();
        }
        rtcSetGeometryBuildQuality(g, quality);
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(w.scene, g, kGeomTriangle);
        rtcReleaseGeometry(g);
    }

    if (!scene.cones.empty()) {
        for (const Cone& c : scene.cones) {
            ConeData d;
            d.base = f3(c.base);
            d.apex = f3(c.apex);
            const v3 h = d.apex - d.base;
            d.height = std::sqrt(glm::dot(h, h));
            d.axis = h * (1.0f / d.height);
            d.base_radius = static_cast<float>(c.base_radius);
            d.apex_radius = static_cast<float>(c.apex_radius);
            d.r0 = d.base_radius;
            d.k = (d.apex_radius - d.base_radius) / d.height;
            d.material = c.material;
            w.cones.push_back(d);
        }
        RTCGeometry g = rtcNewGeometry(w.device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(w.cones.size()));
        rtcSetGeometryUserData(g, &w);
        rtcSetGeometryBoundsFunction(g, cone_bounds, &w);
        rtcSetGeometryIntersectFunction(g, cone_intersect);
        rtcSetGeometryOccludedFunction(g, cone_occluded);
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(w.scene, g, kGeomCone);
        rtcReleaseGeometry(g);
    }

    for (const Plane& p : scene.planes)
        w.planes.push_back(PlaneData{f3(p.normal), static_cast<float>(glm::dot(p.normal, p.point)), p.material});

    const auto start = std::chrono::steady_clock::now();
    rtcCommitScene(w.scene);
    out.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    check_device(w.device, "building the scene");
    return out;
}

void release_world(World& w) {
    if (w.scene) rtcReleaseScene(w.scene);
    if (w.device) rtcReleaseDevice(w.device);
    w.scene = nullptr;
    w.device = nullptr;
}

}  // namespace luz::bench::embree
