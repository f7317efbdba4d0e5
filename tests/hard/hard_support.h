// What the hard-case tests share: a checked kernel render (no NaN or Inf in the film, no bad
// sample), small scene builders, rays as both engines take them, and the kernels' own spawned-ray
// origin computed on the host from the kernels' headers (kernels/geom/offset.h compiled as C++).
#pragma once

#include "util/device.h"
#include "util/image_check.h"
#include "util/rays.h"
#include "util/scenes.h"
#include "util/stages.h"

#include "reference/reference.h"
#include "render/renderer.h"
#include "scene/load.h"

#include <gtest/gtest.h>

namespace luz::test {

// Renders and asserts the film is finite and bad_samples == 0 (every render of the hard cases).
inline Image checked_render(KernelRenderer& r, KernelRenderStats* stats_out = nullptr) {
    KernelRenderStats stats;
    Image image = r.render(&stats);
    EXPECT_EQ(non_finite_values(image), 0u);
    EXPECT_EQ(stats.bad_samples, 0u);
    if (stats_out) *stats_out = stats;
    return image;
}

inline Image checked_reference(const ref::Renderer<double>& r, ref::RayCounts* counts_out = nullptr) {
    ref::RayCounts counts;
    Image image = r.render(&counts);
    EXPECT_EQ(non_finite_values(image), 0u);
    EXPECT_EQ(counts.invalid, 0u);
    if (counts_out) *counts_out = counts;
    return image;
}

inline Material diffuse(Color kd, Color ka = Color(0.1)) {
    Material m;
    m.ka = ka;
    m.kd = kd;
    m.ks = Color(0.0);
    return m;
}

inline Plane make_plane(glm::dvec3 point, glm::dvec3 normal, int material) {
    Plane p;
    p.point = point;
    p.normal = glm::normalize(normal);
    const glm::dvec3 helper = std::abs(p.normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    p.u_axis = glm::normalize(helper - glm::dot(helper, p.normal) * p.normal);
    p.v_axis = glm::cross(p.normal, p.u_axis);
    p.material = material;
    return p;
}

inline Light point_light(glm::dvec3 p, Color i) {
    Light l;
    l.kind = LightKind::Point;
    l.position = p;
    l.intensity = i;
    return l;
}

inline ref::Ray<double> reference_ray(const TestRay& t) {
    ref::Ray<double> r;
    r.origin = t.o;
    r.direction = t.d;
    r.tmax = t.tmax;
    return r;
}

inline glm::dvec3 xyz(const float4& v) { return {v.x, v.y, v.z}; }

}  // namespace luz::test
