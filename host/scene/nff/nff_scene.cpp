// Eric Haines' Neutral File Format with the SPD conventions (../shared/scenes/spd/README.md;
// the mapping is documented in docs/scene-format.md, "NFF").
#include "scene/geometry.h"
#include "scene/lexing.h"
#include "scene/limits.h"
#include "scene/load.h"
#include "scene/nff/nff_tokens.h"
#include "scene/polygon.h"
#include "scene/text_file.h"
#include "util/error.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace luz {

namespace {

class NffParser {
public:
    NffParser(std::string_view text, const std::string& source) : tokens_(text), source_(source) {
        scene_.source = source;
    }

    Scene run() {
        while (const auto t = tokens_.next()) statement(*t);
        finish();
        return std::move(scene_);
    }

private:
    [[noreturn]] void fail(int line, const std::string& message) const { throw UserError(source_, line, message); }

    // The next token as a number; `what` names it in messages ("s: radius").
    double number(const NffToken& kw, const char* what, Magnitude magnitude = Magnitude::Float) {
        const auto t = tokens_.next();
        if (!t) {
            // The statement may have begun lines before the end of the file: say where.
            const std::string started = kw.line == tokens_.last_line() ? "" : " (line " + std::to_string(kw.line) + ")";
            fail(tokens_.last_line(),
                 std::string(kw.text) + started + ": the file ends where " + what + " was expected (truncated?)");
        }
        double v = 0.0;
        const NumberStatus st = parse_double(t->text, v, magnitude);
        if (st != NumberStatus::Ok) {
            fail(t->line, std::string(kw.text) + ": " + what + ": " + quote_token(t->text) + " " + describe(st) +
                              (st == NumberStatus::NotANumber ? " (too few numbers?)" : ""));
        }
        return v;
    }
    dvec3 vec3(const NffToken& kw, const char* what, Magnitude magnitude = Magnitude::Float) {
        const double x = number(kw, what, magnitude), y = number(kw, what, magnitude), z = number(kw, what, magnitude);
        return {x, y, z};
    }
    bool number_follows() {
        const auto t = tokens_.peek();
        double v;
        return t && parse_double(t->text, v) != NumberStatus::NotANumber;
    }

    void require_view(const NffToken& kw) {
        if (!view_line_) fail(kw.line, std::string(kw.text) + " outside a view: it must follow a 'v' line");
    }

    void statement(const NffToken& kw) {
        const std::string_view k = kw.text;
        if (k == "v") {
            if (view_line_) fail(kw.line, "a second view (v); the first is at line " + std::to_string(view_line_));
            view_line_ = kw.line;
        } else if (k == "from") {
            require_view(kw);
            scene_.camera.eye = vec3(kw, "eye position");
            from_line_ = kw.line;
        } else if (k == "at") {
            require_view(kw);
            scene_.camera.look_at = vec3(kw, "look-at point");
            at_line_ = kw.line;
        } else if (k == "up") {
            require_view(kw);
            scene_.camera.up = vec3(kw, "up vector", Magnitude::Any);
            up_line_ = kw.line;
            if (!normalize_safely(scene_.camera.up)) fail(kw.line, "up: the up vector must not be zero");
        } else if (k == "angle") {
            require_view(kw);
            const double a = number(kw, "field of view");
            if (!(a > 0.0 && a < 180.0))
                fail(kw.line, "angle: the field of view must be in (0, 180) degrees, not " + num(a));
            scene_.camera.fov_y_deg = a;
            angle_line_ = kw.line;
        } else if (k == "hither") {
            require_view(kw);
            number(kw, "hither distance");  // a z-buffer's near plane: a ray tracer ignores it
        } else if (k == "resolution") {
            require_view(kw);
            scene_.camera.width = resolution(kw, "width");
            scene_.camera.height = resolution(kw, "height");
        } else if (k == "b") {
            scene_.background = colour(kw, "background colour");
        } else if (k == "l") {
            light(kw);
        } else if (k == "f") {
            material(kw);
        } else if (k == "s") {
            sphere(kw);
        } else if (k == "c") {
            cone(kw);
        } else if (k == "p" || k == "pp") {
            polygon(kw, k == "pp");
        } else {
            double v;
            if (parse_double(k, v) != NumberStatus::NotANumber) {
                fail(kw.line, "a number " + quote_token(k) +
                                  " where a keyword was expected (too many numbers in the statement before?)");
            }
            fail(kw.line, "unknown keyword " + quote_token(k));
        }
    }

    static std::string num(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }

    int resolution(const NffToken& kw, const char* what) {
        const double v = number(kw, what);
        if (v != std::floor(v) || v < 1 || v > limits::kMaxImageSide) {
            fail(kw.line, std::string("resolution: ") + what + " must be an integer in 1.." +
                              std::to_string(limits::kMaxImageSide) + ", not " + num(v));
        }
        return static_cast<int>(v);
    }

    Color colour(const NffToken& kw, const char* what) {
        const dvec3 c = vec3(kw, what);
        if (c.r < 0.0 || c.g < 0.0 || c.b < 0.0)
            fail(kw.line, std::string(kw.text) + ": " + what + " must not be negative");
        return c;
    }

    void light(const NffToken& kw) {
        Light l;
        l.kind = LightKind::Point;
        l.position = vec3(kw, "light position");
        const bool coloured = number_follows();
        if (coloured) l.intensity = colour(kw, "light colour");
        light_has_colour_.push_back(coloured);
        scene_.lights.push_back(l);
    }

    void material(const NffToken& kw) {
        const Color c = colour(kw, "colour");
        const double kd = number(kw, "Kd"), ks = number(kw, "Ks"), shine = number(kw, "Shine");
        const double t = number(kw, "T"), ior = number(kw, "index of refraction");
        if (kd < 0.0 || ks < 0.0) fail(kw.line, "f: Kd and Ks must not be negative");
        if (shine < 0.0) fail(kw.line, "f: Shine must not be negative, not " + num(shine));
        if (t < 0.0 || t > 1.0) fail(kw.line, "f: T must be in [0, 1], not " + num(t));
        if (t > 0.0 && !(ior > 0.0))
            fail(kw.line, "f: a transmitting material (T > 0) needs an index of refraction > 0, not " + num(ior));
        const std::array<double, 8> key{c.r, c.g, c.b, kd, ks, shine, t, t > 0.0 ? ior : 0.0};
        // Repeated identical f lines (the teapot's checkerboard) share one material.
        if (const auto it = material_of_.find(key); it != material_of_.end()) {
            current_material_ = it->second;
            return;
        }
        Material m;
        m.name = "f@" + std::to_string(kw.line);
        m.ka = m.kd = c * kd;
        m.ks = Color(ks);
        m.kr = Color(ks);
        m.ns = shine;
        m.specular = SpecularModel::Phong;
        m.combine = CombineRule::Spd;
        m.shading = MeshShading::Phong;
        if (t > 0.0) {
            m.transparency = Transparency::Refractive;
            m.kt = t;
            m.ior = ior;
        }
        current_material_ = static_cast<int>(scene_.materials.size());
        material_of_[key] = current_material_;
        scene_.materials.push_back(m);
    }

    int object_material(const NffToken& kw) {
        if (current_material_ < 0) {
            scene_.warnings.push_back(
                UserError::located(source_, kw.line, "an object before any material (f): using white, Kd 1"));
            Material m;
            m.name = "default";
            m.ka = m.kd = Color(1.0);
            m.ks = Color(0.0);
            m.combine = CombineRule::Spd;
            current_material_ = static_cast<int>(scene_.materials.size());
            scene_.materials.push_back(m);
        }
        return current_material_;
    }

    void sphere(const NffToken& kw) {
        Sphere s;
        s.centre = vec3(kw, "centre");
        s.radius = number(kw, "radius");
        if (!(s.radius > 0.0)) {
            fail(kw.line, "s: the radius must be > 0, not " + num(s.radius) +
                              (s.radius < 0.0 ? " (NFF's inside-only negative radii are not supported)" : ""));
        }
        s.material = object_material(kw);
        s.where = source_ + ":" + std::to_string(kw.line);
        scene_.spheres.push_back(s);
    }

    void cone(const NffToken& kw) {
        Cone c;
        c.base = vec3(kw, "base centre");
        c.base_radius = number(kw, "base radius");
        c.apex = vec3(kw, "apex centre");
        c.apex_radius = number(kw, "apex radius");
        if (c.base_radius < 0.0 || c.apex_radius < 0.0) {
            fail(kw.line, "c: radii must not be negative (NFF's inside-only negative radii are not supported)");
        }
        if (c.base_radius == 0.0 && c.apex_radius == 0.0)
            fail(kw.line, "c: the base and apex radii must not both be 0");
        if (!(glm::length(c.apex - c.base) > 0.0)) fail(kw.line, "c: the base and apex must differ");
        c.material = object_material(kw);
        scene_.cones.push_back(c);
    }

    void polygon(const NffToken& kw, bool patch) {
        const std::size_t n = vertex_count(kw, patch);
        std::vector<dvec3> v, nrm;
        v.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            v.push_back(vec3(kw, "vertex"));
            if (patch) nrm.push_back(vec3(kw, "vertex normal", Magnitude::Any));
        }
        const int material = object_material(kw);
        const Triangulation tri = triangulate_polygon(v, limits::kPlanarity);
        if (!tri.error.empty()) {
            if (tri.error.find("no area") == std::string::npos)
                fail(kw.line, std::string(kw.text) + ": the polygon " + tri.error);
            if (degenerate_++ == 0) first_degenerate_ = kw.line;
            return;
        }

        Mesh& mesh = mesh_for(material, patch);
        const int base = static_cast<int>(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), v.begin(), v.end());
        if (patch)
            add_patch_triangles(kw, mesh, tri, base, v, nrm);
        else
            for (const glm::ivec3& t : tri.triangles) mesh.triangles.push_back(t + base);
    }

    // A polygon's (p) or patch's (pp) vertex count: at least 3, at most the limit, and no more
    // than the rest of the file can hold.
    std::size_t vertex_count(const NffToken& kw, bool patch) {
        const auto count = tokens_.next();
        long long n = 0;
        if (!count || !parse_int(count->text, 0, 1LL << 40, n)) {
            fail(count ? count->line : kw.line,
                 std::string(kw.text) + ": expected the vertex count" +
                     (count ? ", got " + quote_token(count->text) : std::string(", got the end of the file")));
        }
        if (n < 3)
            fail(kw.line, std::string(kw.text) + ": a polygon needs at least 3 vertices, not " + std::to_string(n));
        if (static_cast<std::size_t>(n) > limits::kMaxPolygonVertices) {
            fail(kw.line, std::string(kw.text) + ": " + std::to_string(n) + " vertices; at most " +
                              std::to_string(limits::kMaxPolygonVertices) + " are supported");
        }
        // Each number takes at least two bytes (a digit and a separator): a count the rest of
        // the file cannot hold is refused before anything is allocated for it.
        const std::size_t per_vertex = patch ? 6 : 3;
        if (static_cast<std::size_t>(n) * per_vertex * 2 > tokens_.bytes_left() + 1) {
            fail(kw.line, std::string(kw.text) + ": declares " + std::to_string(n) +
                              " vertices but the rest of the file is too short to hold them (truncated?)");
        }
        return static_cast<std::size_t>(n);
    }

    // A patch's triangles with its vertex normals (from mesh's positions[base]), each normal
    // normalised; a triangle with a zero-length one is shaded flat with its face normal instead.
    void add_patch_triangles(const NffToken& kw, Mesh& mesh, const Triangulation& tri, int base,
                             const std::vector<dvec3>& v, const std::vector<dvec3>& nrm) {
        const int nbase = static_cast<int>(mesh.normals.size());
        std::vector<bool> usable(nrm.size());
        for (std::size_t i = 0; i < nrm.size(); ++i) {
            dvec3 n = nrm[i];
            usable[i] = normalize_safely(n);
            mesh.normals.push_back(usable[i] ? n : dvec3(0.0, 0.0, 1.0));
        }
        const auto corner = [](const glm::ivec3& t, int k) { return static_cast<std::size_t>(t[k]); };
        for (const glm::ivec3& t : tri.triangles) {
            mesh.triangles.push_back(t + base);
            if (usable[corner(t, 0)] && usable[corner(t, 1)] && usable[corner(t, 2)]) {
                mesh.triangle_normals.push_back(t + nbase);
                continue;
            }
            if (zero_normals_++ == 0) first_zero_normal_ = kw.line;
            dvec3 face = glm::cross(v[corner(t, 1)] - v[corner(t, 0)], v[corner(t, 2)] - v[corner(t, 0)]);
            normalize_safely(face);  // not degenerate: the triangulation dropped those
            const int fi = static_cast<int>(mesh.normals.size());
            mesh.normals.push_back(face);
            mesh.triangle_normals.push_back(glm::ivec3(fi));
        }
    }

    // Polygons of one material go into one mesh, patches (with normals) into another.
    Mesh& mesh_for(int material, bool patch) {
        const auto key = std::make_pair(material, patch);
        auto it = mesh_of_.find(key);
        if (it == mesh_of_.end()) {
            it = mesh_of_.emplace(key, scene_.meshes.size()).first;
            Mesh m;
            m.name = std::string(patch ? "patches" : "polygons") + " of " +
                     scene_.materials[static_cast<std::size_t>(material)].name;
            m.material = material;
            scene_.meshes.push_back(std::move(m));
        }
        return scene_.meshes[it->second];
    }

    void finish() {
        if (!view_line_)
            fail(tokens_.last_line(),
                 "no view (v): an NFF scene needs 'v' with from, at, up, angle and resolution (hither is optional)");
        if (!from_line_ || !at_line_ || !up_line_ || !angle_line_) {
            fail(view_line_, "the view lacks " + std::string(!from_line_ ? "'from'"
                                                             : !at_line_ ? "'at'"
                                                             : !up_line_ ? "'up'"
                                                                         : "'angle'"));
        }
        dvec3 d = scene_.camera.look_at - scene_.camera.eye;
        if (!normalize_safely(d)) fail(at_line_, "at: the look-at point must differ from the eye (from)");
        if (!(glm::length(glm::cross(d, scene_.camera.up)) >= limits::kMinUpSine)) {
            fail(up_line_, "up: the up vector must not be parallel to the view direction (at - from)");
        }
        // The SPD's suggestion: each of n lights, and the ambient term, sqrt(n)/(2n).
        const double n = static_cast<double>(std::max<std::size_t>(scene_.lights.size(), 1));
        const double level = std::sqrt(n) / (2.0 * n);
        for (std::size_t i = 0; i < scene_.lights.size(); ++i) {
            if (!light_has_colour_[i]) scene_.lights[i].intensity = Color(level);
        }
        scene_.ambient = Color(level);
        if (degenerate_ > 0) {
            scene_.warnings.push_back(UserError::located(
                source_, first_degenerate_,
                "skipped " + std::to_string(degenerate_) + " degenerate polygon(s) (no area); this is the first"));
        }
        if (zero_normals_ > 0) {
            scene_.warnings.push_back(UserError::located(
                source_, first_zero_normal_,
                std::to_string(zero_normals_) +
                    " patch triangle(s) with a zero-length vertex normal shaded flat; this is the first"));
        }
        validate_scene(scene_);
    }

    NffTokens tokens_;
    const std::string& source_;
    Scene scene_;
    int view_line_ = 0, from_line_ = 0, at_line_ = 0, up_line_ = 0, angle_line_ = 0;
    std::vector<bool> light_has_colour_;
    std::map<std::array<double, 8>, int> material_of_;
    int current_material_ = -1;
    std::map<std::pair<int, bool>, std::size_t> mesh_of_;
    std::size_t degenerate_ = 0, zero_normals_ = 0;
    int first_degenerate_ = 0, first_zero_normal_ = 0;
};

}  // namespace

Scene parse_nff_scene(std::string_view text, const std::string& source) {
    return NffParser(without_utf8_bom(text), source).run();
}

}  // namespace luz
