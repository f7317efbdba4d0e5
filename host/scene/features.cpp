#include "features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace luz {

namespace {

bool any_positive(const Color& c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }

// Weights of the two secondary rays a material can spawn (the combination table of scene.h).
struct RayWeights {
    bool mirror = false;
    bool transmitted = false;
};

RayWeights secondary_rays(const Material& m) {
    const bool transmits = m.kt > 0.0 && m.transparency != Transparency::None && m.transparency != Transparency::Mask;
    RayWeights w;
    if (m.combine == CombineRule::Spd) {
        w.mirror = any_positive(m.kr);
        w.transmitted = m.kt > 0.0 && m.transparency == Transparency::Refractive;
        return w;
    }
    switch (m.transparency) {
        case Transparency::Interpolated:
        case Transparency::Refractive:
            w.mirror = any_positive(m.kr) && m.kt < 1.0;
            w.transmitted = transmits;
            break;
        case Transparency::Filtered:
            w.mirror = any_positive(m.kr);
            w.transmitted = transmits && any_positive(m.ot);
            break;
        case Transparency::None:
        case Transparency::Mask:
            w.mirror = any_positive(m.kr);
            break;
    }
    return w;
}

double max_abs3(const dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// Higham's γ(n) at unit roundoff u.
double gamma_u(int n, double u) { return n * u / (1 - n * u); }

// The two smallest of a set of sizes, and which object the smallest is: the smallest other than
// object i is then one of the two.
struct TwoSmallest {
    static constexpr double kNone = std::numeric_limits<double>::infinity();
    double size[2] = {kNone, kNone};
    std::size_t smallest = 0;

    void add(std::size_t i, double s) {
        if (s < size[0]) {
            size[1] = size[0];
            size[0] = s;
            smallest = i;
        } else if (s < size[1]) {
            size[1] = s;
        }
    }
    double other_than(std::size_t i) const { return size[i == smallest ? 1 : 0]; }
};

// What the triangles' criterion needs of a set of meshes in their own space (a world mesh, or a
// prototype an instance draws): the longest and shortest triangle edges, which triangle has the
// longest (part: the mesh of a prototype), and the box. One pass on squared lengths (no square
// root per triangle: 3.6 M triangles for 16 benchies).
struct MeshExtent {
    static constexpr double kNone = std::numeric_limits<double>::infinity();
    double largest2 = -1, smallest2 = kNone;  // squared longest edges: the largest and the smallest
    std::size_t part = 0, triangle = 0;       // where the largest is
    dvec3 lo{kNone}, hi{-kNone};

    void add(const Mesh& m, std::size_t part_index) {
        for (std::size_t ti = 0; ti < m.triangles.size(); ++ti) {
            const glm::ivec3& t = m.triangles[ti];
            const dvec3& a = m.positions[static_cast<std::size_t>(t.x)];
            const dvec3& b = m.positions[static_cast<std::size_t>(t.y)];
            const dvec3& c = m.positions[static_cast<std::size_t>(t.z)];
            lo = glm::min(lo, glm::min(a, glm::min(b, c)));
            hi = glm::max(hi, glm::max(a, glm::max(b, c)));
            const double l2 = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
            if (!(l2 > 0)) continue;  // no size to place (the loaders drop such triangles)
            smallest2 = std::min(smallest2, l2);
            if (l2 > largest2) {
                largest2 = l2;
                part = part_index;
                triangle = ti;
            }
        }
    }
    bool empty() const { return !(largest2 > 0); }
    double largest() const { return std::sqrt(largest2); }
    double smallest() const { return std::sqrt(smallest2); }
};

// The largest and smallest factor by which an affine map's 3x3 part stretches a vector (its
// singular values: the square roots of the eigenvalues of AᵀA, in closed form for a symmetric
// 3x3, Smith 1961). An instance's world edges lie between `smallest` and `largest` times its
// mesh's: exact for rotations times a uniform scale, bounds under a non-uniform one.
struct Stretch {
    double largest = 1, smallest = 1;
};

Stretch stretch_of(const glm::dmat3& a) {
    const glm::dmat3 m = glm::transpose(a) * a;  // symmetric, positive definite (a is invertible)
    const double p1 = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
    double hi = 0, lo = 0;
    if (p1 == 0) {
        hi = std::max({m[0][0], m[1][1], m[2][2]});
        lo = std::min({m[0][0], m[1][1], m[2][2]});
    } else {
        const double q = (m[0][0] + m[1][1] + m[2][2]) / 3;
        const double p2 =
            (m[0][0] - q) * (m[0][0] - q) + (m[1][1] - q) * (m[1][1] - q) + (m[2][2] - q) * (m[2][2] - q) + 2 * p1;
        const double p = std::sqrt(p2 / 6);
        const glm::dmat3 b = (m - glm::dmat3(q)) * (1 / p);
        const double r = std::clamp(glm::determinant(b) / 2, -1.0, 1.0);
        const double phi = std::acos(r) / 3;
        hi = q + 2 * p * std::cos(phi);
        lo = q + 2 * p * std::cos(phi + 2.0943951023931957);  // + 2π/3
    }
    return {std::sqrt(std::max(hi, 0.0)), std::sqrt(std::max(lo, 0.0))};
}

// The smallest features of the scene: the length whose 1e-3 a sphere's hit point must be placed
// within (features.h), and the largest triangle, the one whose placement float is likeliest to
// miss (triangle_need), both in world space: an instance's by its transform's stretch of its
// mesh's (Stretch). Infinity when there is none.
struct SmallestFeatures {
    static constexpr double kNone = std::numeric_limits<double>::infinity();
    double cones = kNone;
    TwoSmallest radii;  // the spheres'
    // Triangles by their longest edge in world space: the smallest (a feature to the spheres'
    // criterion) and the largest, as (object, part, triangle). Objects are the world's meshes
    // (0 .. meshes − 1) and then the instances: an instance is one object, as a world mesh is.
    double edge = kNone;
    double largest_edge = 0;
    std::size_t largest_object = 0, largest_part = 0, largest_triangle = 0;
    // Objects by their size (bounding-box diagonal in world space): the two smallest, index 0 the
    // smallest. A mesh is one object to the triangles' criterion: its own small triangles are not
    // a feature a large triangle's rounding can misplace (a finely tessellated model on a ground
    // polygon 300 000 times its smallest edge renders right in float), its size is.
    TwoSmallest mesh_sizes;
    std::size_t world_meshes = 0;

    explicit SmallestFeatures(const Scene& scene) : world_meshes(scene.meshes.size()) {
        for (std::size_t i = 0; i < scene.spheres.size(); ++i) radii.add(i, scene.spheres[i].radius);
        for (const Cone& c : scene.cones)
            cones = std::min(cones, std::max({glm::length(c.apex - c.base), c.base_radius, c.apex_radius}));
        for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
            MeshExtent e;
            e.add(scene.meshes[mi], 0);
            if (e.empty()) continue;
            add_object(mi, e.largest(), e.smallest(), glm::length(e.hi - e.lo), 0, e.triangle);
        }
        if (scene.instances.empty()) return;
        // Each prototype's extent once (64 instances of one benchy would scan it 64 times).
        std::vector<std::optional<MeshExtent>> prototypes(scene.prototypes.size());
        for (std::size_t ii = 0; ii < scene.instances.size(); ++ii) {
            const Instance& in = scene.instances[ii];
            const std::size_t p = static_cast<std::size_t>(in.prototype);
            if (p >= prototypes.size()) continue;  // (validation refuses it)
            if (!prototypes[p]) {
                prototypes[p].emplace();
                for (std::size_t part = 0; part < scene.prototypes[p].meshes.size(); ++part)
                    prototypes[p]->add(scene.prototypes[p].meshes[part], part);
            }
            const MeshExtent& e = *prototypes[p];
            if (e.empty()) continue;
            const Stretch s = stretch_of(glm::dmat3(in.to_world));
            // The world box of the mesh's: spanned by the images of its corners.
            dvec3 lo(kNone), hi(-kNone);
            for (int c = 0; c < 8; ++c) {
                const dvec3 corner(c & 1 ? e.hi.x : e.lo.x, c & 2 ? e.hi.y : e.lo.y, c & 4 ? e.hi.z : e.lo.z);
                const dvec3 w(in.to_world * glm::dvec4(corner, 1.0));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
            add_object(world_meshes + ii, s.largest * e.largest(), s.smallest * e.smallest(), glm::length(hi - lo),
                       e.part, e.triangle);
        }
    }
    void add_object(std::size_t object, double largest, double smallest, double size, std::size_t part,
                    std::size_t triangle) {
        edge = std::min(edge, smallest);
        if (largest > largest_edge) {
            largest_edge = largest;
            largest_object = object;
            largest_part = part;
            largest_triangle = triangle;
        }
        if (size > 0) mesh_sizes.add(object, size);
    }
    // The smallest feature other than sphere i.
    double other_than(std::size_t sphere) const { return std::min({cones, edge, radii.other_than(sphere)}); }
    // The smallest feature of the objects other than the largest triangle's mesh or instance:
    // spheres' radii, cones' sizes, other meshes' and instances' sizes.
    double other_than_largest_triangle() const {
        return std::min({cones, radii.size[0], mesh_sizes.other_than(largest_object)});
    }
    // The instance the largest triangle is drawn by, or none (a world mesh's).
    std::optional<std::size_t> largest_instance() const {
        if (largest_object < world_meshes) return std::nullopt;
        return largest_object - world_meshes;
    }
};

// How far a sphere's hit point may be off, as multiples of the scene's smallest feature: per
// coordinate about γ(12)·(|c| + r) at the unit roundoff of its arithmetic (kernels/geom/offset.h,
// sphere_point_error, with the test's own rounding), which a radius of 1e6 under a unit scene
// makes 0.7 units in float.
struct SphereNeed {
    double magnitude;  // |c| + r
    double feature;    // the smallest feature other than itself, at most its own radius
    double ratio() const { return magnitude / feature; }
    // Whether arithmetic at unit roundoff u places the surface within kPrecisionShare of the feature.
    bool placed_at(double u) const { return !(gamma_u(12, u) * ratio() > kPrecisionShare); }
};

SphereNeed sphere_need(const Sphere& s, const SmallestFeatures& smallest, std::size_t i) {
    return {max_abs3(s.centre) + s.radius, std::min(smallest.other_than(i), s.radius)};
}

constexpr double kFloatU = 0x1p-24, kDoubleU = 0x1p-53;

// The triangles' ratio (features.h, kTriangleFloatRatio) that double still places: measured as
// the float one, grounds of half-size 1e12 (ratio 4e12) render at 107 dB, 1e13 (4e13) at 35 dB
// (docs/error-bounds.md); less than float's ratio times 2^29, as the hit point, its normal and
// the shading stay float.
constexpr double kTriangleDoubleRatio = 1e13;

// Whether the spheres need more than float holds (SphereNeed), or the sphere test's squares
// overflow float: |o − c|² and r² for any ray the scene can cast (from the eye, a light, or
// another sphere), over FLT_MAX / 16 (a radius of 2.5e19 at 3e19: Inf − Inf, the sphere missed
// everywhere). Double holds them.
void analyse_sphere_precision(const Scene& scene, const SmallestFeatures& smallest, SceneFeatures& f) {
    double extent = max_abs3(scene.camera.eye);
    for (const Light& l : scene.lights) extent = std::max(extent, max_abs3(l.position));
    for (const Sphere& s : scene.spheres) extent = std::max(extent, max_abs3(s.centre) + s.radius);
    const double square_limit = double(std::numeric_limits<float>::max()) / 16;
    // The sphere to name: one beyond double first, then one whose squares overflow, then the
    // largest need.
    double worst = -1;
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        const SphereNeed need = sphere_need(s, smallest, i);
        const double reach = need.magnitude + extent;
        const bool overflows = 3 * reach * reach > square_limit;
        const bool imprecise = !need.placed_at(kFloatU);
        if (!overflows && !imprecise) continue;
        f.sphere_fp64 = true;
        const bool beyond = !need.placed_at(kDoubleU);
        f.beyond_double = f.beyond_double || beyond;
        const double score = beyond ? 2e300 : overflows ? 1e300 : need.ratio();  // need < 1e300 (float-range scenes)
        if (score <= worst) continue;
        worst = score;
        std::ostringstream o;
        o.precision(3);
        o << scene.source << ": sphere " << i << " (centre (" << s.centre.x << ", " << s.centre.y << ", " << s.centre.z
          << "), radius " << s.radius << ": ";
        if (overflows && !beyond)
            o << "the sphere test's squares, up to " << 3 * reach * reach << ", overflow float)";
        else
            o << "|c| + r is " << need.ratio() << " times the scene's smallest feature, " << need.feature << ")";
        f.precision_object = o.str();
    }
}

// The largest triangle against the smallest of the other objects (analyse_triangle_precision).
struct TriangleNeed {
    double edge = 0;     // its longest edge in world space (an instance's: its stretch of the mesh's)
    double feature = 0;  // the smallest feature of the other objects
    double ratio() const { return edge / feature; }  // 0 where nothing else has a size
    std::string object;  // "mesh 0 (\"ground\") triangle 1", "instance 2 (of \"tile\") triangle 1"
    std::string where;   // where the loader read it ("scene.json: /objects/0"), or the scene's file
};

TriangleNeed triangle_need(const Scene& scene, const SmallestFeatures& smallest) {
    TriangleNeed need;
    need.edge = smallest.largest_edge;
    need.feature = smallest.other_than_largest_triangle();
    std::ostringstream o;
    if (const std::optional<std::size_t> ii = smallest.largest_instance()) {
        const Instance& in = scene.instances[*ii];
        const Prototype& p = scene.prototypes[static_cast<std::size_t>(in.prototype)];
        o << "instance " << *ii << " (of \"" << p.name << "\"";
        if (p.meshes.size() > 1) o << " part " << smallest.largest_part;
        o << ")";
        need.where = in.where;
    } else {
        const Mesh& m = scene.meshes[smallest.largest_object];
        o << "mesh " << smallest.largest_object;
        if (!m.name.empty()) o << " (\"" << m.name << "\")";
        need.where = m.where;
    }
    o << " triangle " << smallest.largest_triangle;
    need.object = o.str();
    if (need.where.empty()) need.where = scene.source;
    return need;
}

// Whether the triangles need more than float holds: only the largest triangle is judged, against
// the smallest of the other objects (spheres' radii, cones' and other meshes' sizes; if it is
// placed, so is every smaller one: SmallestFeatures). Its size, not its vertices' distance
// from the origin, is what counts: a triangle's float hit point and test err by about u times
// its vertices' coordinates, and a triangle far from the origin is as large as the features it
// is placed against only where those are at its own scale (a mesh of 1e-3 edges at 30 renders
// right); a ground 2e8 across under a unit scene is not. Objects, not triangles: a model's own
// fine triangles are not what the ground's rounding misplaces (3DBenchy on a floor 703 across,
// 2.9e5 times its smallest edge, matches the reference in float; judged by edges it was given
// double, at 0.55x the speed). An instance's triangle is judged in world space: the kernels test
// it in its mesh's space, where float's error is the same share of the triangle's size, and
// carrying the ray there adds what a flattened copy's coordinates would (docs/error-bounds.md,
// "Instances").
void analyse_triangle_precision(const Scene& scene, const SmallestFeatures& smallest, SceneFeatures& f) {
    if (!(smallest.largest_edge > 0)) return;
    const TriangleNeed need = triangle_need(scene, smallest);
    if (!(need.ratio() > kTriangleFloatRatio)) return;
    f.triangle_fp64 = true;
    f.triangle_beyond_double = need.ratio() > kTriangleDoubleRatio;
    std::ostringstream o;
    o.precision(3);
    o << scene.source << ": " << need.object << " (longest edge " << need.edge << ": " << need.ratio()
      << " times the smallest feature of the other objects, " << need.feature << ")";
    f.triangle_precision_object = o.str();
}

// The spheres' and the triangles' precision (docs/error-bounds.md). The smallest features are
// one pass over every triangle (3.6 M for 16 benchies), made once here.
void analyse_precision(const Scene& scene, SceneFeatures& f) {
    if (scene.spheres.empty() && scene.meshes.empty() && scene.instances.empty()) return;
    const SmallestFeatures smallest(scene);
    if (!scene.spheres.empty()) analyse_sphere_precision(scene, smallest, f);
    analyse_triangle_precision(scene, smallest, f);
}

}  // namespace

std::optional<SphereBeyondDouble> sphere_beyond_double(const Scene& scene) {
    if (scene.spheres.empty()) return std::nullopt;  // (analyse_precision's reason)
    const SmallestFeatures smallest(scene);
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const SphereNeed need = sphere_need(scene.spheres[i], smallest, i);
        if (need.placed_at(kDoubleU)) continue;
        return SphereBeyondDouble{i, need.magnitude, need.feature, need.ratio(),
                                  kPrecisionShare / gamma_u(12, kDoubleU)};
    }
    return std::nullopt;
}

std::optional<TriangleBeyondDouble> triangle_beyond_double(const Scene& scene) {
    if (scene.meshes.empty() && scene.instances.empty()) return std::nullopt;
    const SmallestFeatures smallest(scene);
    if (!(smallest.largest_edge > 0)) return std::nullopt;
    const TriangleNeed need = triangle_need(scene, smallest);
    if (!(need.ratio() > kTriangleDoubleRatio)) return std::nullopt;
    return TriangleBeyondDouble{need.where, need.object, need.edge, need.feature, need.ratio(), kTriangleDoubleRatio};
}

namespace {

// The prototypes some instance draws (the others are read but stored nowhere).
std::vector<bool> drawn_prototypes(const Scene& scene) {
    std::vector<bool> drawn(scene.prototypes.size(), false);
    for (const Instance& i : scene.instances) drawn[static_cast<std::size_t>(i.prototype)] = true;
    return drawn;
}

void count_objects(const Scene& scene, const std::vector<bool>& drawn, SceneFeatures& f) {
    f.spheres = scene.spheres.size();
    f.planes = scene.planes.size();
    f.cones = scene.cones.size();
    f.triangles = scene.triangle_count();
    f.meshes = scene.meshes.size();
    f.instances = scene.instances.size();
    f.instanced_triangles = scene.instanced_triangle_count();
    for (std::size_t p = 0; p < scene.prototypes.size(); ++p)
        if (drawn[p]) {
            f.meshes += scene.prototypes[p].meshes.size();  // stored once, drawn by instances
            for (const Mesh& m : scene.prototypes[p].meshes) f.prototype_triangles += m.triangles.size();
        }
    f.triangles += f.prototype_triangles;
    f.materials = scene.materials.size();
    f.textures = scene.textures.size();
}

void analyse_lights(const Scene& scene, SceneFeatures& f) {
    for (const Light& l : scene.lights) {
        switch (l.kind) {
            case LightKind::Point:
                ++f.point_lights;
                break;
            case LightKind::Directional:
                ++f.directional_lights;
                break;
            case LightKind::Rectangle:
                ++f.rectangle_lights;
                break;
            case LightKind::Sphere:
                ++f.sphere_lights;
                break;
        }
        if (l.kind != LightKind::Directional && !l.attenuation.is_none()) f.attenuation = true;
    }
}

// The shading modes of the meshes the kernels store (the world's and the drawn prototypes'),
// marking their materials used.
void analyse_meshes(const Scene& scene, const std::vector<bool>& drawn, std::vector<bool>& used, SceneFeatures& f) {
    std::vector<const Mesh*> meshes;
    for (const auto& mesh : scene.meshes) meshes.push_back(&mesh);
    for (std::size_t p = 0; p < scene.prototypes.size(); ++p)
        if (drawn[p])
            for (const Mesh& m : scene.prototypes[p].meshes) meshes.push_back(&m);
    for (const Mesh* mp : meshes) {
        const Mesh& mesh = *mp;
        if (mesh.triangles.empty()) continue;
        if (mesh.material >= 0 && static_cast<std::size_t>(mesh.material) < used.size())
            used[static_cast<std::size_t>(mesh.material)] = true;
        const Material& m = scene.materials.at(static_cast<std::size_t>(mesh.material));
        const bool has_normals = !mesh.triangle_normals.empty();
        if (!has_normals || m.shading == MeshShading::Flat)
            f.flat = true;
        else if (m.shading == MeshShading::Gouraud)
            f.gouraud = true;
        else
            f.smooth = true;
    }
}

// What one used material asks of the kernels: specular models, textures, transparency and the
// secondary rays it spawns.
void analyse_material(const Scene& scene, const Material& m, SceneFeatures& f) {
    const bool secondary_allowed = scene.max_depth > 1;
    if (any_positive(m.ks)) (m.specular == SpecularModel::Phong ? f.phong : f.blinn) = true;
    if (m.combine == CombineRule::Spd) f.spd_combine = true;
    if (m.texture >= 0) {
        const Texture& t = scene.textures.at(static_cast<std::size_t>(m.texture));
        (t.kind == TextureKind::Image ? f.image_textures : f.checker_textures) = true;
    }
    if (m.kt > 0.0) {
        switch (m.transparency) {
            case Transparency::Mask:
                f.mask = true;
                break;
            case Transparency::Interpolated:
                f.interpolated = secondary_allowed || f.interpolated;
                break;
            case Transparency::Filtered:
                f.filtered = secondary_allowed || f.filtered;
                break;
            case Transparency::Refractive:
                f.refraction = secondary_allowed || f.refraction;
                break;
            case Transparency::None:
                break;
        }
        const bool lets_light_through = m.transparency != Transparency::None && m.transparency != Transparency::Mask &&
                                        (m.transparency != Transparency::Filtered || any_positive(m.ot));
        if (lets_light_through && !scene.opaque_shadows) f.transparent_shadows = true;
    }
    if (!secondary_allowed) return;
    const RayWeights w = secondary_rays(m);
    if (w.mirror) f.reflection = true;
    f.max_branching = std::max(f.max_branching, int(w.mirror) + int(w.transmitted));
}

}  // namespace

SceneFeatures analyse_features(const Scene& scene) {
    SceneFeatures f;
    const std::vector<bool> drawn = drawn_prototypes(scene);
    count_objects(scene, drawn, f);
    f.sampling = scene.camera.sampling;
    f.max_depth = scene.max_depth;
    analyse_lights(scene, f);

    // Only materials that some object uses decide what the kernel must contain.
    std::vector<bool> used(scene.materials.size(), false);
    auto use = [&](int m) {
        if (m >= 0 && static_cast<std::size_t>(m) < used.size()) used[static_cast<std::size_t>(m)] = true;
    };
    for (const auto& s : scene.spheres) use(s.material);
    for (const auto& p : scene.planes) use(p.material);
    for (const auto& c : scene.cones) use(c.material);
    analyse_meshes(scene, drawn, used, f);
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        if (used[i]) analyse_material(scene, scene.materials[i], f);
    // Refraction reflects on total internal reflection, so a refractive scene needs the mirror
    // ray even when no material has kr > 0.
    if (f.refraction) f.reflection = true;
    f.cutoff = scene.cutoff > 0.0 && f.max_branching > 0;
    analyse_precision(scene, f);
    if (f.max_branching <= 1)
        f.ray_stack_depth = 1;
    else
        f.ray_stack_depth = 1 + (scene.max_depth - 1) * (f.max_branching - 1);
    return f;
}

std::vector<std::string> SceneFeatures::describe() const {
    auto yes = [](bool b) { return b ? "yes" : "no"; };
    std::vector<std::string> out;
    std::ostringstream s;
    s << "shapes: " << spheres << " spheres, " << planes << " planes, " << cones << " cones, " << triangles
      << " triangles in " << meshes << " meshes";
    if (instances > 0)
        s << "; instances: " << instances << " drawing " << instanced_triangles << " triangles from "
          << prototype_triangles << " stored (a two-level BVH; packets walk the world's level, each ray the instances)";
    out.push_back(s.str());
    s.str("");
    s << "lights: " << point_lights << " point, " << directional_lights << " directional, " << rectangle_lights
      << " rectangle, " << sphere_lights << " sphere; attenuation " << yes(attenuation);
    out.push_back(s.str());
    s.str("");
    s << "specular: phong " << yes(phong) << ", blinn " << yes(blinn)
      << "; combine: " << (spd_combine ? "spd" : "seed");
    out.push_back(s.str());
    s.str("");
    s << "rays: reflection " << yes(reflection) << ", refraction " << yes(refraction) << ", interpolated "
      << yes(interpolated) << ", filtered " << yes(filtered) << ", mask " << yes(mask) << ", transparent shadows "
      << yes(transparent_shadows) << ", cut-off " << yes(cutoff);
    out.push_back(s.str());
    s.str("");
    s << "mesh shading: flat " << yes(flat) << ", gouraud " << yes(gouraud) << ", phong " << yes(smooth)
      << "; textures: image " << yes(image_textures) << ", checker " << yes(checker_textures);
    out.push_back(s.str());
    s.str("");
    const char* sampling_name = sampling == PixelSampling::Centre       ? "centre"
                                : sampling == PixelSampling::SpdCorners ? "spd-corners"
                                                                        : "stratified";
    s << "precision: spheres in "
      << (sphere_fp64
              ? (beyond_double ? "double, and beyond what double holds: " : "double where the device has fp64: ") +
                    precision_object
              : std::string("float"));
    if (triangle_fp64)
        s << "; triangles in "
          << (triangle_beyond_double ? "double, and beyond what double holds: " : "double where the device has fp64: ")
          << triangle_precision_object;
    out.push_back(s.str());
    s.str("");
    s << "ray tree: depth " << max_depth << ", branching " << max_branching << ", stack " << ray_stack_depth
      << "; sampling " << sampling_name;
    out.push_back(s.str());
    return out;
}

}  // namespace luz
