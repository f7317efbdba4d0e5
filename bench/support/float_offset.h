// Spawned-ray origins in float for the benchmarks (the shadow-ray set, the Embree tracer's
// spawned rays): the kernels' own rule and error bounds, kernels/geom/offset.h compiled as C++
// (as tests/hard does), behind glm types, so the benchmarks cannot drift from the kernels. An
// earlier copy here kept a rule the kernels had left (16 ULPs everywhere, a fixed 1/65536 below
// 1/32), and the Embree tracer no longer traced Luz's ray tree as it said (issue 15); the
// per-kind magnitudes restated here after that have moved into offset.h too.
//
// The Embree tracer computes in float throughout: for the scenes whose spheres the kernels
// compute in double (LUZ_SPHERE_FP64, scene/features.h) it traces the float kernels' tree.
#pragma once

#include "geom/offset.h"  // kernels/: offset_ray_origin and the error bounds per kind

#include <glm/glm.hpp>

#include <cmath>

namespace luz::bench {

inline float3 to_f3(glm::vec3 v) { return make_float3(v.x, v.y, v.z); }
inline glm::vec3 to_glm(float3 v) { return glm::vec3(v.x, v.y, v.z); }

// The origin of a ray leaving p (error bound err) on the side of the unit normal n.
inline glm::vec3 offset_origin(glm::vec3 p, glm::vec3 n, glm::vec3 err) {
    return to_glm(::offset_ray_origin(to_f3(p), to_f3(n), to_f3(err)));
}

// ---- the hit point's error bound, per kind (kernels/stages/surface.h calls the same) ---------

inline glm::vec3 sphere_point_error(glm::vec3 p, glm::vec3 n, float radius) {
    return to_glm(::sphere_point_error(to_f3(p), to_f3(n), radius));
}
inline glm::vec3 triangle_point_error(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
    return to_glm(::triangle_point_error(to_f3(p0), to_f3(p1), to_f3(p2)));
}
inline glm::vec3 cone_point_error(glm::vec3 base, glm::vec3 apex, float base_radius, float apex_radius) {
    return to_glm(::cone_point_error(to_f3(base), to_f3(apex), base_radius, apex_radius));
}
inline glm::vec3 plane_point_error(glm::vec3 p) { return to_glm(::plane_point_error(to_f3(p))); }

// Shadow rays stop this fraction short of the light (LUZ_SHADOW_END of kernels/stages/shade.h,
// another OpenCL-only header).
inline constexpr float kShadowEnd = 1.0f - 1e-4f;

}  // namespace luz::bench
