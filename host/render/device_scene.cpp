#include "render/device_scene.h"

#include "bvh/parallel_for.h"
#include "util/error.h"

#include <algorithm>
#include <cmath>

namespace luz {

namespace {

float4 f4(const glm::dvec3& v, double w = 0.0) {
    return make_float4(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
                       static_cast<float>(w));
}

glm::dvec3 as_double(const glm::dvec3& v) {  // the float the device will see, back in double
    return glm::dvec3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

Color clamp_weight(const Color& c) { return glm::max(c, Color(0.0)); }

// Lane `lane` of a block's float4 field (a 4-wide block holds one primitive per lane).
void set_lane(float4& v, std::size_t lane, float x) { (&v.x)[lane] = x; }
float lane_of(const float4& v, std::size_t lane) { return (&v.x)[lane]; }

// Bounds of the float geometry the device intersects (so the float boxes contain it).
BvhPrimitive sphere_bounds(const Sphere& s, int index) {
    const glm::dvec3 c = as_double(s.centre);
    const double r = static_cast<float>(s.radius);
    return BvhPrimitive{c - r, c + r, LUZ_KIND_SPHERE, index};
}

BvhPrimitive triangle_bounds(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, int index) {
    const glm::dvec3 fa = as_double(a), fb = as_double(b), fc = as_double(c);
    return BvhPrimitive{glm::min(fa, glm::min(fb, fc)), glm::max(fa, glm::max(fb, fc)), LUZ_KIND_TRIANGLE, index};
}

BvhPrimitive cone_bounds(const Cone& c, int index) {
    // The box of the two end discs: a disc of radius r around axis a extends r·sqrt(1 − a_i²)
    // along axis i.
    const glm::dvec3 b = as_double(c.base), t = as_double(c.apex);
    const glm::dvec3 axis = glm::normalize(t - b);
    const glm::dvec3 spread = glm::sqrt(glm::max(glm::dvec3(0.0), glm::dvec3(1.0) - axis * axis));
    const double rb = static_cast<float>(c.base_radius), rt = static_cast<float>(c.apex_radius);
    const glm::dvec3 lo = glm::min(b - spread * rb, t - spread * rt);
    const glm::dvec3 hi = glm::max(b + spread * rb, t + spread * rt);
    const glm::dvec3 pad = 1e-6 * (glm::abs(hi - lo) + glm::abs(lo) + glm::abs(hi));  // float rounding of the test
    return BvhPrimitive{lo - pad, hi + pad, LUZ_KIND_CONE, index};
}

// The scene index of a slot, or for an empty lane that of the last filled lane before it.
int last_valid(const std::vector<int>& order, std::size_t slot) {
    while (order[slot] < 0) --slot;  // lane 0 of a block is never empty
    return order[slot];
}

// The sum of bytes(array) over the scene arrays.
template <typename Bytes>
std::size_t scene_array_bytes(const DeviceScene& d, Bytes bytes) {
    std::size_t total = 0;
#define LUZ_SCENE_ARRAY(type, name, what) total += bytes(d.name);
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    return total;
}

// A leaf payload of the node array with its first block (or cone-kind slot) moved by `by`.
// Triangle ti of a mesh into lane `lane` of a 4-wide block, and its shading record: the
// material, the scene index `source` (the tie rule's) and its normals' and uvs' indices into the
// device arrays, where this mesh's start at normal_base and uv_base.
LuzTriangleShading pack_triangle(const Mesh& mesh, std::size_t ti, LuzTriangle4& blk, std::size_t lane, int normal_base,
                                 int uv_base, int source) {
    const glm::ivec3 t = mesh.triangles[ti];
    float4* q[3] = {blk.p0, blk.p1, blk.p2};
    for (int v = 0; v < 3; ++v) {
        const float4 p = f4(mesh.positions[static_cast<std::size_t>(t[v])]);
        set_lane(q[v][0], lane, p.x);
        set_lane(q[v][1], lane, p.y);
        set_lane(q[v][2], lane, p.z);
    }
    LuzTriangleShading sh{};
    sh.material = mesh.material;
    sh.source = source;
    const bool has_normals = !mesh.triangle_normals.empty() && mesh.triangle_normals[ti].x >= 0;
    const bool has_uvs = !mesh.triangle_uvs.empty() && mesh.triangle_uvs[ti].x >= 0;
    for (int k = 0; k < 3; ++k) {
        sh.normal[k] = has_normals ? normal_base + mesh.triangle_normals[ti][k] : -1;
        sh.uv[k] = has_uvs ? uv_base + mesh.triangle_uvs[ti][k] : -1;
    }
    return sh;
}

// Appends a mesh's normals and uvs to the device arrays; returns where they start there.
std::pair<int, int> append_mesh_attributes(const Mesh& mesh, DeviceScene& d) {
    const std::pair<int, int> base{static_cast<int>(d.normals.size()), static_cast<int>(d.uvs.size())};
    for (const auto& n : mesh.normals) d.normals.push_back(f4(n));
    for (const auto& t : mesh.uvs) d.uvs.push_back(make_float2(static_cast<float>(t.x), static_cast<float>(t.y)));
    return base;
}

int moved_leaf(int child, int by) {
    const int payload = ~child;
    const int first = (payload >> 4) + by;
    return ~((first << 4) | (payload & 15));
}

// Appends a BVH's nodes to the node array: inner children by the nodes before them, triangle
// leaves by the triangle blocks before them. Returns the index of its root.
int append_nodes(DeviceScene& d, const Bvh4& bvh, int triangle_blocks_before) {
    const int base = static_cast<int>(d.nodes.size());
    for (LuzBvhNode n : bvh.nodes) {
        for (int& c : n.child) {
            if (c > 0)
                c += base;
            else if (c < 0 && ((~c >> 2) & 3) == LUZ_KIND_TRIANGLE)
                c = moved_leaf(c, triangle_blocks_before);
        }
        d.nodes.push_back(n);
    }
    return base;
}

void merge_stats(BvhStats& into, const BvhStats& s) {
    into.primitives += s.primitives;
    into.nodes += s.nodes;
    into.leaves += s.leaves;
    into.depth = std::max(into.depth, s.depth);
    into.build_seconds += s.build_seconds;
}

glm::dmat4 to_float_and_back(const glm::dmat4& m) {
    glm::dmat4 f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) f[c][r] = static_cast<float>(m[c][r]);
    return f;
}

// The rows of a 4x4 (affine) matrix's top three rows, as the kernels read them.
void matrix_rows(const glm::dmat4& m, float4* rows) {
    for (int r = 0; r < 3; ++r)
        rows[r] = make_float4(static_cast<float>(m[0][r]), static_cast<float>(m[1][r]), static_cast<float>(m[2][r]),
                              static_cast<float>(m[3][r]));
}

// The bounds of triangle ti of a mesh.
BvhPrimitive mesh_triangle_bounds(const Mesh& mesh, std::size_t ti, int index) {
    const glm::ivec3 v = mesh.triangles[ti];
    const auto pos = [&](int k) { return mesh.positions[static_cast<std::size_t>(v[k])]; };
    return triangle_bounds(pos(0), pos(1), pos(2), index);
}

// A box as its two corners.
using Box = std::pair<glm::dvec3, glm::dvec3>;

// One drawn prototype of the two-level form (kernels/stages/instances.h): its triangles once, in
// object space, under its own bottom-level BVH, appended to the device arrays (their slots follow
// those before, their `source` numbers count on from `source`). Returns its root, -1 for a
// prototype without triangles, and its float box in `box`.
int add_prototype(const Scene& scene, const Prototype& proto, int& source, Box& box, DeviceScene& d) {
    std::vector<std::pair<int, int>> tris;   // (mesh, triangle) of the prototype
    std::vector<std::pair<int, int>> bases;  // per mesh: where its normals and uvs start
    std::vector<BvhPrimitive> prims;
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t mi = 0; mi < proto.meshes.size(); ++mi) {
        const Mesh& mesh = proto.meshes[mi];
        bases.push_back(append_mesh_attributes(mesh, d));
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            prims.push_back(mesh_triangle_bounds(mesh, t, static_cast<int>(tris.size())));
            lo = glm::min(lo, prims.back().lo);
            hi = glm::max(hi, prims.back().hi);
            tris.emplace_back(static_cast<int>(mi), static_cast<int>(t));
        }
    }
    if (tris.empty()) return -1;
    if (tris.size() >= (std::size_t(1) << 27))
        throw UserError(scene.source, 0,
                        "too many triangles in one instanced mesh for the device layout (" +
                            std::to_string(tris.size()) + ", at most 134217727)");
    Bvh4 bvh = build_bvh4(prims);
    merge_stats(d.bvh, bvh.stats);
    d.bvh_stack = std::max(d.bvh_stack, bvh.stack_size());
    const int block_base = static_cast<int>(d.triangles.size());
    const int root = append_nodes(d, bvh, block_base);
    box = {lo, hi};
    const std::vector<int>& order = bvh.order[LUZ_KIND_TRIANGLE];
    d.triangles.resize(static_cast<std::size_t>(block_base) + order.size() / 4);
    for (std::size_t slot = 0; slot < order.size(); ++slot) {
        const int i = last_valid(order, slot);
        const auto [mi, ti] = tris[static_cast<std::size_t>(i)];
        const std::size_t m = static_cast<std::size_t>(mi);
        d.triangle_shading.push_back(pack_triangle(proto.meshes[m], static_cast<std::size_t>(ti),
                                                   d.triangles[static_cast<std::size_t>(block_base) + slot / 4],
                                                   slot % 4, bases[m].first, bases[m].second, source + i));
        d.order[LUZ_KIND_TRIANGLE].push_back(order[slot] < 0 ? -1 : source + order[slot]);
    }
    source += static_cast<int>(tris.size());
    return root;
}

// An instance's box in the top level: its mesh's float box carried to world space (the eight
// corners' images span it), padded for the rounding of the kernels' transforms.
BvhPrimitive instance_bounds(const Instance& inst, const Box& box, int index) {
    const glm::dmat4 m = to_float_and_back(inst.to_world);
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner(c & 1 ? box.second.x : box.first.x, c & 2 ? box.second.y : box.first.y,
                                c & 4 ? box.second.z : box.first.z);
        const glm::dvec3 w(m * glm::dvec4(corner, 1.0));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    const glm::dvec3 pad = 1e-5 * (glm::abs(hi - lo) + glm::abs(lo) + glm::abs(hi));
    return BvhPrimitive{lo - pad, hi + pad, LUZ_KIND_CONE, index};
}

LuzInstance device_instance(const Instance& inst, int root) {
    LuzInstance li{};
    matrix_rows(inst.to_world, li.to_world);
    matrix_rows(glm::inverse(inst.to_world), li.to_object);
    li.root = root;
    li.mirrors = glm::determinant(glm::dmat3(inst.to_world)) < 0.0 ? 1 : 0;
    return li;
}

// The two-level form of the instances: each drawn prototype once (add_prototype), then a
// top-level BVH over the instances' world boxes, whose leaves (the cone kind's payload) index
// the instance array in its leaf order.
void add_instances(const Scene& scene, int world_triangles, DeviceScene& d) {
    if (scene.instances.empty()) return;
    std::vector<bool> drawn(scene.prototypes.size(), false);
    for (const Instance& i : scene.instances) drawn[static_cast<std::size_t>(i.prototype)] = true;
    std::vector<int> root(scene.prototypes.size(), -1);
    std::vector<Box> box(scene.prototypes.size());
    int source = world_triangles;
    for (std::size_t pi = 0; pi < scene.prototypes.size(); ++pi)
        if (drawn[pi]) root[pi] = add_prototype(scene, scene.prototypes[pi], source, box[pi], d);

    std::vector<BvhPrimitive> prims;
    std::vector<int> which;  // top-level primitive -> instance
    for (std::size_t ii = 0; ii < scene.instances.size(); ++ii) {
        const std::size_t pi = static_cast<std::size_t>(scene.instances[ii].prototype);
        if (root[pi] < 0) continue;
        prims.push_back(instance_bounds(scene.instances[ii], box[pi], static_cast<int>(prims.size())));
        which.push_back(static_cast<int>(ii));
    }
    if (prims.empty()) return;
    Bvh4 top = build_bvh4(prims);
    merge_stats(d.bvh, top.stats);
    d.bvh_stack = std::max(d.bvh_stack, top.stack_size());
    d.globals.instance_root = append_nodes(d, top, 0);
    for (int slot : top.order[LUZ_KIND_CONE]) {
        const Instance& inst = scene.instances[static_cast<std::size_t>(which[static_cast<std::size_t>(slot)])];
        d.instances.push_back(device_instance(inst, root[static_cast<std::size_t>(inst.prototype)]));
    }
}

// The world's triangles over all meshes, flattened in scene order, and where each mesh's
// normals and uvs start in the device arrays (appended here).
struct WorldTriangles {
    std::vector<std::pair<int, int>> source;  // (mesh, triangle)
    std::vector<std::pair<int, int>> bases;   // per mesh: normal and uv base
};

WorldTriangles flatten_meshes(const Scene& scene, DeviceScene& d) {
    WorldTriangles w;
    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const Mesh& mesh = scene.meshes[mi];
        w.bases.push_back(append_mesh_attributes(mesh, d));
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            w.source.emplace_back(static_cast<int>(mi), static_cast<int>(t));
    }
    return w;
}

// The world's BVH primitives: spheres, triangles, cones, each kind numbered in scene order.
std::vector<BvhPrimitive> world_primitives(const Scene& scene, const WorldTriangles& tris) {
    const std::size_t total = scene.spheres.size() + tris.source.size() + scene.cones.size();
    if (total >= (std::size_t(1) << 27))
        throw UserError(scene.source, 0,
                        "too many primitives for the device layout (" + std::to_string(total) + ", at most 134217727)");
    std::vector<BvhPrimitive> prims;
    prims.reserve(total);
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        prims.push_back(sphere_bounds(scene.spheres[i], static_cast<int>(i)));
    for (std::size_t i = 0; i < tris.source.size(); ++i) {
        const auto [mi, ti] = tris.source[i];
        prims.push_back(mesh_triangle_bounds(scene.meshes[static_cast<std::size_t>(mi)], static_cast<std::size_t>(ti),
                                             static_cast<int>(i)));
    }
    for (std::size_t i = 0; i < scene.cones.size(); ++i)
        prims.push_back(cone_bounds(scene.cones[i], static_cast<int>(i)));
    return prims;
}

// The world's BVH into the node array (its root at 0; the instances' levels follow).
void build_world_bvh(const std::vector<BvhPrimitive>& prims, DeviceScene& d) {
    Bvh4 bvh = build_bvh4(prims);
    d.nodes = std::move(bvh.nodes);
    d.order = std::move(bvh.order);
    d.bvh = bvh.stats;
    d.bvh_stack = bvh.stack_size();
    d.globals.root = d.nodes.empty() ? -1 : 0;
    d.globals.node_count = static_cast<int>(d.nodes.size());  // the world's own (instances follow)
    d.globals.instance_root = -1;
}

// The per-kind packers: slots in the BVH's leaf order; an empty lane of a block repeats the
// block's last primitive (never reported: the leaf's count masks it) so the 4-wide test computes
// on real numbers. Built straight into the blocks: a per-slot copy would cost 48 bytes a triangle
// in every render (the tests read slots back through DeviceScene::triangle).
void pack_spheres(const Scene& scene, DeviceScene& d) {
    const std::vector<int>& order = d.order[LUZ_KIND_SPHERE];
    d.spheres.resize(order.size() / 4);
    d.sphere_material.resize(order.size());
    for (std::size_t slot = 0; slot < order.size(); ++slot) {
        const Sphere& s = scene.spheres[static_cast<std::size_t>(last_valid(order, slot))];
        const float4 c = f4(s.centre, s.radius);
        LuzSphere4& blk = d.spheres[slot / 4];
        set_lane(blk.x, slot % 4, c.x);
        set_lane(blk.y, slot % 4, c.y);
        set_lane(blk.z, slot % 4, c.z);
        set_lane(blk.r, slot % 4, c.w);
        d.sphere_material[slot] = s.material;
    }
}

void pack_triangles(const Scene& scene, const WorldTriangles& tris, DeviceScene& d) {
    const std::vector<int>& order = d.order[LUZ_KIND_TRIANGLE];
    d.triangles.resize(order.size() / 4);
    d.triangle_shading.resize(order.size());
    // Each slot writes its own lane and record; chunks hold whole blocks.
    parallel_for(
        order.size(),
        [&](std::size_t lo, std::size_t hi) {
            for (std::size_t slot = lo; slot < hi; ++slot) {
                const int i = last_valid(order, slot);
                const auto [mi, ti] = tris.source[static_cast<std::size_t>(i)];
                const std::size_t m = static_cast<std::size_t>(mi);
                d.triangle_shading[slot] =
                    pack_triangle(scene.meshes[m], static_cast<std::size_t>(ti), d.triangles[slot / 4], slot % 4,
                                  tris.bases[m].first, tris.bases[m].second, i);
            }
        },
        4);
}

void pack_cones(const Scene& scene, DeviceScene& d) {
    for (int i : d.order[LUZ_KIND_CONE]) {
        const Cone& c = scene.cones[static_cast<std::size_t>(i)];
        d.cones.push_back(LuzCone{f4(c.base, c.base_radius), f4(c.apex, c.apex_radius)});
        d.cone_material.push_back(c.material);
    }
}

LuzPlane device_plane(const Plane& p) {
    LuzPlane pl{};
    pl.normal = f4(p.normal, glm::dot(p.normal, p.point));
    pl.u_axis = f4(p.u_axis, -glm::dot(p.u_axis, p.point));
    pl.v_axis = f4(p.v_axis, -glm::dot(p.v_axis, p.point));
    pl.material = p.material;
    return pl;
}

LuzLight device_light(const Light& l) {
    LuzLight dl{};
    const int samples = (l.kind == LightKind::Rectangle || l.kind == LightKind::Sphere) ? std::max(1, l.samples) : 1;
    dl.kind = l.kind == LightKind::Point         ? LUZ_LIGHT_POINT
              : l.kind == LightKind::Directional ? LUZ_LIGHT_DIRECTIONAL
              : l.kind == LightKind::Rectangle   ? LUZ_LIGHT_RECTANGLE
                                                 : LUZ_LIGHT_SPHERE;
    dl.samples = samples;
    dl.position = f4(l.position, l.radius);
    dl.intensity = f4(l.intensity / static_cast<double>(samples));
    dl.edge_u = l.kind == LightKind::Directional ? f4(-glm::normalize(l.direction)) : f4(l.edge_u);
    dl.edge_v = f4(l.edge_v);
    dl.attenuation = make_float4(static_cast<float>(l.attenuation.a0), static_cast<float>(l.attenuation.a1),
                                 static_cast<float>(l.attenuation.a2), 0.0f);
    return dl;
}

// A texture's record, its texels appended to the texel array (float4 rgb, w = 0).
void pack_texture(const Texture& t, DeviceScene& d) {
    LuzTexture dt{};
    dt.kind = t.kind == TextureKind::Image ? LUZ_TEX_IMAGE : LUZ_TEX_CHECKER;
    dt.colour_a = f4(t.colour_a, t.scale);
    dt.colour_b = f4(t.colour_b);
    dt.width = t.width;
    dt.height = t.height;
    dt.offset = static_cast<int>(d.texels.size());
    for (std::size_t i = 0; i + 2 < t.texels.size(); i += 3)
        d.texels.push_back(make_float4(t.texels[i], t.texels[i + 1], t.texels[i + 2], 0.0f));
    d.textures.push_back(dt);
}
}  // namespace

LuzMaterial device_material(const Material& m, const Scene& scene) {
    LuzMaterial d{};
    const double kt = m.kt;
    Color local(1.0), mirror = m.kr, trans(0.0), shadow(0.0);
    int transmission = LUZ_TRANS_NONE;
    if (m.combine == CombineRule::Spd) {
        // I = local + kr·I_mirror + kt·I_refracted (only refractive materials transmit)
        if (kt > 0.0 && m.transparency == Transparency::Refractive) {
            trans = Color(kt);
            transmission = LUZ_TRANS_REFRACT;
        }
    } else {
        switch (m.transparency) {
            case Transparency::None:
            case Transparency::Mask:
                break;
            case Transparency::Interpolated:
            case Transparency::Refractive:
                local = Color(1.0 - kt);
                mirror = (1.0 - kt) * m.kr;
                trans = Color(kt);
                transmission = m.transparency == Transparency::Refractive ? LUZ_TRANS_REFRACT : LUZ_TRANS_STRAIGHT;
                break;
            case Transparency::Filtered:
                trans = kt * m.ot;
                transmission = LUZ_TRANS_STRAIGHT;
                break;
        }
    }
    if (!(kt > 0.0)) {
        transmission = LUZ_TRANS_NONE;
        trans = Color(0.0);
    }
    if (!scene.opaque_shadows && kt > 0.0) {
        if (m.transparency == Transparency::Interpolated || m.transparency == Transparency::Refractive)
            shadow = Color(kt);
        if (m.transparency == Transparency::Filtered) shadow = kt * m.ot;
    }
    d.ka = f4(m.ka, m.ns);
    d.kd = f4(m.kd, m.transparency == Transparency::Mask ? kt : 0.0);
    d.ks = f4(m.ks, m.ior / m.ior_outside);
    d.w_local = f4(clamp_weight(local));
    d.w_mirror = f4(clamp_weight(mirror));
    d.w_trans = f4(clamp_weight(trans));
    d.shadow_trans = f4(clamp_weight(shadow));
    d.specular = m.specular == SpecularModel::Blinn ? LUZ_SPEC_BLINN : LUZ_SPEC_PHONG;
    d.transmission = transmission;
    d.shading = m.shading == MeshShading::Flat      ? LUZ_SHADE_FLAT
                : m.shading == MeshShading::Gouraud ? LUZ_SHADE_GOURAUD
                                                    : LUZ_SHADE_PHONG;
    d.texture = m.texture;
    d.mask = m.transparency == Transparency::Mask && kt > 0.0 ? 1 : 0;
    return d;
}

int device_sampling(PixelSampling sampling) {
    switch (sampling) {
        case PixelSampling::Centre:
            return LUZ_SAMPLING_CENTRE;
        case PixelSampling::SpdCorners:
            return LUZ_SAMPLING_CORNERS;
        case PixelSampling::Stratified:
            return LUZ_SAMPLING_STRATIFIED;
    }
    return LUZ_SAMPLING_STRATIFIED;
}

LuzGlobals make_globals(const Scene& scene) {
    const Camera& cam = scene.camera;
    LuzGlobals g{};
    const glm::dvec3 forward = glm::normalize(cam.look_at - cam.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, cam.up));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tan_half = std::tan(glm::radians(cam.fov_y_deg) * 0.5);
    const double aspect = static_cast<double>(cam.width) / cam.height;
    const auto split = [](const glm::dvec3& v, float4& hi, float4& lo) {
        hi = f4(v);
        lo = f4(v - glm::dvec3(hi.x, hi.y, hi.z));
    };
    split(cam.eye, g.eye, g.eye_lo);
    split(forward, g.forward, g.forward_lo);
    split(right * (aspect * tan_half), g.right, g.right_lo);
    split(up * tan_half, g.up, g.up_lo);
    g.background = f4(scene.background);
    g.ambient = f4(scene.ambient);
    g.width = cam.width;
    g.height = cam.height;
    g.sampling = device_sampling(cam.sampling);
    g.samples_per_axis = cam.sampling == PixelSampling::Stratified ? cam.samples_per_axis : 1;
    g.light_count = static_cast<int>(scene.lights.size());
    g.plane_count = static_cast<int>(scene.planes.size());
    g.max_depth = scene.max_depth;
    g.cutoff = static_cast<float>(scene.cutoff);
    g.root = -1;
    return g;
}

DeviceScene make_device_scene(const Scene& scene) {
    DeviceScene d;
    d.globals = make_globals(scene);
    const WorldTriangles tris = flatten_meshes(scene, d);
    build_world_bvh(world_primitives(scene, tris), d);
    pack_spheres(scene, d);
    pack_triangles(scene, tris, d);
    add_instances(scene, static_cast<int>(tris.source.size()), d);
    pack_cones(scene, d);
    for (const Plane& p : scene.planes) d.planes.push_back(device_plane(p));
    for (const Material& m : scene.materials) d.materials.push_back(device_material(m, scene));
    for (const Light& l : scene.lights) d.lights.push_back(device_light(l));
    for (const Texture& t : scene.textures) pack_texture(t, d);
    return d;
}

float4 DeviceScene::sphere(std::size_t slot) const {
    const LuzSphere4& b = spheres[slot / 4];
    const std::size_t lane = slot % 4;
    return make_float4(lane_of(b.x, lane), lane_of(b.y, lane), lane_of(b.z, lane), lane_of(b.r, lane));
}

LuzTriangle DeviceScene::triangle(std::size_t slot) const {
    const LuzTriangle4& b = triangles[slot / 4];
    const std::size_t lane = slot % 4;
    const float4* q[3] = {b.p0, b.p1, b.p2};
    float4 p[3];
    for (int v = 0; v < 3; ++v)
        p[v] = make_float4(lane_of(q[v][0], lane), lane_of(q[v][1], lane), lane_of(q[v][2], lane), 0.0f);
    return LuzTriangle{p[0], p[1], p[2]};
}

std::size_t DeviceScene::host_bytes() const {
    std::size_t order_bytes = 0;
    for (const auto& o : order) order_bytes += o.capacity() * sizeof(int);
    return sizeof(*this) + order_bytes +
           scene_array_bytes(*this, [](const auto& v) { return v.capacity() * sizeof(v[0]); });
}

void DeviceScene::release_arrays() {
    if (released()) return;
    released_bytes_ = device_bytes();
#define LUZ_SCENE_ARRAY(type, name, what) std::vector<type>().swap(name);
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    for (auto& o : order) std::vector<int>().swap(o);
}

std::size_t DeviceScene::device_bytes() const {
    if (released()) return released_bytes_;
    return sizeof(LuzGlobals) + scene_array_bytes(*this, [](const auto& v) { return v.size() * sizeof(v[0]); });
}

}  // namespace luz
