#include "support/shadow_rays.h"

#include "support/float_offset.h"
#include "util/error.h"
#include "world.h"

#include <limits>

namespace luz::bench {

ref::Ray<double> to_reference_ray(const LuzRay& r) {
    ref::Ray<double> out;
    out.origin = glm::dvec3(r.origin.x, r.origin.y, r.origin.z);
    out.direction = glm::normalize(glm::dvec3(r.direction.x, r.direction.y, r.direction.z));
    out.tmin = r.origin.w;
    out.tmax = r.direction.w;
    return out;
}

std::vector<std::optional<ref::Hit<double>>> reference_hits(const ref::Renderer<double>& ref,
                                                            const std::vector<LuzRay>& rays,
                                                            const std::vector<float4>& points) {
    std::vector<std::optional<ref::Hit<double>>> hits(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i)
        hits[i] =
            ref.intersect(to_reference_ray(rays[i]), static_cast<int>(points[i].z), static_cast<int>(points[i].w));
    return hits;
}

ShadowRaySet shadow_rays(const ref::Renderer<double>& ref, const std::vector<LuzRay>& eye_rays,
                         const std::vector<std::optional<ref::Hit<double>>>& hits, const std::vector<float4>& points) {
    const Scene& scene = ref.scene();
    if (!scene.instances.empty())  // the error bounds below are per world triangle
        throw UserError(scene.source, 0,
                        "the shadow-ray sets read world-space meshes: load the scene with \"instancing\": false");
    std::vector<ref::LightPoint<double>> lights;
    for (const Light& l : scene.lights)
        for (const auto& p : ref::sample_light<double>(l)) lights.push_back(p);
    // Per triangle (flattened), its hit points' error bound, as the kernels take it from the
    // float vertices they were uploaded as.
    std::vector<glm::vec3> triangle_err;
    for (const Mesh& mesh : scene.meshes)
        for (const glm::ivec3& t : mesh.triangles) {
            const auto vertex = [&](int k) { return glm::vec3(mesh.positions[static_cast<std::size_t>(t[k])]); };
            triangle_err.push_back(triangle_point_error(vertex(0), vertex(1), vertex(2)));
        }
    ShadowRaySet set;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        if (!hits[i]) continue;
        const ref::Hit<double>& h = *hits[i];
        const ref::Ray<double> eye = to_reference_ray(eye_rays[i]);
        const Material& m = scene.materials[static_cast<std::size_t>(h.material)];
        const bool smooth = h.kind == ref::Kind::Triangle && m.shading != MeshShading::Flat;
        const double side = glm::dot(eye.direction, h.geometric_normal) > 0 ? -1.0 : 1.0;
        const glm::dvec3 n = side * (smooth ? h.shading_normal : h.geometric_normal);
        // The origin in float, off the surface by the float rule (the reference's own offsets are
        // ~1e-14 relative: in float they would round back onto the surface).
        const glm::vec3 p(h.point), ng(side * h.geometric_normal);
        glm::vec3 err;
        switch (h.kind) {
            case ref::Kind::Sphere: {
                const Sphere& s = scene.spheres[static_cast<std::size_t>(h.index)];
                err = sphere_point_error(p, glm::vec3(h.geometric_normal), static_cast<float>(s.radius));
                break;
            }
            case ref::Kind::Triangle:
                err = triangle_err[static_cast<std::size_t>(h.index)];
                break;
            case ref::Kind::Cone: {
                const Cone& c = scene.cones[static_cast<std::size_t>(h.index)];
                err = cone_point_error(glm::vec3(c.base), glm::vec3(c.apex), static_cast<float>(c.base_radius),
                                       static_cast<float>(c.apex_radius));
                break;
            }
            case ref::Kind::Plane:
                err = plane_point_error(p);
                break;
        }
        for (const auto& light : lights) {
            glm::dvec3 l = light.position;
            double d = std::numeric_limits<double>::infinity();
            if (!light.at_infinity) {
                const glm::dvec3 to = light.position - h.point;
                d = glm::length(to);
                if (!(d > 0)) continue;
                l = to / d;
            }
            if (!(glm::dot(n, l) > 0)) continue;
            const glm::vec3 o = offset_origin(p, glm::dot(l, h.geometric_normal * side) >= 0.0 ? ng : -ng, err);
            const glm::vec3 lf(l);
            const float tmax = light.at_infinity ? std::numeric_limits<float>::infinity()
                                                 : glm::length(glm::vec3(light.position) - o) * kShadowEnd;
            LuzRay r;
            r.origin = make_float4(o.x, o.y, o.z, 0.0f);
            r.direction = make_float4(lf.x, lf.y, lf.z, tmax);
            set.rays.push_back(r);
            set.pixels.push_back(int2{static_cast<int>(points[i].z), static_cast<int>(points[i].w)});
        }
    }
    return set;
}

}  // namespace luz::bench
