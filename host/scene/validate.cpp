// validate_scene: every rule that scene.h states, for scenes from any loader or built in code.
// Errors throw; doubtful but renderable values become warnings (docs/scene-format.md lists both).
#include "check_in_order.h"
#include "features.h"
#include "geometry.h"
#include "limits.h"
#include "load.h"
#include "util/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace luz {

namespace {

bool finite(double v) { return std::isfinite(v); }
bool finite(const dvec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(const dvec2& v) { return finite(v.x) && finite(v.y); }
bool non_negative(const Color& c) { return finite(c) && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0; }
bool unit(const dvec3& v) { return finite(v) && std::abs(glm::length(v) - 1.0) <= limits::kUnitTolerance; }
bool above_one(const Color& c) { return c.r > 1.0 || c.g > 1.0 || c.b > 1.0; }

std::string str(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

class Validator {
public:
    explicit Validator(Scene& s) : s_(s) {}

    void run() {
        camera();
        if (!non_negative(s_.background)) fail("background must be finite and not negative");
        if (!non_negative(s_.ambient)) fail("ambient must be finite and not negative");
        if (s_.max_depth < 1 || s_.max_depth > limits::kMaxDepth) {
            fail("max_depth must be in 1.." + std::to_string(limits::kMaxDepth) + " (got " +
                 std::to_string(s_.max_depth) + ")");
        }
        if (!(s_.cutoff >= 0.0) || !finite(s_.cutoff)) fail("cutoff must be >= 0 (got " + str(s_.cutoff) + ")");
        if (s_.cutoff > 1.0) warn("cutoff " + str(s_.cutoff) + " > 1 stops nearly every secondary ray");
        for (std::size_t i = 0; i < s_.textures.size(); ++i) texture(i);
        for (std::size_t i = 0; i < s_.materials.size(); ++i) material(i);
        for (std::size_t i = 0; i < s_.lights.size(); ++i) light(i);
        for (std::size_t i = 0; i < s_.spheres.size(); ++i) sphere(i);
        for (std::size_t i = 0; i < s_.planes.size(); ++i) plane(i);
        for (std::size_t i = 0; i < s_.cones.size(); ++i) cone(i);
        for (std::size_t i = 0; i < s_.meshes.size(); ++i) mesh(i);
        for (std::size_t p = 0; p < s_.prototypes.size(); ++p)
            for (std::size_t i = 0; i < s_.prototypes[p].meshes.size(); ++i) prototype_mesh(p, i);
        for (std::size_t i = 0; i < s_.instances.size(); ++i) instance(i);
        beyond_double();  // last: they read every shape, checked above
        triangle_beyond_double();
        if (s_.spheres.empty() && s_.planes.empty() && s_.cones.empty() && s_.triangle_count() == 0 &&
            s_.instanced_triangle_count() == 0) {
            warn("the scene has no objects: every pixel is the background");
        }
        if (s_.lights.empty() && s_.ambient == Color(0.0))
            warn("no lights and no ambient light: every object is black");
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw UserError(s_.source + ": " + what); }
    // At the place a loader read the object ("scene.json: /objects/3"), where it says.
    [[noreturn]] void fail_at(const std::string& where, const std::string& what) const {
        if (where.empty()) fail(what);
        throw UserError(where + ": " + what);
    }
    void warn(const std::string& what) {
        const std::string line = s_.source + ": " + what;
        if (std::find(s_.warnings.begin(), s_.warnings.end(), line) == s_.warnings.end()) s_.warnings.push_back(line);
    }

    // A finite double that float cannot hold would reach the kernels as an infinity. Loaders
    // refuse such numbers where they are written; these checks catch what a transform (a scale
    // of 1e30 on a vertex at 1e10) or code put there.
    void float_range(const std::string& what, double v) {
        if (std::isfinite(v) && !limits::within_float_range(v)) {
            fail(what + " " + str(v) + " " + limits::kBeyondFloatRange);
        }
    }
    void float_range(const std::string& what, const dvec3& v) {
        for (int k = 0; k < 3; ++k) float_range(what, v[k]);
    }

    void camera() {
        const Camera& c = s_.camera;
        if (!finite(c.eye) || !finite(c.look_at) || !finite(c.up)) fail("camera: eye, look_at and up must be finite");
        float_range("camera: eye", c.eye);
        float_range("camera: look_at", c.look_at);
        dvec3 d = c.look_at - c.eye, up = c.up;
        if (!normalize_safely(d)) fail("camera: eye and look_at must differ");
        if (!normalize_safely(up)) fail("camera: up must not be zero");
        if (!(glm::length(glm::cross(d, up)) >= limits::kMinUpSine)) {
            fail("camera: up must not be parallel to the view direction");
        }
        if (!(c.fov_y_deg > 0.0 && c.fov_y_deg < 180.0))
            fail("camera: fov must be in (0, 180) degrees (got " + str(c.fov_y_deg) + ")");
        if (c.width < 1 || c.width > limits::kMaxImageSide || c.height < 1 || c.height > limits::kMaxImageSide) {
            fail("camera: width and height must be in 1.." + std::to_string(limits::kMaxImageSide) + " (got " +
                 std::to_string(c.width) + "x" + std::to_string(c.height) + ")");
        }
        if (c.sampling == PixelSampling::Stratified) {
            if (c.samples_per_axis < 1 || c.samples_per_axis > limits::kMaxStratified) {
                fail("camera: stratified sampling needs N in 1.." + std::to_string(limits::kMaxStratified) + " (got " +
                     std::to_string(c.samples_per_axis) + ")");
            }
        } else if (c.samples_per_axis != 1) {
            fail("camera: samples_per_axis must be 1 unless sampling is stratified");
        }
    }

    void texture(std::size_t i) {
        const Texture& t = s_.textures[i];
        const std::string name = "texture " + std::to_string(i) + (t.path.empty() ? "" : " (" + t.path + ")");
        if (t.kind == TextureKind::Image) {
            if (t.width < 1 || t.height < 1 || t.width > limits::kMaxTextureSide ||
                t.height > limits::kMaxTextureSide) {
                fail(name + ": size must be in 1.." + std::to_string(limits::kMaxTextureSide) + " a side");
            }
            if (t.texels.size() != static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) * 3) {
                fail(name + ": texels must hold width*height*3 floats");
            }
            for (float v : t.texels) {
                if (!std::isfinite(v) || v < 0.0f) fail(name + ": texels must be finite and not negative");
            }
        } else {
            if (!(t.scale > 0.0) || !finite(t.scale)) fail(name + ": checker scale must be > 0");
            if (!non_negative(t.colour_a) || !non_negative(t.colour_b))
                fail(name + ": checker colours must be finite and not negative");
        }
    }

    void material(std::size_t i) {
        const Material& m = s_.materials[i];
        const std::string name = "material " + (m.name.empty() ? std::to_string(i) : "'" + m.name + "'");
        const std::pair<const char*, const Color*> colours[] = {
            {"ka", &m.ka}, {"kd", &m.kd}, {"ks", &m.ks}, {"kr", &m.kr}, {"ot", &m.ot}};
        for (const auto& [field, c] : colours) {
            if (!non_negative(*c)) fail(name + ": " + field + " must be finite and not negative");
            if (above_one(*c))
                warn(name + ": " + field + " has a channel above 1 (reflects more light than it receives)");
        }
        if (!(m.ns >= 0.0) || !finite(m.ns)) fail(name + ": ns must be >= 0 (got " + str(m.ns) + ")");
        if (!(m.kt >= 0.0 && m.kt <= 1.0)) fail(name + ": kt must be in [0, 1] (got " + str(m.kt) + ")");
        if (!(m.ior > 0.0) || !finite(m.ior) || !(m.ior_outside > 0.0) || !finite(m.ior_outside)) {
            fail(name + ": ior and ior_outside must be > 0");
        }
        if (m.transparency == Transparency::None && m.kt > 0.0)
            warn(name + ": kt > 0 without a transparency mode has no effect");
        if (m.transparency != Transparency::None && m.kt == 0.0) warn(name + ": transparent with kt = 0: drawn opaque");
        if (m.texture < -1 || m.texture >= static_cast<int>(s_.textures.size())) {
            fail(name + ": texture index " + std::to_string(m.texture) + " out of range");
        }
    }

    void light(std::size_t i) {
        const Light& l = s_.lights[i];
        const std::string name = "light " + std::to_string(i);
        if (!non_negative(l.intensity)) fail(name + ": intensity must be finite and not negative");
        if (l.intensity == Color(0.0)) warn(name + ": intensity 0 adds nothing");
        if (!finite(l.position)) fail(name + ": position must be finite");
        float_range(name + ": position", l.position);
        const Attenuation& a = l.attenuation;
        if (!(a.a0 >= 0.0 && a.a1 >= 0.0 && a.a2 >= 0.0) || !finite(a.a0) || !finite(a.a1) || !finite(a.a2)) {
            fail(name + ": attenuation coefficients must be finite and not negative");
        }
        if (a.a0 == 0.0 && a.a1 == 0.0 && a.a2 == 0.0) fail(name + ": attenuation coefficients must not all be 0");
        const bool area = l.kind == LightKind::Rectangle || l.kind == LightKind::Sphere;
        if (area) {
            if (l.samples < 1 || l.samples > limits::kMaxAreaSamples) {
                fail(name + ": samples must be in 1.." + std::to_string(limits::kMaxAreaSamples) + " (got " +
                     std::to_string(l.samples) + ")");
            }
        } else if (l.samples != 1) {
            fail(name + ": samples must be 1 for point and directional lights");
        }
        switch (l.kind) {
            case LightKind::Point:
                break;
            case LightKind::Directional:
                if (!unit(l.direction)) fail(name + ": direction must be a unit vector");
                break;
            case LightKind::Rectangle:
                if (!finite(l.edge_u) || !finite(l.edge_v) || !(glm::length(glm::cross(l.edge_u, l.edge_v)) > 0.0)) {
                    fail(name + ": edge_u and edge_v must be finite, non-zero and not parallel");
                }
                float_range(name + ": edge_u", l.edge_u);
                float_range(name + ": edge_v", l.edge_v);
                break;
            case LightKind::Sphere:
                if (!(l.radius > 0.0) || !finite(l.radius)) fail(name + ": radius must be > 0");
                float_range(name + ": radius", l.radius);
                break;
        }
    }

    void material_index(int m, const std::string& name) {
        if (m < 0 || m >= static_cast<int>(s_.materials.size())) {
            fail(name + ": material index " + std::to_string(m) + " out of range (" +
                 std::to_string(s_.materials.size()) + " materials)");
        }
    }

    void sphere(std::size_t i) {
        const Sphere& s = s_.spheres[i];
        const std::string name = "sphere " + std::to_string(i);
        if (!finite(s.centre)) fail(name + ": centre must be finite");
        if (!(s.radius > 0.0) || !finite(s.radius)) fail(name + ": radius must be > 0 (got " + str(s.radius) + ")");
        float_range(name + ": centre", s.centre);
        float_range(name + ": radius", s.radius);
        material_index(s.material, name);
    }

    // A sphere so large against the scene's smallest feature that not even double places its
    // surface (scene/features.h): both engines would render it wrong, the kernels with a warning
    // only. Refused, saying by how much and what would work.
    void beyond_double() {
        const std::optional<SphereBeyondDouble> b = sphere_beyond_double(s_);
        if (!b) return;
        const Sphere& sp = s_.spheres[b->index];
        std::ostringstream o;
        o.precision(3);
        o << "sphere " << b->index << " (centre (" << sp.centre.x << ", " << sp.centre.y << ", " << sp.centre.z
          << "), radius " << sp.radius << ") is beyond what double precision can place: |c| + r is " << b->ratio
          << " times the scene's smallest feature (" << b->feature << "), and even double rounds its surface by about "
          << b->magnitude * 12 * 0x1p-53 << " units; at most " << b->max_ratio << " times (|c| + r up to "
          << b->max_ratio * b->feature << " here) renders right, or make the ground a plane";
        if (sp.where.empty()) fail(o.str());
        throw UserError(sp.where + ": " + o.str());
    }

    // The same for the largest triangle (a mesh's or an instance's, in world space): refused as
    // such a sphere is, naming where it was read, by how much and what would work.
    void triangle_beyond_double() {
        const std::optional<TriangleBeyondDouble> b = luz::triangle_beyond_double(s_);
        if (!b) return;
        std::ostringstream o;
        o.precision(3);
        o << b->object << " (longest edge " << b->edge
          << ") is beyond what double precision can place: its longest edge is " << b->ratio
          << " times the smallest feature of the other objects (" << b->feature << "); at most " << b->max_ratio
          << " times (a longest edge up to " << b->max_ratio * b->feature
          << " here) renders right, or make the ground a plane";
        throw UserError(b->where + ": " + o.str());
    }

    void plane(std::size_t i) {
        const Plane& p = s_.planes[i];
        const std::string name = "plane " + std::to_string(i);
        if (!finite(p.point)) fail(name + ": point must be finite");
        float_range(name + ": point", p.point);
        if (!unit(p.normal)) fail(name + ": normal must be a unit vector");
        if (!unit(p.u_axis) || std::abs(glm::dot(p.u_axis, p.normal)) > limits::kUnitTolerance) {
            fail(name + ": u_axis must be a unit vector perpendicular to the normal");
        }
        if (glm::length(p.v_axis - glm::cross(p.normal, p.u_axis)) > limits::kUnitTolerance) {
            fail(name + ": v_axis must be cross(normal, u_axis)");
        }
        material_index(p.material, name);
    }

    void cone(std::size_t i) {
        const Cone& c = s_.cones[i];
        const std::string name = "cone " + std::to_string(i);
        if (!finite(c.base) || !finite(c.apex)) fail(name + ": base and apex must be finite");
        if (!(glm::length(c.apex - c.base) > 0.0)) fail(name + ": base and apex must differ");
        if (!(c.base_radius >= 0.0 && c.apex_radius >= 0.0) || !finite(c.base_radius) || !finite(c.apex_radius)) {
            fail(name + ": radii must be finite and >= 0");
        }
        if (c.base_radius == 0.0 && c.apex_radius == 0.0) fail(name + ": radii must not both be 0");
        float_range(name + ": base", c.base);
        float_range(name + ": apex", c.apex);
        float_range(name + ": base radius", c.base_radius);
        float_range(name + ": apex radius", c.apex_radius);
        material_index(c.material, name);
    }

    void mesh(std::size_t i) {
        const Mesh& m = s_.meshes[i];
        mesh(m, "mesh " + std::to_string(i) + (m.name.empty() ? "" : " (" + m.name + ")"));
    }

    void prototype_mesh(std::size_t p, std::size_t i) {
        const Prototype& proto = s_.prototypes[p];
        const Mesh& m = proto.meshes[i];
        mesh(m, "instanced mesh \"" + proto.name + "\" part " + std::to_string(i) +
                    (m.name.empty() ? "" : " (" + m.name + ")"));
    }

    // An instance's transform: finite, affine, invertible, and its mesh's corners in float range.
    void instance(std::size_t i) {
        const Instance& inst = s_.instances[i];
        const std::string name = "instance " + std::to_string(i);
        if (inst.prototype < 0 || static_cast<std::size_t>(inst.prototype) >= s_.prototypes.size())
            fail_at(inst.where, name + ": mesh index " + std::to_string(inst.prototype) + " out of range");
        const glm::dmat4& m = inst.to_world;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!finite(m[c][r])) fail_at(inst.where, name + ": the transform must be finite");
        if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
            fail_at(inst.where, name + ": the transform must be affine");
        const glm::dmat3 l(m);
        const double scale = glm::length(l[0]) * glm::length(l[1]) * glm::length(l[2]);
        if (!(std::abs(glm::determinant(l)) > 1e-9 * scale)) fail_at(inst.where, name + ": the transform is singular");
        transform_in_float_range(inst.where, name, m);
        // The corners of the mesh's box bound where its points go (the box of an affine image is
        // spanned by the images of the corners).
        const auto [lo, hi] = prototype_box(static_cast<std::size_t>(inst.prototype));
        if (!(lo.x <= hi.x)) return;
        for (int c = 0; c < 8; ++c) {
            const dvec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
            const dvec3 w(m * glm::dvec4(corner, 1.0));
            for (int k = 0; k < 3; ++k)
                if (!limits::within_float_range(w[k]))
                    fail_at(inst.where, name + ": a corner of its mesh " + str(w[k]) + " " + limits::kBeyondFloatRange);
        }
    }

    // The kernels hold an instance's transform and its inverse in float (shared/types.h,
    // LuzInstance): an entry beyond float's range would be an infinity there, and a row whose
    // largest entry is under float's smallest normal number (the inverse of a scale of 1e39) would
    // be flushed to zero on many devices, so that every ray missed the instance, or hit it
    // wrong. Smaller entries beside a normal one (a rotation's rounding) only round.
    void transform_in_float_range(const std::string& where, const std::string& name, const glm::dmat4& to_world) {
        const glm::dmat4 to_object = glm::inverse(to_world);
        const std::pair<const char*, const glm::dmat4*> matrices[] = {{"transform", &to_world},
                                                                      {"inverse transform", &to_object}};
        for (const auto& [what, mp] : matrices) {
            const glm::dmat4& m = *mp;
            for (int r = 0; r < 3; ++r) {
                double largest = 0;
                for (int c = 0; c < 4; ++c) {
                    if (!limits::within_float_range(m[c][r]) || !finite(m[c][r]))
                        fail_at(where, name + ": its " + what + " has an entry " + str(m[c][r]) + " (row " +
                                           std::to_string(r) + ") that " + limits::kBeyondFloatRange);
                    if (c < 3) largest = std::max(largest, std::abs(m[c][r]));
                }
                if (largest < double(std::numeric_limits<float>::min()))
                    fail_at(where,
                            name + ": its " + what + "'s row " + std::to_string(r) + " has no entry above " +
                                str(double(std::numeric_limits<float>::min())) +
                                " (float's smallest normal number), in which the kernels hold it: the scale is beyond "
                                "float's range");
            }
        }
    }

    // The per-item loops on the host's threads (check_in_order.h): 16 flat copies of benchy are
    // 3.6 M triangles, and validation was a third of their load on one thread. The error is the
    // one a single thread reports: the first bad item of the first failing rule, in this order.
    // A prototype's box, once per prototype (64 instances of one benchy would scan it 64 times).
    std::pair<dvec3, dvec3> prototype_box(std::size_t p) {
        if (prototype_boxes_.size() != s_.prototypes.size()) prototype_boxes_.assign(s_.prototypes.size(), {});
        std::optional<std::pair<dvec3, dvec3>>& box = prototype_boxes_[p];
        if (!box) {
            dvec3 lo(INFINITY), hi(-INFINITY);
            for (const Mesh& mesh : s_.prototypes[p].meshes)
                for (const dvec3& q : mesh.positions) {
                    lo = glm::min(lo, q);
                    hi = glm::max(hi, q);
                }
            box.emplace(lo, hi);
        }
        return *box;
    }

    void mesh(const Mesh& m, const std::string& name) {
        material_index(m.material, name);
        check_in_order(m.positions.size(), [&](std::size_t i) {
            const dvec3& p = m.positions[i];
            if (!finite(p)) fail(name + ": positions must be finite");
            float_range(name + ": a position", p);
        });
        check_in_order(m.normals.size(), [&](std::size_t i) {
            if (!unit(m.normals[i])) fail(name + ": normals must be unit vectors");
        });
        check_in_order(m.uvs.size(), [&](std::size_t i) {
            if (!finite(m.uvs[i])) fail(name + ": uvs must be finite");
        });
        const auto check_indices = [&](const std::vector<glm::ivec3>& tris, std::size_t count, const char* what) {
            check_in_order(tris.size(), [&](std::size_t t) {
                for (int k = 0; k < 3; ++k) {
                    if (tris[t][k] < 0 || static_cast<std::size_t>(tris[t][k]) >= count) {
                        fail(name + ": triangle " + std::to_string(t) + ": " + what + " index " +
                             std::to_string(tris[t][k]) + " out of range (" + std::to_string(count) + ")");
                    }
                }
            });
        };
        check_indices(m.triangles, m.positions.size(), "position");
        if (!m.triangle_normals.empty()) {
            if (m.triangle_normals.size() != m.triangles.size())
                fail(name + ": triangle_normals must be empty or match triangles");
            check_indices(m.triangle_normals, m.normals.size(), "normal");
        }
        if (!m.triangle_uvs.empty()) {
            if (m.triangle_uvs.size() != m.triangles.size())
                fail(name + ": triangle_uvs must be empty or match triangles");
            check_indices(m.triangle_uvs, m.uvs.size(), "uv");
        }
        check_in_order(m.triangles.size(), [&](std::size_t t) {
            const glm::ivec3& tr = m.triangles[t];
            if (degenerate_triangle(m.positions[static_cast<std::size_t>(tr.x)],
                                    m.positions[static_cast<std::size_t>(tr.y)],
                                    m.positions[static_cast<std::size_t>(tr.z)])) {
                fail(name + ": triangle " + std::to_string(t) + " is degenerate (no area)");
            }
        });
        if (m.triangles.empty()) warn(name + ": no triangles");
        winding_against_normals(m, name);
    }

    // Exporters often write clockwise faces around outward normals (or the reverse). Both engines
    // trust the normals over the winding (scene.h), so this renders right; the warning says the
    // file is inconsistent, once per mesh, when most faces with normals disagree.
    void winding_against_normals(const Mesh& m, const std::string& name) {
        if (m.triangle_normals.empty()) return;
        const auto [with_normals, against] = sum_in_parallel(m.triangles.size(), [&](std::size_t t) {
            const glm::ivec3& tn = m.triangle_normals[t];
            if (tn[0] < 0) return std::pair<std::size_t, std::size_t>(0, 0);
            const glm::ivec3& tr = m.triangles[t];
            const dvec3 p0 = m.positions[static_cast<std::size_t>(tr.x)],
                        p1 = m.positions[static_cast<std::size_t>(tr.y)],
                        p2 = m.positions[static_cast<std::size_t>(tr.z)];
            const dvec3 sum = m.normals[static_cast<std::size_t>(tn.x)] + m.normals[static_cast<std::size_t>(tn.y)] +
                              m.normals[static_cast<std::size_t>(tn.z)];
            return std::pair<std::size_t, std::size_t>(1, glm::dot(glm::cross(p1 - p0, p2 - p0), sum) < 0 ? 1 : 0);
        });
        if (with_normals > 0 && 2 * against > with_normals) {
            warn(name + ": the vertex normals point against the winding on " + std::to_string(against) + " of " +
                 std::to_string(with_normals) + " faces; the normals decide which side is the front");
        }
    }

    Scene& s_;
    std::vector<std::optional<std::pair<dvec3, dvec3>>> prototype_boxes_;
};

}  // namespace

void validate_scene(Scene& scene) { Validator(scene).run(); }

}  // namespace luz
