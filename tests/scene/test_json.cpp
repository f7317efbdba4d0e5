// The native JSON format: every field of scene.h is settable, defaults are scene.h's, and
// every mistake names the file and the JSON pointer of the field.
#include "scene/load.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace luz {
namespace {

Scene json(const std::string& text) { return parse_json_scene(text, "t.json", LUZ_SOURCE_DIR "/tests/scene"); }

// A minimal valid scene around some objects.
Scene objects(const std::string& list, const std::string& extra = "") {
    return json(R"({"lights": [{"type": "point", "position": [0, 5, 0]}], )" + extra + R"( "objects": )" + list + "}");
}

// The defaults as docs/scene-format.md states them, written out here: a change to scene.h's
// initialisers that the documentation does not follow fails this test.
TEST(Json, EmptyObjectGivesTheDocumentedDefaults) {
    const Scene s = json("{}");
    EXPECT_EQ(s.camera.eye, dvec3(0, 0, 5));
    EXPECT_EQ(s.camera.look_at, dvec3(0, 0, 0));
    EXPECT_EQ(s.camera.up, dvec3(0, 1, 0));
    EXPECT_EQ(s.camera.fov_y_deg, 45.0);
    EXPECT_EQ(s.camera.width, 512);
    EXPECT_EQ(s.camera.height, 512);
    EXPECT_EQ(s.camera.sampling, PixelSampling::Centre);
    EXPECT_EQ(s.max_depth, 5);
    EXPECT_EQ(s.cutoff, 0.0);
    EXPECT_FALSE(s.opaque_shadows);
    EXPECT_EQ(s.background, Color(0.0));
    EXPECT_EQ(s.ambient, Color(0.0));
    EXPECT_EQ(s.source, "t.json");
    // An empty scene renders (background only) but says so.
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_THAT(s.warnings[0], ::testing::HasSubstr("no objects"));
}

// Every key left out of a material, a light and a checker texture, against the documented value.
TEST(Json, OmittedKeysGetTheDocumentedDefaults) {
    const Scene s = json(R"({
      "textures": {"t": {"type": "checker"}},
      "materials": {"m": {}, "g": {"transparency": "refractive", "kt": 1}, "f": {"transparency": "filtered", "kt": 0.5}},
      "lights": [{"type": "point", "position": [0, 5, 0]},
                 {"type": "rectangle", "corner": [0, 4, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1]}],
      "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}]})");
    ASSERT_EQ(s.materials.size(), 3u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.ka, Color(0.1));
    EXPECT_EQ(m.kd, Color(0.7));
    EXPECT_EQ(m.ks, Color(0.0));
    EXPECT_EQ(m.ns, 32.0);
    EXPECT_EQ(m.specular, SpecularModel::Phong);
    EXPECT_EQ(m.kr, Color(0.0));
    EXPECT_EQ(m.transparency, Transparency::None);
    EXPECT_EQ(m.kt, 0.0);
    EXPECT_EQ(m.combine, CombineRule::Seed);
    EXPECT_EQ(m.shading, MeshShading::Phong);
    EXPECT_EQ(m.texture, -1);
    EXPECT_EQ(s.materials[1].ior, 1.5);
    EXPECT_EQ(s.materials[1].ior_outside, 1.0);
    EXPECT_EQ(s.materials[2].ot, Color(1.0));
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].intensity, Color(1.0));
    EXPECT_EQ(s.lights[0].attenuation.a0, 1.0);
    EXPECT_EQ(s.lights[0].attenuation.a1, 0.0);
    EXPECT_EQ(s.lights[0].attenuation.a2, 0.0);
    EXPECT_EQ(s.lights[1].intensity, Color(1.0));
    EXPECT_EQ(s.lights[1].samples, 16);
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].colour_a, Color(1.0));
    EXPECT_EQ(s.textures[0].colour_b, Color(0.0));
    EXPECT_EQ(s.textures[0].scale, 1.0);
}

TEST(Json, CameraAndTopLevelFields) {
    const Scene s = json(R"({
      // comments are allowed
      "camera": {"eye": [1, 2, 3], "look_at": [0, 1, 0], "up": [0, 2, 0], "fov": 60, "width": 320, "height": 200,
                 "sampling": {"stratified": 3}},
      "background": [0.1, 0.2, 0.3], "ambient": 0.25, "max_depth": 9, "cutoff": 0.01, "opaque_shadows": true
    })");
    EXPECT_EQ(s.camera.eye, dvec3(1, 2, 3));
    EXPECT_EQ(s.camera.look_at, dvec3(0, 1, 0));
    EXPECT_EQ(s.camera.up, dvec3(0, 1, 0));
    EXPECT_EQ(s.camera.fov_y_deg, 60.0);
    EXPECT_EQ(s.camera.width, 320);
    EXPECT_EQ(s.camera.height, 200);
    EXPECT_EQ(s.camera.sampling, PixelSampling::Stratified);
    EXPECT_EQ(s.camera.samples_per_axis, 3);
    EXPECT_EQ(s.background, Color(0.1, 0.2, 0.3));
    EXPECT_EQ(s.ambient, Color(0.25));
    EXPECT_EQ(s.max_depth, 9);
    EXPECT_EQ(s.cutoff, 0.01);
    EXPECT_TRUE(s.opaque_shadows);
    EXPECT_EQ(json(R"({"camera": {"sampling": "spd-corners"}})").camera.sampling, PixelSampling::SpdCorners);
    EXPECT_EQ(json(R"({"camera": {"sampling": "centre"}})").camera.sampling, PixelSampling::Centre);
}

TEST(Json, EveryMaterialField) {
    const Scene s = objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}])", R"(
      "textures": {"t": {"type": "checker", "colour_a": [1, 0, 0], "colour_b": 0.5, "scale": 4}},
      "materials": {"m": {"ka": 0.1, "kd": [0.2, 0.3, 0.4], "ks": 0.5, "ns": 7, "specular": "blinn", "kr": [0.1, 0.2, 0.3],
                          "transparency": "filtered", "kt": 0.4, "ot": [1, 0.5, 0], "combine": "spd",
                          "shading": "gouraud", "texture": "t"},
                    "g": {"transparency": "refractive", "kt": 1, "ior": 1.33, "ior_outside": 1.1}},)");
    ASSERT_EQ(s.materials.size(), 2u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.name, "m");
    EXPECT_EQ(m.ka, Color(0.1));
    EXPECT_EQ(m.kd, Color(0.2, 0.3, 0.4));
    EXPECT_EQ(m.ks, Color(0.5));
    EXPECT_EQ(m.ns, 7.0);
    EXPECT_EQ(m.specular, SpecularModel::Blinn);
    EXPECT_EQ(m.kr, Color(0.1, 0.2, 0.3));
    EXPECT_EQ(m.transparency, Transparency::Filtered);
    EXPECT_EQ(m.kt, 0.4);
    EXPECT_EQ(m.ot, Color(1, 0.5, 0));
    EXPECT_EQ(m.combine, CombineRule::Spd);
    EXPECT_EQ(m.shading, MeshShading::Gouraud);
    ASSERT_EQ(m.texture, 0);
    const Texture& t = s.textures[0];
    EXPECT_EQ(t.kind, TextureKind::Checker);
    EXPECT_EQ(t.colour_a, Color(1, 0, 0));
    EXPECT_EQ(t.colour_b, Color(0.5));
    EXPECT_EQ(t.scale, 4.0);
    const Material& g = s.materials[1];
    EXPECT_EQ(g.transparency, Transparency::Refractive);
    EXPECT_EQ(g.kt, 1.0);
    EXPECT_EQ(g.ior, 1.33);
    EXPECT_EQ(g.ior_outside, 1.1);
    // Keys the material leaves out keep the documented defaults.
    EXPECT_EQ(g.kd, Color(0.7));
    EXPECT_EQ(g.ns, 32.0);
}

TEST(Json, MaterialsAreNumberedInFileOrder) {
    const Scene s = objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "a"},
                                {"type": "sphere", "centre": [3, 0, 0], "radius": 1, "material": "z"}])",
                            R"("materials": {"z": {}, "a": {}},)");
    EXPECT_EQ(s.materials[0].name, "z");
    EXPECT_EQ(s.spheres[0].material, 1);
    EXPECT_EQ(s.spheres[1].material, 0);
}

TEST(Json, ObjectsWithoutMaterialShareTheDefault) {
    const Scene s = objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1},
                                {"type": "sphere", "centre": [3, 0, 0], "radius": 1}])");
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_EQ(s.spheres[1].material, 0);
}

TEST(Json, EveryLightKind) {
    const Scene s = json(R"({"lights": [
      {"type": "point", "position": [1, 2, 3], "intensity": [1, 0.5, 0], "attenuation": [1, 0.1, 0.01]},
      {"type": "directional", "direction": [0, -2, 0], "intensity": 0.3},
      {"type": "rectangle", "corner": [0, 4, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 2], "samples": 9},
      {"type": "sphere", "centre": [0, 5, 0], "radius": 0.5, "intensity": 2}]})");
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].kind, LightKind::Point);
    EXPECT_EQ(s.lights[0].position, dvec3(1, 2, 3));
    EXPECT_EQ(s.lights[0].intensity, Color(1, 0.5, 0));
    EXPECT_EQ(s.lights[0].attenuation.a1, 0.1);
    EXPECT_EQ(s.lights[0].attenuation.a2, 0.01);
    EXPECT_EQ(s.lights[0].samples, 1);
    EXPECT_EQ(s.lights[1].kind, LightKind::Directional);
    EXPECT_EQ(s.lights[1].direction, dvec3(0, -1, 0));  // normalised
    EXPECT_EQ(s.lights[2].kind, LightKind::Rectangle);
    EXPECT_EQ(s.lights[2].position, dvec3(0, 4, 0));
    EXPECT_EQ(s.lights[2].edge_v, dvec3(0, 0, 2));
    EXPECT_EQ(s.lights[2].samples, 9);
    EXPECT_EQ(s.lights[3].kind, LightKind::Sphere);
    EXPECT_EQ(s.lights[3].radius, 0.5);
    EXPECT_EQ(s.lights[3].samples, 16);  // the documented default for area lights
    EXPECT_TRUE(s.lights[3].attenuation.is_none());
}

TEST(Json, SpherePlaneConeCylinder) {
    const Scene s = objects(R"([
      {"type": "sphere", "centre": [1, 2, 3], "radius": 0.5},
      {"type": "plane", "point": [0, -1, 0], "normal": [0, 3, 0]},
      {"type": "plane", "point": [0, 0, -5], "normal": [0, 0, 1], "u_axis": [1, 1, 0]},
      {"type": "cone", "base": [0, 0, 0], "base_radius": 1, "apex": [0, 2, 0], "apex_radius": 0},
      {"type": "cylinder", "base": [2, 0, 0], "apex": [2, 1, 0], "radius": 0.25}])");
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_EQ(s.spheres[0].radius, 0.5);
    ASSERT_EQ(s.planes.size(), 2u);
    EXPECT_EQ(s.planes[0].normal, dvec3(0, 1, 0));
    EXPECT_EQ(s.planes[0].u_axis, dvec3(1, 0, 0));
    EXPECT_NEAR(s.planes[1].u_axis.x, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(glm::length(s.planes[1].v_axis - glm::cross(s.planes[1].normal, s.planes[1].u_axis)), 0.0, 1e-15);
    ASSERT_EQ(s.cones.size(), 2u);
    EXPECT_EQ(s.cones[0].apex_radius, 0.0);
    EXPECT_EQ(s.cones[1].base_radius, 0.25);
    EXPECT_EQ(s.cones[1].apex_radius, 0.25);
}

TEST(Json, TrianglePolygonAndInlineMesh) {
    const Scene s = objects(R"([
      {"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "normals": [[0, 0, 1], [0, 0, 2], [0, 0, 1]],
       "uvs": [[0, 0], [1, 0], [0, 1]]},
      {"type": "polygon", "vertices": [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0]]},
      {"type": "mesh", "name": "quad", "positions": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
       "triangles": [[0, 1, 2], [0, 2, 3]], "uvs": [[0, 0], [1, 0], [1, 1], [0, 1]]}])");
    ASSERT_EQ(s.meshes.size(), 3u);
    const Mesh& t = s.meshes[0];
    EXPECT_EQ(t.triangles.size(), 1u);
    EXPECT_EQ(t.normals[1], dvec3(0, 0, 1));
    EXPECT_EQ(t.triangle_normals.size(), 1u);
    EXPECT_EQ(t.triangle_uvs.size(), 1u);
    EXPECT_EQ(s.meshes[1].triangles.size(), 4u);  // the concave L, ear-clipped
    EXPECT_TRUE(s.meshes[1].triangle_normals.empty());
    EXPECT_EQ(s.meshes[2].name, "quad");
    EXPECT_EQ(s.meshes[2].triangles.size(), 2u);
    EXPECT_EQ(s.meshes[2].uvs[2], dvec2(1, 1));
    EXPECT_TRUE(s.meshes[2].triangle_normals.empty());
}

TEST(Json, TransformsAreBakedIntoTheGeometry) {
    const Scene s = objects(R"([
      {"type": "sphere", "centre": [1, 0, 0], "radius": 1, "transform": {"scale": 2, "rotate": [0, 0, 90], "translate": [0, 0, 5]}},
      {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "transform": {"rotate": [90, 0, 0]}},
      {"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1]],
       "transform": {"scale": [1, 1, -1]}},
      {"type": "cylinder", "base": [0, 0, 0], "apex": [0, 1, 0], "radius": 1, "transform": {"scale": -3}}])");
    EXPECT_NEAR(glm::length(s.spheres[0].centre - dvec3(0, 2, 5)), 0.0, 1e-12);
    EXPECT_EQ(s.spheres[0].radius, 2.0);
    EXPECT_NEAR(glm::length(s.planes[0].normal - dvec3(0, 0, 1)), 0.0, 1e-12);
    // A mirroring transform swaps the winding, so the geometric normal keeps agreeing with the
    // (transformed) vertex normals.
    const Mesh& m = s.meshes[0];
    const auto& tri = m.triangles[0];
    const dvec3 g = glm::cross(m.positions[tri.y] - m.positions[tri.x], m.positions[tri.z] - m.positions[tri.x]);
    EXPECT_GT(glm::dot(g, m.normals[0]), 0.0);
    EXPECT_NEAR(glm::length(m.normals[0] - dvec3(0, 0, -1)), 0.0, 1e-12);
    EXPECT_EQ(s.cones[0].base_radius, 3.0);
    EXPECT_NEAR(glm::length(s.cones[0].apex - dvec3(0, -3, 0)), 0.0, 1e-12);
}

TEST(Json, MeshFromAnObjFileRelativeToTheScene) {
    // tests/scene/data/two-quads.obj, resolved against the JSON's folder (base_dir).
    const Scene s = objects(R"([{"type": "mesh", "obj": "data/two-quads.obj", "transform": {"translate": [0, 10, 0]}},
                                {"type": "mesh", "obj": "data/two-quads.obj", "material": "mine"}])",
                            R"("materials": {"mine": {"kd": 0.3}},)");
    // The first keeps the OBJ's materials (red and blue), the second has one override.
    ASSERT_EQ(s.meshes.size(), 4u);
    EXPECT_EQ(s.materials[0].name, "mine");
    EXPECT_EQ(s.materials[s.meshes[0].material].name, "red");
    EXPECT_EQ(s.materials[s.meshes[1].material].name, "blue");
    EXPECT_EQ(s.meshes[2].material, 0);
    EXPECT_EQ(s.meshes[3].material, 0);
    auto lowest = [](const Mesh& m) {
        double y = m.positions[0].y;
        for (const dvec3& p : m.positions) y = std::min(y, p.y);
        return y;
    };
    EXPECT_EQ(lowest(s.meshes[0]), 10.0);  // translated
    EXPECT_EQ(lowest(s.meshes[2]), 0.0);   // not
}

// The normals at the fold of tests/scene/data/fold.obj: 2 where the edge is sharp, 1 where smooth.
std::size_t normals_at_the_fold(const Scene& s) {
    std::set<int> at;
    for (const Mesh& m : s.meshes)
        for (std::size_t t = 0; t < m.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                if (m.positions[static_cast<std::size_t>(m.triangles[t][k])] == dvec3(1, 0, 0))
                    at.insert(m.triangle_normals[t][k]);
    return at.size();
}

TEST(Json, AnObjMeshMayHaveItsOwnCreaseAngle) {
    const std::string fold =
        R"({"lights": [{"type": "point", "position": [0, 5, 0]}], "objects": [{"type": "mesh", "obj": "data/fold.obj")";
    const std::string dir = LUZ_SOURCE_DIR "/tests/scene";
    EXPECT_EQ(normals_at_the_fold(parse_json_scene(fold + "}]}", "t.json", dir)), 2u) << "the default: 30 degrees";
    EXPECT_EQ(normals_at_the_fold(parse_json_scene(fold + R"(, "crease_angle": 61}]})", "t.json", dir)), 1u);
    LoadOptions round;
    round.crease_deg = 61.0;
    EXPECT_EQ(normals_at_the_fold(parse_json_scene(fold + "}]}", "t.json", dir, round)), 1u) << "--crease";
    EXPECT_EQ(normals_at_the_fold(parse_json_scene(fold + R"(, "crease_angle": 30}]})", "t.json", dir, round)), 2u)
        << "the object's own angle wins over --crease";
    EXPECT_USER_ERROR(parse_json_scene(fold + R"(, "crease_angle": 181}]})", "t.json", dir),
                      "t.json: /objects/0/crease_angle: ", "must be in [0, 180]");
}

TEST(Json, DegenerateMeshTrianglesAreSkippedWithOneWarning) {
    const Scene s = objects(R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]],
                                 "triangles": [[0, 1, 3], [0, 1, 2], [1, 1, 2], [0, 3, 1]]}])");
    EXPECT_EQ(s.meshes[0].triangles.size(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "t.json: /objects/0/triangles: skipped 3 degenerate triangle(s) (no area), the first at "
              "/objects/0/triangles/0");
}

TEST(Json, ImageTextureIsReadRelativeToTheScene) {
    const Scene s = objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}])",
                            R"("textures": {"tiles": {"type": "image", "file": "../../scenes/textures/tiles.png"}},
                               "materials": {"m": {"texture": "tiles"}},)");
    ASSERT_EQ(s.textures.size(), 1u);
    const Texture& t = s.textures[0];
    EXPECT_EQ(t.kind, TextureKind::Image);
    EXPECT_EQ(t.width, 128);
    EXPECT_EQ(t.height, 64);
    ASSERT_EQ(t.texels.size(), 128u * 64u * 3u);
    // The top-left marker is white (sRGB 255 -> linear 1); the grout (sRGB 40, 35, 30) is
    // decoded to linear, far darker than 40/255.
    EXPECT_FLOAT_EQ(t.texels[(4 * 128 + 4) * 3], 1.0f);
    EXPECT_NEAR(t.texels[(16 * 128 + 40) * 3], 0.0213f, 0.0005f);
}

// ---- bad input ----------------------------------------------------------------------------

TEST(JsonBadInput, SyntaxErrorNamesTheLine) {
    EXPECT_USER_ERROR(json("{\n  \"camera\": {\n    \"fov\": 45,\n  }\n}"), "t.json:4: ", "invalid JSON");
}

TEST(JsonBadInput, TruncatedFile) {
    EXPECT_USER_ERROR(json("{\n  \"objects\": [\n    {\"type\": \"sphere\", \"radius\": "),
                      "t.json:3: ", "invalid JSON");
    EXPECT_USER_ERROR(json(""), "t.json:1: ", "invalid JSON");
}

// nlohmann's lexer stops at a NUL byte: what follows it must not be ignored.
TEST(JsonBadInput, NulByteIsAnError) {
    EXPECT_USER_ERROR(json(std::string("{}\0garbage", 10)), "t.json:1: ", "NUL byte");
    EXPECT_USER_ERROR(json(std::string("{\n\n  \0}", 7)), "t.json:3: ", "NUL byte");
}

TEST(JsonBadInput, UnknownKeysAreErrorsWithASuggestion) {
    EXPECT_USER_ERROR(json(R"({"camera": {"fvo": 45}})"),
                      "t.json: /camera/fvo: ", "unknown key 'fvo' (did you mean \"fov\"?)");
    EXPECT_USER_ERROR(json(R"({"lights": [{"type": "point", "position": [0, 0, 0], "samples": 4}]})"),
                      "t.json: /lights/0/samples: ", "unknown key");
    EXPECT_USER_ERROR(json(R"({"zzz": 1})"), "t.json: /zzz: ", "allowed here");
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "colour": 1}])"),
                      "t.json: /objects/0/colour: ", "unknown key");
}

TEST(JsonBadInput, DuplicateKeysAreErrors) {
    EXPECT_USER_ERROR(json(R"({"objects": [{}, {"type": "sphere", "radius": 1, "radius": 2}]})"),
                      "t.json: /objects/1/radius: ", "duplicate key");
}

TEST(JsonBadInput, MissingKeysAndWrongTypes) {
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0]}])"),
                      "t.json: /objects/0: ", "missing required key \"radius\"");
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0], "radius": 1}])"),
                      "t.json: /objects/0/centre: ", "must have 3 elements, not 2");
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, "a", 0], "radius": 1}])"),
                      "t.json: /objects/0/centre/1: ", "must be a number, not string");
    EXPECT_USER_ERROR(objects(R"([{"type": "blob"}])"), "t.json: /objects/0/type: ", "'blob' is not one of");
    EXPECT_USER_ERROR(json(R"({"camera": {"width": 320.5}})"), "t.json: /camera/width: ", "must be an integer");
    EXPECT_USER_ERROR(json(R"([1, 2])"), "t.json: /: ", "must be a JSON object");
}

TEST(JsonBadInput, NumbersThatOverflow) {
    EXPECT_USER_ERROR(json("{\n\"ambient\":\n 1e400}"), "t.json:3: ", "number overflow");
}

TEST(JsonBadInput, NumbersBeyondFloatsRange) {
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1e300}])"),
                      "t.json: /objects/0/radius: ",
                      "1e+300 is beyond float's range (magnitude at most 3.4e38), in which the kernels compute");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "mesh", "positions": [[0, 0, 0], [1e39, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]}])"),
        "t.json: /objects/0/positions/1/0: ", "1e+39 is beyond float's range");
    // A transform can carry a vertex out of float's range: validation names the mesh.
    EXPECT_USER_ERROR(objects(R"([{"type": "triangle", "vertices": [[0, 0, 0], [1e20, 0, 0], [0, 1e20, 0]],
                                   "transform": {"scale": 1e20}}])"),
                      "t.json: mesh 0: a position ", "is beyond float's range");
    // Directions and normals are normalised first: any finite length will do.
    const Scene s = objects(R"([{"type": "plane", "point": [0, 0, 0], "normal": [0, 1e300, 0]}])");
    EXPECT_EQ(s.planes[0].normal, dvec3(0, 1, 0));
}

TEST(JsonBadInput, AUtf8ByteOrderMarkIsSkipped) {
    EXPECT_EQ(parse_json_scene("\xEF\xBB\xBF{\"ambient\": 0.5}", "t.json", "").ambient, Color(0.5));
}

TEST(JsonBadInput, ZeroOrNegativeRadii) {
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 0}])"),
                      "t.json: /objects/0/radius: ", "must be > 0");
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": -1}])"),
                      "t.json: /objects/0/radius: ", "must be > 0 (got -1)");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "cone", "base": [0, 0, 0], "base_radius": -1, "apex": [0, 1, 0], "apex_radius": 1}])"),
        "t.json: /objects/0/base_radius: ", "must be >= 0");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "cone", "base": [0, 0, 0], "base_radius": 0, "apex": [0, 1, 0], "apex_radius": 0}])"),
        "t.json: /objects/0: ", "must not both be 0");
    EXPECT_USER_ERROR(objects(R"([{"type": "cylinder", "base": [0, 0, 0], "apex": [0, 0, 0], "radius": 1}])"),
                      "t.json: /objects/0/apex: ", "must differ from base");
    EXPECT_USER_ERROR(json(R"({"lights": [{"type": "sphere", "centre": [0, 0, 0], "radius": 0}]})"),
                      "t.json: /lights/0/radius: ", "must be > 0");
}

TEST(JsonBadInput, ZeroLengthOrParallelCameraVectors) {
    EXPECT_USER_ERROR(json(R"({"camera": {"up": [0, 0, 0]}})"), "t.json: /camera/up: ", "non-zero vector");
    EXPECT_USER_ERROR(json(R"({"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 0, 1]}})"),
                      "t.json: /camera: ", "must not be parallel");
    EXPECT_USER_ERROR(json(R"({"camera": {"eye": [1, 1, 1], "look_at": [1, 1, 1]}})"),
                      "t.json: /camera: ", "must differ");
    EXPECT_USER_ERROR(objects(R"([{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0]}])"),
                      "t.json: /objects/0/normal: ", "non-zero vector");
    EXPECT_USER_ERROR(json(R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
                      "t.json: /lights/0/direction: ", "non-zero");
    EXPECT_USER_ERROR(
        json(R"({"lights": [{"type": "rectangle", "corner": [0, 0, 0], "edge_u": [1, 0, 0], "edge_v": [2, 0, 0]}]})"),
        "t.json: /lights/0: ", "not parallel");
}

TEST(JsonBadInput, FieldOfViewOutsideTheOpenInterval) {
    for (const char* fov : {"0", "180", "-5", "360"}) {
        EXPECT_USER_ERROR(json(std::string(R"({"camera": {"fov": )") + fov + "}}"),
                          "t.json: /camera/fov: ", "must be in (0, 180)");
    }
}

TEST(JsonBadInput, CoefficientsOutOfRangeAreErrorsOrWarnings) {
    const std::string sphere = R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}])";
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"kd": -0.1}},)"),
                      "t.json: /materials/m/kd: ", "must be >= 0");
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"ns": -1}},)"),
                      "t.json: /materials/m/ns: ", "must be >= 0");
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"transparency": "interpolated", "kt": 1.5}},)"),
                      "t.json: /materials/m/kt: ", "must be in [0, 1]");
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"kt": 0.5}},)"),
                      "t.json: /materials/m/kt: ", "needs a \"transparency\"");
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"transparency": "mask"}},)"),
                      "t.json: /materials/m: ", "needs kt");
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"ior": 1.5}},)"),
                      "t.json: /materials/m/ior: ", "only to transparency");
    EXPECT_USER_ERROR(objects(sphere, R"("materials": {"m": {"transparency": "refractive", "kt": 1, "ior": 0}},)"),
                      "t.json: /materials/m/ior: ", "must be > 0");
    EXPECT_USER_ERROR(json(R"({"lights": [{"type": "point", "position": [0, 0, 0], "attenuation": [0, 0, 0]}]})"),
                      "t.json: /lights/0/attenuation: ", "must not all be 0");
    EXPECT_USER_ERROR(json(R"({"lights": [{"type": "point", "position": [0, 0, 0], "attenuation": [1, -1, 0]}]})"),
                      "t.json: /lights/0/attenuation/1: ", "must be >= 0");
    EXPECT_USER_ERROR(json(R"({"lights": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "samples": 0}]})"),
                      "t.json: /lights/0/samples: ", "must be in 1..1024");
    EXPECT_USER_ERROR(json(R"({"camera": {"sampling": {"stratified": 17}}})"),
                      "t.json: /camera/sampling/stratified: ", "must be in 1..16");
    EXPECT_USER_ERROR(json(R"({"max_depth": 0})"), "t.json: /max_depth: ", "must be in 1..16");
    EXPECT_USER_ERROR(json(R"({"camera": {"width": 0}})"), "t.json: /camera/width: ", "must be in 1..16384");
    EXPECT_USER_ERROR(json(R"({"camera": {"height": 20000}})"), "t.json: /camera/height: ", "must be in 1..16384");
    EXPECT_USER_ERROR(json(R"({"cutoff": 2})"), "t.json: /cutoff: ", "must be in [0, 1]");
    // Reflecting more than arrives renders: a warning.
    const Scene s = objects(sphere, R"("materials": {"m": {"kd": [1.2, 0, 0]}},)");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_THAT(s.warnings[0], ::testing::HasSubstr("material 'm': kd has a channel above 1"));
}

TEST(JsonBadInput, NonUniformScaleOfASphereOrCone) {
    EXPECT_USER_ERROR(
        objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "transform": {"scale": [1, 2, 1]}}])"),
        "t.json: /objects/0/transform/scale: ", "a sphere cannot be scaled non-uniformly");
    EXPECT_USER_ERROR(
        objects(
            R"([{"type": "cylinder", "base": [0, 0, 0], "apex": [0, 1, 0], "radius": 1, "transform": {"scale": [1, 2, 1]}}])"),
        "t.json: /objects/0/transform/scale: ", "a cylinder cannot");
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "transform": {"scale": 0}}])"),
                      "t.json: /objects/0/transform/scale: ", "may be 0");
}

TEST(JsonBadInput, UnknownNames) {
    EXPECT_USER_ERROR(objects(R"([{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "nope"}])"),
                      "t.json: /objects/0/material: ", "no material named nope");
    EXPECT_USER_ERROR(json(R"({"materials": {"m": {"texture": "nope"}}})"),
                      "t.json: /materials/m/texture: ", "no texture named nope");
}

TEST(JsonBadInput, PolygonsAndMeshes) {
    EXPECT_USER_ERROR(objects(R"([{"type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 1], [0, 1, 0]]}])"),
                      "t.json: /objects/0/vertices: ", "the polygon is not planar");
    EXPECT_USER_ERROR(objects(R"([{"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]}])"),
                      "t.json: /objects/0/vertices: ", "the triangle has no area");
    EXPECT_USER_ERROR(objects(R"([{"type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0]]}])"),
                      "t.json: /objects/0/vertices: ", "at least 3 elements");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "polygon", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "uvs": [[0, 0]]}])"),
        "t.json: /objects/0/uvs: ", "must have 3 elements");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 3]]}])"),
        "t.json: /objects/0/triangles/0/2: ", "must be in 0..2");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, -1]]}])"),
        "t.json: /objects/0/triangles/0/2: ", "must be in 0..2");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
                                   "normals": [[0, 0, 1]]}])"),
        "t.json: /objects/0/normals: ", "one normal per vertex");
    EXPECT_USER_ERROR(
        objects(R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 1]]}])"),
        "t.json: /objects/0/triangles: ", "every triangle is degenerate");
    EXPECT_USER_ERROR(objects(R"([{"type": "mesh", "obj": "data/missing.obj"}])"),
                      "t.json: /objects/0/obj: ", "cannot read");
}

TEST(JsonBadInput, MissingTextureFile) {
    EXPECT_USER_ERROR(json(R"({"textures": {"t": {"type": "image", "file": "nope.png"}}})"),
                      "t.json: /textures/t/file: ", "cannot read");
    // A directory is not an image (OpenImageIO must never be handed one).
    EXPECT_USER_ERROR(json(R"({"textures": {"t": {"type": "image", "file": "data"}}})"),
                      "t.json: /textures/t/file: ", "it is a directory");
}

}  // namespace
}  // namespace luz
