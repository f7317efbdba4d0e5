// The Renderer's scene: its geometry converted to Real, the light points, and the BVH.
#include "world.h"

#include "materials.h"

namespace luz::ref {

namespace {

template <class Real> Box<Real> sphere_box(const SphereShape<Real>& s) {
    Box<Real> b;
    b.grow(s.centre - Vec3<Real>(s.radius));
    b.grow(s.centre + Vec3<Real>(s.radius));
    return b.padded();
}

template <class Real> Box<Real> triangle_box(const TriangleShape<Real>& t) {
    Box<Real> b;
    for (const auto& p : t.p) b.grow(p);
    return b.padded();
}

// A cone's box is that of its two end discs: a disc of radius r about the unit axis a reaches
// r·sqrt(1 − a_i²) along coordinate i.
template <class Real> Box<Real> cone_box(const ConeShape<Real>& c) {
    const Vec3<Real> a = glm::normalize(c.apex - c.base);
    const Vec3<Real> reach = glm::sqrt(glm::max(Vec3<Real>(0), Vec3<Real>(1) - a * a));
    Box<Real> b;
    b.grow(c.base - c.base_radius * reach);
    b.grow(c.base + c.base_radius * reach);
    b.grow(c.apex - c.apex_radius * reach);
    b.grow(c.apex + c.apex_radius * reach);
    return b.padded();
}

}  // namespace

template <class Real>
World<Real>::World(const Scene& s, Options opts) : scene(s), options(opts), camera(camera_frame<Real>(s.camera)) {
    for (const Sphere& sp : s.spheres) spheres.push_back({to_real<Real>(sp.centre), Real(sp.radius), sp.material});
    for (const Plane& p : s.planes)
        planes.push_back({to_real<Real>(p.point), to_real<Real>(p.normal), to_real<Real>(p.u_axis),
                          to_real<Real>(p.v_axis), p.material});
    for (const Cone& c : s.cones)
        cones.push_back({to_real<Real>(c.base), to_real<Real>(c.apex), Real(c.base_radius), Real(c.apex_radius), c.material});
    // World meshes as they are; an instance's meshes flattened into world triangles here, with
    // the reference's own transform in double (scene.h: Instance): points by to_world, normals by
    // its inverse transpose (normalised per vertex), the winding swapped where it mirrors.
    const auto add_mesh = [&](const Mesh& m, const glm::dmat4& to_world, bool transformed) {
        const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(to_world)));
        const bool mirrors = glm::determinant(glm::dmat3(to_world)) < 0.0;
        const auto point = [&](const glm::dvec3& p) { return transformed ? glm::dvec3(to_world * glm::dvec4(p, 1.0)) : p; };
        const auto normal = [&](const glm::dvec3& n) { return transformed ? glm::normalize(normal_matrix * n) : n; };
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            TriangleShape<Real> t;
            t.material = m.material;
            for (int k = 0; k < 3; ++k) t.p[k] = to_real<Real>(point(m.positions.at(static_cast<std::size_t>(m.triangles[i][k]))));
            if (!m.triangle_normals.empty() && m.triangle_normals[i][0] >= 0) {
                t.has_normals = true;
                for (int k = 0; k < 3; ++k)
                    t.n[k] = to_real<Real>(normal(m.normals.at(static_cast<std::size_t>(m.triangle_normals[i][k]))));
                t.smooth = s.materials.at(static_cast<std::size_t>(m.material)).shading != MeshShading::Flat;
            }
            if (!m.triangle_uvs.empty() && m.triangle_uvs[i][0] >= 0) {
                t.has_uvs = true;
                for (int k = 0; k < 3; ++k) t.uv[k] = m.uvs.at(static_cast<std::size_t>(m.triangle_uvs[i][k]));
            }
            if (mirrors) {
                std::swap(t.p[1], t.p[2]);
                std::swap(t.n[1], t.n[2]);
                std::swap(t.uv[1], t.uv[2]);
            }
            triangles.push_back(t);
        }
    };
    for (const Mesh& m : s.meshes) add_mesh(m, glm::dmat4(1.0), false);
    for (const Instance& inst : s.instances)
        for (const Mesh& m : s.prototypes.at(static_cast<std::size_t>(inst.prototype)).meshes) add_mesh(m, inst.to_world, true);
    for (const Light& l : s.lights)
        for (const LightPoint<Real>& p : sample_light<Real>(l)) light_points.push_back(p);
    for (const Material& m : s.materials)
        if (any_positive(shadow_filter(m, s.opaque_shadows))) transparent_occluders = true;
    max_shadow_segments = 2 * spheres.size() + triangles.size() + 2 * cones.size() + planes.size() + 1;

    if (options.acceleration == Acceleration::Bvh) {
        std::vector<PrimRef> prims;
        std::vector<Box<Real>> boxes;
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            prims.push_back({Kind::Sphere, static_cast<int>(i)});
            boxes.push_back(sphere_box(spheres[i]));
        }
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            prims.push_back({Kind::Triangle, static_cast<int>(i)});
            boxes.push_back(triangle_box(triangles[i]));
        }
        for (std::size_t i = 0; i < cones.size(); ++i) {
            prims.push_back({Kind::Cone, static_cast<int>(i)});
            boxes.push_back(cone_box(cones[i]));
        }
        bvh.build(std::move(prims), std::move(boxes));
    }
}

template class World<float>;
template class World<double>;

}  // namespace luz::ref
