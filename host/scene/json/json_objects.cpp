// The native JSON format: the "objects" array (docs/scene-format.md). Transforms are baked into
// world-space geometry here.
#include "scene/geometry.h"
#include "scene/json/json_scene.h"
#include "scene/limits.h"
#include "scene/obj/obj_import.h"
#include "scene/polygon.h"
#include "scene/text_file.h"
#include "scene/transform.h"
#include "util/error.h"
#include "util/work_progress.h"

#include <cmath>

namespace luz {

namespace {

// "matrix": four rows of four numbers, as written on paper (p' = M·[p, 1]); affine and invertible.
Transform read_matrix(const JsonNode& node) {
    node.array_size(4, 4);
    glm::dmat4 m(1.0);
    for (int r = 0; r < 4; ++r) {
        const JsonNode row = node.element(static_cast<std::size_t>(r));
        row.array_size(4, 4);
        for (int c = 0; c < 4; ++c) m[c][r] = row.element(static_cast<std::size_t>(c)).number();
    }
    if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
        node.element(3).fail("the last row must be [0, 0, 0, 1] (an affine transform)");
    // Singular, or so near it that its inverse (normals, an instance's object-space rays) has no
    // float digits left: |det| against the product of the column lengths (1 for a rotation).
    const glm::dmat3 l(m);
    const double scale = glm::length(l[0]) * glm::length(l[1]) * glm::length(l[2]);
    if (!(std::abs(glm::determinant(l)) > 1e-9 * scale))
        node.fail("the matrix is singular (its 3x3 part has determinant " + std::to_string(glm::determinant(l)) +
                  "): it would flatten the object");
    return Transform(m);
}

Transform read_transform(const std::optional<JsonNode>& node) {
    if (!node) return {};
    if (node->is_object() && node->has("matrix")) {
        node->allow_only({"matrix"});
        return read_matrix(node->at("matrix"));
    }
    node->allow_only({"translate", "rotate", "scale", "matrix"});
    dvec3 t(0.0), r(0.0), s(1.0);
    if (auto n = node->find("translate")) t = n->vec3();
    if (auto n = node->find("rotate")) r = n->vec3();
    if (auto n = node->find("scale")) {
        s = n->raw().is_number() ? dvec3(n->number()) : n->vec3();
        if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) n->fail("no scale factor may be 0 (it would flatten the object)");
    }
    return Transform(t, r, s);
}

// Spheres and cones stay spheres and cones only under uniform scaling.
void require_uniform(const Transform& t, const JsonNode& object, const char* kind) {
    if (!t.is_uniform()) {
        const JsonNode transform = object.at("transform");
        (transform.has("scale") ? transform.at("scale") : transform)
            .fail(std::string("a ") + kind + " cannot be scaled non-uniformly (it would no longer be a " + kind +
                  "); use the same factor on every axis");
    }
}

// Array readers that build per-element nodes only to report an error: inline meshes can hold
// hundreds of thousands of numbers.
double raw_number(const JsonNode& array, std::size_t i, std::size_t k, const Json& v, Magnitude magnitude) {
    if (!v.is_number()) array.element(i).element(k).number();  // fails with the right path
    const double d = v.get<double>();
    if (!std::isfinite(d) || (magnitude == Magnitude::Float && !limits::within_float_range(d)))
        array.element(i).element(k).number(magnitude);
    return d;
}

std::vector<dvec3> read_vec3_array(const JsonNode& array, std::size_t min, Magnitude magnitude = Magnitude::Float) {
    const std::size_t n = array.array_size(min, static_cast<std::size_t>(-1));
    std::vector<dvec3> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Json& e = array.raw()[i];
        if (!e.is_array() || e.size() != 3) array.element(i).vec3();
        out.push_back({raw_number(array, i, 0, e[0], magnitude), raw_number(array, i, 1, e[1], magnitude),
                       raw_number(array, i, 2, e[2], magnitude)});
    }
    return out;
}

std::vector<dvec3> read_normal_array(const JsonNode& array, std::size_t count) {
    const std::size_t n = array.array_size(0, static_cast<std::size_t>(-1));
    if (n != count)
        array.fail("must have one normal per vertex (" + std::to_string(count) + "), not " + std::to_string(n));
    std::vector<dvec3> out = read_vec3_array(array, count, Magnitude::Any);
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!normalize_safely(out[i])) array.element(i).fail("a normal must be a non-zero vector");
    }
    return out;
}

std::vector<dvec2> read_uv_array(const JsonNode& array, std::size_t count) {
    const std::size_t n = array.array_size(count, count);
    std::vector<dvec2> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Json& e = array.raw()[i];
        if (!e.is_array() || e.size() != 2) array.element(i).vec2();
        out.push_back(
            {raw_number(array, i, 0, e[0], Magnitude::Float), raw_number(array, i, 1, e[1], Magnitude::Float)});
    }
    return out;
}

std::vector<glm::ivec3> read_index_array(const JsonNode& array, std::size_t vertex_count) {
    const std::size_t n = array.array_size(1, static_cast<std::size_t>(-1));
    std::vector<glm::ivec3> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Json& e = array.raw()[i];
        if (!e.is_array() || e.size() != 3) array.element(i).array_size(3, 3);
        glm::ivec3 t;
        for (std::size_t k = 0; k < 3; ++k) {
            const Json& v = e[k];
            const bool ok = v.is_number_integer() && v.get<long long>() >= 0 &&
                            v.get<long long>() < static_cast<long long>(vertex_count);
            if (!ok) {
                array.element(i).element(k).integer_in(0, static_cast<long long>(vertex_count) - 1);
                array.element(i).element(k).fail("must be an integer index");
            }
            t[static_cast<int>(k)] = static_cast<int>(v.get<long long>());
        }
        out.push_back(t);
    }
    return out;
}

void read_sphere(const JsonNode& o, JsonSceneBuilder& b) {
    o.allow_only({"type", "centre", "radius", "material", "transform"});
    const Transform t = read_transform(o.find("transform"));
    Sphere s;
    s.centre = o.at("centre").vec3();
    s.radius = o.at("radius").number_at_least(0.0, false);
    require_uniform(t, o, "sphere");
    s.centre = t.point(s.centre);
    s.radius *= t.length_factor();
    s.material = b.material_for(o);
    s.where = o.where();
    b.scene.spheres.push_back(s);
}

void read_plane(const JsonNode& o, JsonSceneBuilder& b) {
    o.allow_only({"type", "point", "normal", "u_axis", "material", "transform"});
    const Transform t = read_transform(o.find("transform"));
    Plane p;
    p.point = t.point(o.at("point").vec3());
    p.normal = t.normal(o.at("normal").direction());
    dvec3 hint(0.0);
    if (auto n = o.find("u_axis")) {
        const dvec3 u = n->direction();
        if (glm::length(glm::cross(u, o.at("normal").direction())) < 1e-6)
            n->fail("must not be parallel to the normal");
        hint = t.vector(u);
    }
    assign_plane_axes(p, hint);
    p.material = b.material_for(o);
    b.scene.planes.push_back(p);
}

void read_cone(const JsonNode& o, JsonSceneBuilder& b, bool cylinder) {
    Cone c;
    if (cylinder) {
        o.allow_only({"type", "base", "apex", "radius", "material", "transform"});
        c.base_radius = c.apex_radius = o.at("radius").number_at_least(0.0, false);
    } else {
        o.allow_only({"type", "base", "base_radius", "apex", "apex_radius", "material", "transform"});
        c.base_radius = o.at("base_radius").number_at_least(0.0, true);
        c.apex_radius = o.at("apex_radius").number_at_least(0.0, true);
        if (c.base_radius == 0.0 && c.apex_radius == 0.0) o.fail("base_radius and apex_radius must not both be 0");
    }
    const Transform t = read_transform(o.find("transform"));
    c.base = o.at("base").vec3();
    c.apex = o.at("apex").vec3();
    if (!(glm::length(c.apex - c.base) > 0.0)) o.at("apex").fail("must differ from base");
    require_uniform(t, o, cylinder ? "cylinder" : "cone");
    c.base = t.point(c.base);
    c.apex = t.point(c.apex);
    c.base_radius *= t.length_factor();
    c.apex_radius *= t.length_factor();
    c.material = b.material_for(o);
    b.scene.cones.push_back(c);
}

// A triangle or a polygon: a mesh of its own.
void read_polygon(const JsonNode& o, JsonSceneBuilder& b, bool triangle) {
    o.allow_only({"type", "vertices", "normals", "uvs", "material", "transform"});
    const Transform t = read_transform(o.find("transform"));
    const JsonNode vertices = o.at("vertices");
    const std::size_t n = triangle ? vertices.array_size(3, 3) : vertices.array_size(3, limits::kMaxPolygonVertices);
    Mesh mesh;
    mesh.positions = read_vec3_array(vertices, n);
    if (auto nn = o.find("normals")) mesh.normals = read_normal_array(*nn, n);
    if (auto nu = o.find("uvs")) mesh.uvs = read_uv_array(*nu, n);
    transform_mesh(mesh, t);
    const Triangulation tri = triangulate_polygon(mesh.positions, limits::kPlanarity);
    if (!tri.error.empty()) vertices.fail(std::string(triangle ? "the triangle " : "the polygon ") + tri.error);
    mesh.triangles = tri.triangles;
    if (t.mirrors()) {
        for (auto& tr : mesh.triangles) std::swap(tr.y, tr.z);
    }
    if (!mesh.normals.empty()) mesh.triangle_normals = mesh.triangles;
    if (!mesh.uvs.empty()) mesh.triangle_uvs = mesh.triangles;
    mesh.material = b.material_for(o);
    mesh.where = o.where();
    b.scene.meshes.push_back(std::move(mesh));
}

// An inline mesh's triangles, its transform baked in (identity for a prototype).
std::vector<Mesh> read_inline_mesh(const JsonNode& o, JsonSceneBuilder& b, const Transform& t, bool definition) {
    if (definition)
        o.allow_only({"type", "positions", "triangles", "normals", "uvs", "material", "transform"});
    else
        o.allow_only({"type", "name", "positions", "triangles", "normals", "uvs", "material", "transform"});
    Mesh mesh;
    if (auto n = o.find("name")) mesh.name = n->string();
    mesh.positions = read_vec3_array(o.at("positions"), 3);
    const JsonNode tris = o.at("triangles");
    std::vector<glm::ivec3> triangles = read_index_array(tris, mesh.positions.size());
    if (auto n = o.find("normals")) mesh.normals = read_normal_array(*n, mesh.positions.size());
    if (auto n = o.find("uvs")) mesh.uvs = read_uv_array(*n, mesh.positions.size());
    transform_mesh(mesh, t);
    if (t.mirrors()) {
        for (auto& tr : triangles) std::swap(tr.y, tr.z);
    }
    std::size_t skipped = 0, first = 0;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const glm::ivec3& tr = triangles[i];
        const auto p = [&](int k) { return mesh.positions[static_cast<std::size_t>(tr[k])]; };
        if (degenerate_triangle(p(0), p(1), p(2))) {
            if (skipped++ == 0) first = i;
            continue;
        }
        mesh.triangles.push_back(tr);
    }
    if (skipped > 0) {
        b.scene.warnings.push_back(tris.where() + ": skipped " + std::to_string(skipped) +
                                   " degenerate triangle(s) (no area), the first at " + tris.element(first).pointer());
    }
    if (mesh.triangles.empty()) tris.fail("every triangle is degenerate (no area)");
    if (!mesh.normals.empty()) mesh.triangle_normals = mesh.triangles;
    if (!mesh.uvs.empty()) mesh.triangle_uvs = mesh.triangles;
    mesh.material = b.material_for(o);
    if (!definition) mesh.where = o.where();
    std::vector<Mesh> out;
    out.push_back(std::move(mesh));
    return out;
}

double crease_of(const JsonNode& o, const JsonSceneBuilder& b) {
    const auto crease = o.find("crease_angle");
    return crease ? crease->number_in(0.0, 180.0) : b.crease_deg;
}

// An OBJ object's meshes, its transform baked in (identity for a prototype). Without a
// "material" the file's own materials and textures join the scene (once per call).
std::vector<Mesh> read_obj_mesh(const JsonNode& o, JsonSceneBuilder& b, const Transform& t, bool definition) {
    // (the same keys either way)
    o.allow_only({"type", "obj", "material", "transform", "crease_angle"});
    const JsonNode file = o.at("obj");
    const std::string path = resolve_path(b.base_dir, file.string());
    const double crease_deg = crease_of(o, b);
    // A copy of the cached import: copying is a fraction of parsing, and each object bakes its
    // own transform into its meshes.
    ObjImport imp;
    bool first_use = false;
    try {
        const ObjImport& cached = b.obj_files.get(ObjCache::file(path, crease_deg), &first_use);
        imp.meshes = cached.meshes;
        imp.materials = cached.materials;
        imp.textures = cached.textures;
    } catch (const UserError& e) {
        file.fail(e.what());
    }
    if (first_use)  // a file's warnings once, however many objects place it
        for (const std::string& w : b.obj_files.get(ObjCache::file(path, crease_deg)).warnings)
            b.scene.warnings.push_back(w);
    const bool override_material = o.has("material");
    const int material = override_material ? b.material_for(o) : -1;
    const int material_base = static_cast<int>(b.scene.materials.size());
    if (!override_material) {
        const int texture_base = static_cast<int>(b.scene.textures.size());
        for (Texture& tex : imp.textures) b.scene.textures.push_back(std::move(tex));
        for (Material& m : imp.materials) {
            if (m.texture >= 0) m.texture += texture_base;
            b.scene.materials.push_back(std::move(m));
        }
    }
    for (Mesh& mesh : imp.meshes) {
        transform_mesh(mesh, t);
        mesh.material = override_material ? material : mesh.material + material_base;
        if (!definition) mesh.where = o.where();
    }
    return std::move(imp.meshes);
}

std::vector<Mesh> read_mesh_body(const JsonNode& o, JsonSceneBuilder& b, const Transform& t, bool definition) {
    return o.has("obj") ? read_obj_mesh(o, b, t, definition) : read_inline_mesh(o, b, t, definition);
}

// The key that makes repeated "obj" objects one prototype: the file (canonical), its load
// settings and the material it is drawn with. Empty when the object cannot be keyed (the
// ordered pass reports why).
std::string obj_instance_key(const JsonNode& o, const JsonSceneBuilder& b) {
    try {
        if (!o.raw().is_object() || !o.has("obj") || o.has("type") == false) return {};
        if (!o.at("type").raw().is_string() || o.at("type").string() != "mesh") return {};
        const ObjCache::File f = ObjCache::file(resolve_path(b.base_dir, o.at("obj").string()), crease_of(o, b));
        std::string key = "obj\x1f" + f.key.path + "\x1f" + std::to_string(f.key.crease_deg) + "\x1f";
        if (auto m = o.find("material")) key += m->raw().is_string() ? "=" + m->string() : "?";
        return key;
    } catch (const UserError&) {
        return {};
    }
}

// The prototype under `key`, made by `make` on first use.
template <typename Make>
int prototype_for(JsonSceneBuilder& b, const std::string& key, const std::string& name, Make make) {
    const auto it = b.prototypes.find(key);
    if (it != b.prototypes.end()) return it->second;
    Prototype p;
    p.name = name;
    p.meshes = make();
    const int index = static_cast<int>(b.scene.prototypes.size());
    b.scene.prototypes.push_back(std::move(p));
    b.prototypes.emplace(key, index);
    return index;
}

void add_instance(const JsonNode& o, JsonSceneBuilder& b, int prototype, const Transform& t) {
    Instance inst;
    inst.prototype = prototype;
    inst.to_world = t.matrix();
    inst.where = o.where();
    b.scene.instances.push_back(inst);
}

// {"type": "instance", "mesh": "name", "transform": {...}, "material": "m"}: the mesh defined once
// in the top-level "meshes", drawn with this transform (and material, when given).
void read_instance(const JsonNode& o, JsonSceneBuilder& b) {
    o.allow_only({"type", "mesh", "material", "transform"});
    const JsonNode ref = o.at("mesh");
    const std::string name = ref.string();
    const auto def = b.mesh_definitions.find(name);
    if (def == b.mesh_definitions.end()) {
        std::string known;
        for (const auto& [n, node] : b.mesh_definitions) known += (known.empty() ? "" : ", ") + ("\"" + n + "\"");
        ref.fail("no mesh named \"" + name + "\" in the top-level \"meshes\"" +
                 (known.empty() ? std::string(" (there is none)") : " (defined: " + known + ")"));
    }
    b.used_definitions.insert(name);
    const Transform t = read_transform(o.find("transform"));
    std::string key = "def\x1f" + name + "\x1f";
    int material = -1;
    if (o.has("material")) {
        material = b.material_for(o);
        key += std::to_string(material);
    }
    const JsonNode body = def->second;
    const int p = prototype_for(b, key, name, [&] {
        // The definition's own transform is baked into the stored mesh; the instance's goes on top.
        std::vector<Mesh> meshes = read_mesh_body(body, b, read_transform(body.find("transform")), true);
        if (material >= 0)
            for (Mesh& m : meshes) m.material = material;
        return meshes;
    });
    add_instance(o, b, p, t);
}

// A "mesh" object: an OBJ file placed more than once (with the same load settings and
// material) becomes an instance of one prototype; anything else is baked into world space.
void read_mesh_object(const JsonNode& o, JsonSceneBuilder& b) {
    const Transform t = read_transform(o.find("transform"));
    const std::string key = b.instancing ? obj_instance_key(o, b) : std::string();
    const auto uses = key.empty() ? b.obj_uses.end() : b.obj_uses.find(key);
    if (uses == b.obj_uses.end() || uses->second < 2) {
        for (Mesh& m : read_mesh_body(o, b, t, false)) b.scene.meshes.push_back(std::move(m));
        return;
    }
    const int p = prototype_for(b, key, o.at("obj").string(), [&] { return read_mesh_body(o, b, Transform(), false); });
    add_instance(o, b, p, t);
}

// The OBJ files the objects and mesh definitions name, imported on parallel threads before the
// objects are read in order, and how often each OBJ object's key recurs. Lenient: an object this
// pass cannot read is left to the ordered pass, which reports it.
void prefetch_obj_files(const JsonNode& objects, std::size_t count, JsonSceneBuilder& b) {
    std::vector<ObjCache::File> files;
    const auto add = [&](const JsonNode& o) {
        try {
            if (!o.raw().is_object() || !o.has("obj")) return;
            files.push_back(ObjCache::file(resolve_path(b.base_dir, o.at("obj").string()), crease_of(o, b)));
        } catch (const UserError&) {
        }
    };
    for (const auto& [name, def] : b.mesh_definitions) add(def);
    for (std::size_t i = 0; i < count; ++i) {
        try {
            const JsonNode o = objects.element(i);
            add(o);
            const std::string key = obj_instance_key(o, b);
            if (!key.empty()) ++b.obj_uses[key];
        } catch (const UserError&) {
        }
    }
    b.obj_files.prefetch(files);
}

}  // namespace

void read_json_mesh_definitions(const JsonNode& meshes, JsonSceneBuilder& b) {
    meshes.expect_object();
    for (const auto& [name, value] : meshes.raw().items()) {
        const JsonNode def = meshes.at(name);
        def.expect_object();
        if (name.empty()) def.fail("a mesh needs a non-empty name");
        if (auto type = def.find("type")) type->choice({"mesh"});
        if (!def.has("obj") && !def.has("positions"))
            def.fail("a mesh is an \"obj\" file or inline \"positions\" and \"triangles\"");
        b.mesh_definitions.emplace(name, def);
    }
}

void read_json_objects(const JsonNode& objects, JsonSceneBuilder& b) {
    const std::size_t count = objects.array_size(0, static_cast<std::size_t>(-1));
    WorkProgress::global().begin("reading the OBJ files", 0);  // no count: the pass below has one
    prefetch_obj_files(objects, count, b);
    WorkProgress::global().begin("reading the scene's objects", count);
    for (std::size_t i = 0; i < count; ++i) {
        const JsonNode o = objects.element(i);
        o.expect_object();
        const std::string type =
            o.at("type").choice({"sphere", "plane", "triangle", "polygon", "cone", "cylinder", "mesh", "instance"});
        if (type == "sphere")
            read_sphere(o, b);
        else if (type == "plane")
            read_plane(o, b);
        else if (type == "triangle")
            read_polygon(o, b, true);
        else if (type == "polygon")
            read_polygon(o, b, false);
        else if (type == "cone")
            read_cone(o, b, false);
        else if (type == "cylinder")
            read_cone(o, b, true);
        else if (type == "instance")
            read_instance(o, b);
        else
            read_mesh_object(o, b);
        WorkProgress::global().advance(1);
    }
    WorkProgress::global().end();
    for (const auto& [name, def] : b.mesh_definitions) {
        if (b.used_definitions.count(name)) continue;
        // Read and dropped, so that a mistake in it is reported like one in a drawn mesh.
        (void)read_mesh_body(def, b, read_transform(def.find("transform")), true);
        b.scene.warnings.push_back(def.where() + ": mesh \"" + name + "\" is defined but no instance draws it");
    }
}

}  // namespace luz
