// The Renderer's scene: its geometry converted to Real, the light points, and the BVH.
#include "world.h"

#include "materials.h"

namespace luz::ref {

namespace {

template <class Real>
Box<Real> sphere_box(const SphereShape<Real>& s) {
    Box<Real> b;
    b.grow(s.centre - Vec3<Real>(s.radius));
    b.grow(s.centre + Vec3<Real>(s.radius));
    return b.padded();
}

template <class Real>
Box<Real> triangle_box(const TriangleShape<Real>& t) {
    Box<Real> b;
    for (const auto& p : t.p) b.grow(p);
    return b.padded();
}

// A cone's box is that of its two end discs: a disc of radius r about the unit axis a reaches
// r·sqrt(1 − a_i²) along coordinate i.
template <class Real>
Box<Real> cone_box(const ConeShape<Real>& c) {
    const Vec3<Real> a = glm::normalize(c.apex - c.base);
    const Vec3<Real> reach = glm::sqrt(glm::max(Vec3<Real>(0), Vec3<Real>(1) - a * a));
    Box<Real> b;
    b.grow(c.base - c.base_radius * reach);
    b.grow(c.base + c.base_radius * reach);
    b.grow(c.apex - c.apex_radius * reach);
    b.grow(c.apex + c.apex_radius * reach);
    return b.padded();
}

// Where a mesh's vertices go in the world: as they are (a world mesh), or through an instance's
// to_world, in double (scene.h: Instance): points by to_world, normals by its inverse transpose
// (normalised per vertex), the winding swapped where it mirrors.
struct MeshPlacement {
    bool transformed = false;
    glm::dmat4 to_world{1.0};
    glm::dmat3 normal_matrix{1.0};
    bool mirrors = false;

    static MeshPlacement world() { return {}; }
    static MeshPlacement instance(const glm::dmat4& to_world) {
        return {true, to_world, glm::transpose(glm::inverse(glm::dmat3(to_world))),
                glm::determinant(glm::dmat3(to_world)) < 0.0};
    }
    glm::dvec3 point(const glm::dvec3& p) const { return transformed ? glm::dvec3(to_world * glm::dvec4(p, 1.0)) : p; }
    glm::dvec3 normal(const glm::dvec3& n) const { return transformed ? glm::normalize(normal_matrix * n) : n; }
};

// Triangle i of mesh m, placed in the world: its points, and its vertex normals and uvs where it
// has them (smooth unless its material shades flat).
template <class Real>
TriangleShape<Real> world_triangle(const Mesh& m, std::size_t i, const MeshPlacement& place, const Scene& s) {
    TriangleShape<Real> t;
    t.material = m.material;
    for (int k = 0; k < 3; ++k)
        t.p[k] = to_real<Real>(place.point(m.positions.at(static_cast<std::size_t>(m.triangles[i][k]))));
    if (!m.triangle_normals.empty() && m.triangle_normals[i][0] >= 0) {
        t.has_normals = true;
        for (int k = 0; k < 3; ++k)
            t.n[k] = to_real<Real>(place.normal(m.normals.at(static_cast<std::size_t>(m.triangle_normals[i][k]))));
        t.smooth = s.materials.at(static_cast<std::size_t>(m.material)).shading != MeshShading::Flat;
    }
    if (!m.triangle_uvs.empty() && m.triangle_uvs[i][0] >= 0) {
        t.has_uvs = true;
        for (int k = 0; k < 3; ++k) t.uv[k] = m.uvs.at(static_cast<std::size_t>(m.triangle_uvs[i][k]));
    }
    if (place.mirrors) {
        std::swap(t.p[1], t.p[2]);
        std::swap(t.n[1], t.n[2]);
        std::swap(t.uv[1], t.uv[2]);
    }
    return t;
}

template <class Real>
void add_mesh(std::vector<TriangleShape<Real>>& triangles, const Mesh& m, const MeshPlacement& place, const Scene& s) {
    for (std::size_t i = 0; i < m.triangles.size(); ++i) triangles.push_back(world_triangle<Real>(m, i, place, s));
}

// The BVH's primitives and their boxes, spheres, triangles and cones in that order.
template <class Real>
void build_bvh(World<Real>& w) {
    std::vector<PrimRef> prims;
    std::vector<Box<Real>> boxes;
    for (std::size_t i = 0; i < w.spheres.size(); ++i) {
        prims.push_back({Kind::Sphere, static_cast<int>(i)});
        boxes.push_back(sphere_box(w.spheres[i]));
    }
    for (std::size_t i = 0; i < w.triangles.size(); ++i) {
        prims.push_back({Kind::Triangle, static_cast<int>(i)});
        boxes.push_back(triangle_box(w.triangles[i]));
    }
    for (std::size_t i = 0; i < w.cones.size(); ++i) {
        prims.push_back({Kind::Cone, static_cast<int>(i)});
        boxes.push_back(cone_box(w.cones[i]));
    }
    w.bvh.build(std::move(prims), std::move(boxes));
}

}  // namespace

template <class Real>
World<Real>::World(const Scene& s, Options opts) : scene(s), options(opts), camera(camera_frame<Real>(s.camera)) {
    for (const Sphere& sp : s.spheres) spheres.push_back({to_real<Real>(sp.centre), Real(sp.radius), sp.material});
    for (const Plane& p : s.planes)
        planes.push_back({to_real<Real>(p.point), to_real<Real>(p.normal), to_real<Real>(p.u_axis),
                          to_real<Real>(p.v_axis), p.material});
    for (const Cone& c : s.cones)
        cones.push_back(
            {to_real<Real>(c.base), to_real<Real>(c.apex), Real(c.base_radius), Real(c.apex_radius), c.material});
    // World meshes as they are; an instance's meshes flattened into world triangles here.
    for (const Mesh& m : s.meshes) add_mesh(triangles, m, MeshPlacement::world(), s);
    for (const Instance& inst : s.instances)
        for (const Mesh& m : s.prototypes.at(static_cast<std::size_t>(inst.prototype)).meshes)
            add_mesh(triangles, m, MeshPlacement::instance(inst.to_world), s);
    for (const Light& l : s.lights)
        for (const LightPoint<Real>& p : sample_light<Real>(l)) light_points.push_back(p);
    for (const Material& m : s.materials)
        if (any_positive(shadow_filter(m, s.opaque_shadows))) transparent_occluders = true;
    max_shadow_segments = 2 * spheres.size() + triangles.size() + 2 * cones.size() + planes.size() + 1;
    if (options.acceleration == Acceleration::Bvh) build_bvh(*this);
}

template class World<float>;
template class World<double>;

}  // namespace luz::ref
