// Spawned-ray origins in float for the benchmarks (the shadow-ray set, the Embree tracer's
// spawned rays): the kernels' own rule, kernels/geom/offset.h compiled as C++ (as tests/hard
// does), behind glm types, so the benchmarks cannot drift from it again. An earlier copy here
// kept a rule the kernels had left (16 ULPs everywhere, a fixed 1/65536 below 1/32), and the
// Embree tracer no longer traced Luz's ray tree as it said (issue 15).
//
// The magnitudes each kind of primitive offsets by are those of kernels/stages/surface.h, which
// is OpenCL-only for now and cannot be included here; the functions below restate them, one
// line each, next to the rule they feed. A change to surface.h's `sf.mag` lines must be made
// here too (the Embree tracer's ray counts, asserted equal to Luz's within 0.2 % in every
// benchmark run and in the bench.smoke test, are what notices a mismatch).
#pragma once

#include "geom/offset.h"  // kernels/: offset_ray_origin

#include <glm/glm.hpp>

#include <cmath>

namespace luz::bench {

inline glm::vec3 offset_origin(glm::vec3 p, glm::vec3 n, glm::vec3 mag) {
    const float3 o = ::offset_ray_origin(make_float3(p.x, p.y, p.z), make_float3(n.x, n.y, n.z),
                                         make_float3(mag.x, mag.y, mag.z));
    return glm::vec3(o.x, o.y, o.z);
}

// ---- the magnitude a hit point was computed from, per kind (kernels/stages/surface.h) ------

inline float max_component(glm::vec3 v) { return std::fmax(v.x, std::fmax(v.y, v.z)); }

// A sphere's point is re-projected from its centre: |c| + r (4 ULPs; its test rejects roots near 0).
inline glm::vec3 sphere_offset_mag(glm::vec3 centre, float radius) { return glm::abs(centre) + glm::vec3(radius); }

// A triangle's point comes from its barycentrics: 4x its vertices' largest coordinate (16 ULPs) in
// every direction.
inline glm::vec3 triangle_offset_mag(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
    const glm::vec3 m = glm::max(glm::abs(p0), glm::max(glm::abs(p1), glm::abs(p2)));
    return glm::vec3(4.0f * max_component(m));
}

// A cone's: 4x (its base's largest coordinate + its length + its larger radius).
inline glm::vec3 cone_offset_mag(glm::vec3 base, glm::vec3 apex, float base_radius, float apex_radius) {
    return glm::vec3(4.0f * (max_component(glm::abs(base)) + glm::length(apex - base) + std::fmax(base_radius, apex_radius)));
}

// A plane's point is projected onto it: 2x the point's largest coordinate (8 ULPs).
inline glm::vec3 plane_offset_mag(glm::vec3 p) { return glm::vec3(2.0f * max_component(glm::abs(p))); }

// Shadow rays stop this fraction short of the light (LUZ_SHADOW_END of kernels/stages/shade.h,
// another OpenCL-only header).
inline constexpr float kShadowEnd = 1.0f - 1e-4f;

}  // namespace luz::bench
