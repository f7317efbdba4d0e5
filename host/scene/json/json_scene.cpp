// The native JSON format (docs/scene-format.md): top level, camera, textures, materials, lights.
#include "scene/json/json_scene.h"
#include "scene/instances.h"

#include "scene/geometry.h"
#include "scene/image_texture.h"
#include "scene/limits.h"
#include "scene/load.h"
#include "scene/text_file.h"
#include "util/error.h"

namespace luz {

namespace {

void read_camera(const JsonNode& node, Camera& cam) {
    node.allow_only({"eye", "look_at", "up", "fov", "width", "height", "sampling"});
    if (auto n = node.find("eye")) cam.eye = n->vec3();
    if (auto n = node.find("look_at")) cam.look_at = n->vec3();
    if (auto n = node.find("up")) cam.up = n->direction();
    if (auto n = node.find("fov")) cam.fov_y_deg = n->number_open(0.0, 180.0);
    if (auto n = node.find("width")) cam.width = n->integer_in(1, limits::kMaxImageSide);
    if (auto n = node.find("height")) cam.height = n->integer_in(1, limits::kMaxImageSide);
    if (auto n = node.find("sampling")) {
        if (n->is_object()) {
            n->allow_only({"stratified"});
            cam.sampling = PixelSampling::Stratified;
            cam.samples_per_axis = n->at("stratified").integer_in(1, limits::kMaxStratified);
        } else {
            const std::string s = n->choice({"centre", "spd-corners"});
            cam.sampling = s == "centre" ? PixelSampling::Centre : PixelSampling::SpdCorners;
            cam.samples_per_axis = 1;
        }
    }
    dvec3 d = cam.look_at - cam.eye;
    if (!normalize_safely(d)) node.fail("eye and look_at must differ (and be finite)");
    const double sine = glm::length(glm::cross(d, cam.up));
    if (!(sine >= limits::kMinUpSine)) node.fail("up must not be parallel to the view direction (look_at - eye)");
}

void read_textures(const JsonNode& node, JsonSceneBuilder& b) {
    node.expect_object();
    for (auto it = node.raw().begin(); it != node.raw().end(); ++it) {
        const JsonNode t = node.at(it.key());
        t.expect_object();
        const std::string type = t.at("type").choice({"image", "checker"});
        Texture tex;
        if (type == "image") {
            t.allow_only({"type", "file"});
            const JsonNode file = t.at("file");
            const std::string path = resolve_path(b.base_dir, file.string());
            tex = load_image_texture(path, file.where());
        } else {
            t.allow_only({"type", "colour_a", "colour_b", "scale"});
            tex.kind = TextureKind::Checker;
            if (auto n = t.find("colour_a")) tex.colour_a = n->colour();
            if (auto n = t.find("colour_b")) tex.colour_b = n->colour();
            if (auto n = t.find("scale")) tex.scale = n->number_at_least(0.0, false);
        }
        b.textures[it.key()] = static_cast<int>(b.scene.textures.size());
        b.scene.textures.push_back(std::move(tex));
    }
}

Material read_material(const JsonNode& m, const std::string& name, const JsonSceneBuilder& b) {
    m.allow_only({"ka", "kd", "ks", "ns", "specular", "kr", "transparency", "kt", "ot", "ior", "ior_outside", "combine",
                  "shading", "texture"});
    Material mat;
    mat.name = name;
    if (auto n = m.find("ka")) mat.ka = n->colour();
    if (auto n = m.find("kd")) mat.kd = n->colour();
    if (auto n = m.find("ks")) mat.ks = n->colour();
    if (auto n = m.find("ns")) mat.ns = n->number_at_least(0.0, true);
    if (auto n = m.find("specular"))
        mat.specular = n->choice({"phong", "blinn"}) == "phong" ? SpecularModel::Phong : SpecularModel::Blinn;
    if (auto n = m.find("kr")) mat.kr = n->colour();
    if (auto n = m.find("transparency")) {
        const std::string t = n->choice({"none", "interpolated", "filtered", "refractive", "mask"});
        mat.transparency = t == "none"           ? Transparency::None
                           : t == "interpolated" ? Transparency::Interpolated
                           : t == "filtered"     ? Transparency::Filtered
                           : t == "refractive"   ? Transparency::Refractive
                                                 : Transparency::Mask;
    }
    if (auto n = m.find("kt")) {
        if (mat.transparency == Transparency::None) n->fail("kt needs a \"transparency\" mode other than \"none\"");
        mat.kt = n->number_in(0.0, 1.0);
    } else if (mat.transparency != Transparency::None) {
        m.fail("transparency \"" + m.at("transparency").string() + "\" needs kt (in [0, 1])");
    }
    if (auto n = m.find("ot")) {
        if (mat.transparency != Transparency::Filtered) n->fail("ot applies only to transparency \"filtered\"");
        mat.ot = n->colour();
    }
    if (auto n = m.find("ior")) {
        if (mat.transparency != Transparency::Refractive) n->fail("ior applies only to transparency \"refractive\"");
        mat.ior = n->number_at_least(0.0, false);
    }
    if (auto n = m.find("ior_outside")) {
        if (mat.transparency != Transparency::Refractive)
            n->fail("ior_outside applies only to transparency \"refractive\"");
        mat.ior_outside = n->number_at_least(0.0, false);
    }
    if (auto n = m.find("combine"))
        mat.combine = n->choice({"seed", "spd"}) == "seed" ? CombineRule::Seed : CombineRule::Spd;
    if (auto n = m.find("shading")) {
        const std::string s = n->choice({"flat", "gouraud", "phong"});
        mat.shading = s == "flat" ? MeshShading::Flat : s == "gouraud" ? MeshShading::Gouraud : MeshShading::Phong;
    }
    if (auto n = m.find("texture")) {
        const std::string t = n->string();
        const auto it = b.textures.find(t);
        if (it == b.textures.end()) n->fail("no texture named " + t + " in \"textures\"");
        mat.texture = it->second;
    }
    return mat;
}

void read_materials(const JsonNode& node, JsonSceneBuilder& b) {
    node.expect_object();
    for (auto it = node.raw().begin(); it != node.raw().end(); ++it) {
        b.materials[it.key()] = static_cast<int>(b.scene.materials.size());
        b.scene.materials.push_back(read_material(node.at(it.key()), it.key(), b));
    }
}

Attenuation read_attenuation(const JsonNode& n) {
    n.array_size(3, 3);
    Attenuation a{n.element(0).number_at_least(0.0, true), n.element(1).number_at_least(0.0, true),
                  n.element(2).number_at_least(0.0, true)};
    if (a.a0 == 0.0 && a.a1 == 0.0 && a.a2 == 0.0) n.fail("a0, a1 and a2 must not all be 0 (f(d) would be infinite)");
    return a;
}

Light read_light(const JsonNode& l) {
    l.expect_object();
    const std::string type = l.at("type").choice({"point", "directional", "rectangle", "sphere"});
    Light light;
    if (type == "point") {
        l.allow_only({"type", "position", "intensity", "attenuation"});
        light.kind = LightKind::Point;
        light.position = l.at("position").vec3();
    } else if (type == "directional") {
        l.allow_only({"type", "direction", "intensity"});
        light.kind = LightKind::Directional;
        light.direction = l.at("direction").direction();
    } else if (type == "rectangle") {
        l.allow_only({"type", "corner", "edge_u", "edge_v", "intensity", "attenuation", "samples"});
        light.kind = LightKind::Rectangle;
        light.position = l.at("corner").vec3();
        light.edge_u = l.at("edge_u").vec3();
        light.edge_v = l.at("edge_v").vec3();
        if (!(glm::length(glm::cross(light.edge_u, light.edge_v)) > 0.0)) {
            l.fail("edge_u and edge_v must be non-zero and not parallel");
        }
    } else {
        l.allow_only({"type", "centre", "radius", "intensity", "attenuation", "samples"});
        light.kind = LightKind::Sphere;
        light.position = l.at("centre").vec3();
        light.radius = l.at("radius").number_at_least(0.0, false);
    }
    if (auto n = l.find("intensity")) light.intensity = n->colour();
    if (auto n = l.find("attenuation")) light.attenuation = read_attenuation(*n);
    if (light.kind == LightKind::Rectangle || light.kind == LightKind::Sphere) {
        light.samples = 16;
        if (auto n = l.find("samples")) light.samples = n->integer_in(1, limits::kMaxAreaSamples);
    }
    return light;
}

}  // namespace

int JsonSceneBuilder::material_for(const JsonNode& object) {
    if (auto n = object.find("material")) {
        const std::string name = n->string();
        const auto it = materials.find(name);
        if (it == materials.end()) n->fail("no material named " + name + " in \"materials\"");
        return it->second;
    }
    if (default_material < 0) {
        default_material = static_cast<int>(scene.materials.size());
        Material m;
        m.name = "default";
        scene.materials.push_back(m);
    }
    return default_material;
}

Scene parse_json_scene(std::string_view text, const std::string& source, const std::string& base_dir,
                       const LoadOptions& options) {
    const Json doc = parse_json_text(without_utf8_bom(text), source);
    const JsonNode root(doc, source);
    if (!root.is_object()) root.fail("a scene must be a JSON object {...}");
    root.allow_only({"camera", "background", "ambient", "max_depth", "cutoff", "opaque_shadows", "textures",
                     "materials", "lights", "meshes", "objects", "instancing"});
    Scene scene;
    scene.source = source;
    JsonSceneBuilder b{scene, base_dir, {}, {}, -1, options.crease_deg, {}, true, {}, {}, {}, {}};
    if (auto n = root.find("camera")) read_camera(*n, scene.camera);
    if (auto n = root.find("background")) scene.background = n->colour();
    if (auto n = root.find("ambient")) scene.ambient = n->colour();
    if (auto n = root.find("max_depth")) scene.max_depth = n->integer_in(1, limits::kMaxDepth);
    if (auto n = root.find("cutoff")) scene.cutoff = n->number_in(0.0, 1.0);
    if (auto n = root.find("opaque_shadows")) scene.opaque_shadows = n->boolean();
    if (auto n = root.find("textures")) read_textures(*n, b);
    if (auto n = root.find("materials")) read_materials(*n, b);
    if (auto n = root.find("lights")) {
        const std::size_t count = n->array_size(0, static_cast<std::size_t>(-1));
        for (std::size_t i = 0; i < count; ++i) scene.lights.push_back(read_light(n->element(i)));
    }
    if (auto n = root.find("instancing")) b.instancing = n->boolean();
    if (auto n = root.find("meshes")) read_json_mesh_definitions(*n, b);
    if (auto n = root.find("objects")) read_json_objects(*n, b);
    if (!b.instancing) flatten_instances(scene);
    validate_scene(scene);
    return scene;
}

}  // namespace luz
