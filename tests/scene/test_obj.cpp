// OBJ/MTL: geometry, the material mapping, computed normals, the framing camera and lights,
// and every bad-input class with its line.
#include "scene/load.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace luz {
namespace {

Scene obj(const std::string& text, const std::string& mtl = "", const std::string& base = "") {
    return parse_obj_scene(text, mtl, "t.obj", base);
}

const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST(Obj, TrianglesAndQuads) {
    const Scene s = obj(std::string(kQuad) + "f 1 2 3\nf 1 2 3 4\n");
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 3u);
    EXPECT_EQ(s.meshes[0].positions.size(), 4u);  // shared, compacted
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_TRUE(s.meshes[0].triangle_uvs.empty());
}

TEST(Obj, NegativeIndicesCrlfTabsAndTrailingComments) {
    const Scene s = obj("v\t0 0 0\r\nv 1 0 0\r\nv 1 1 0   # a comment\r\nv 0 1 0\r\nf\t-4 -3 -2 -1   # the quad\r\n");
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 2u);
}

TEST(Obj, ReferenceFormsAndGivenNormals) {
    const Scene s = obj(std::string(kQuad) +
                        "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 2\n"
                        "f 1/1/1 2/2/1 3/3/1\nf 1//1 3//1 4//1\nf 1/1 2/2 4/3\n");
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 3u);
    ASSERT_EQ(m.triangle_uvs.size(), 3u);  // the face without UVs gets a shared (0, 0)
    ASSERT_EQ(m.triangle_normals.size(), 3u);
    EXPECT_EQ(m.normals[static_cast<std::size_t>(m.triangle_normals[0].x)], dvec3(0, 0, 1));  // normalised
    EXPECT_EQ(m.uvs[static_cast<std::size_t>(m.triangle_uvs[0].z)], dvec2(1, 1));
    EXPECT_EQ(m.uvs[static_cast<std::size_t>(m.triangle_uvs[1].x)], dvec2(0, 0));
}

TEST(Obj, MissingNormalsAreAreaWeightedAndShadingIsPhong) {
    // A tent: two faces meeting at 90° along the x axis, one four times the area of the other.
    const std::string tent = "v 0 0 0\nv 1 0 0\nv 0 4 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\n";
    LoadOptions round;
    round.crease_deg = 91.0;
    const Scene s = parse_obj_scene(tent, "", "t.obj", "", round);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangle_normals.size(), 2u);
    const dvec3 n0 = m.normals[static_cast<std::size_t>(m.triangle_normals[0].x)];
    // Face 1 (area 2) has normal +z, face 2 (area 0.5) +y: their area-weighted mean.
    const dvec3 expected = glm::normalize(dvec3(0, 0, 4) + dvec3(0, 1, 0));
    EXPECT_NEAR(glm::length(n0 - expected), 0.0, 1e-12);
    EXPECT_EQ(s.materials[0].shading, MeshShading::Phong);
    // Under the default crease angle (30°) the edge is sharp: each face keeps its own normal.
    const Scene sharp = obj(tent);
    const Mesh& k = sharp.meshes[0];
    EXPECT_EQ(k.normals[static_cast<std::size_t>(k.triangle_normals[0].x)], dvec3(0, 0, 1));
    EXPECT_EQ(k.normals[static_cast<std::size_t>(k.triangle_normals[1].x)], dvec3(0, 1, 0));
}

TEST(Obj, MaterialsMapOneMeshEach) {
    const std::string mtl =
        "newmtl red\nKa 0.1 0 0\nKd 0.8 0 0\nKs 0.5 0.5 0.5\nNs 20\nillum 2\n"
        "newmtl grey\nKd 0.4\n"  // one number: grey
        "newmtl unused\nKd 1 1 1\n";
    const Scene s = obj(std::string(kQuad) + "usemtl red\nf 1 2 3\nusemtl grey\nf 1 3 4\nusemtl red\nf 2 3 4\n", mtl);
    ASSERT_EQ(s.meshes.size(), 2u);
    ASSERT_EQ(s.materials.size(), 2u);  // only what faces use
    EXPECT_EQ(s.meshes[0].triangles.size(), 2u);
    const Material& red = s.materials[static_cast<std::size_t>(s.meshes[0].material)];
    EXPECT_EQ(red.name, "red");
    EXPECT_EQ(red.ka, Color(0.1, 0, 0));
    EXPECT_EQ(red.kd, Color(0.8, 0, 0));
    EXPECT_EQ(red.ks, Color(0.5));
    EXPECT_EQ(red.ns, 20.0);
    EXPECT_EQ(red.kr, Color(0.0));  // illum 2: no mirror
    const Material& grey = s.materials[static_cast<std::size_t>(s.meshes[1].material)];
    EXPECT_EQ(grey.kd, Color(0.4));
    EXPECT_EQ(grey.ka, Color(0.4));  // no Ka: Ka = Kd
}

TEST(Obj, IllumSelectsMirrorAndRefraction) {
    const std::string mtl =
        "newmtl matte\nKd 0.5\nKs 0.3\nillum 1\n"
        "newmtl mirror\nKd 0.1\nKs 0.9\nillum 3\n"
        "newmtl glassy\nKd 0.1\nKs 0.2\nd 0.25\nillum 4\n"
        "newmtl tinted\nKd 0.1\nd 0.5\nTf 1 0.5 0.2\nillum 4\n"
        "newmtl glass\nKd 0\nKs 0.1\nd 0.1\nNi 1.45\nillum 7\n";
    std::string faces;
    for (const char* m : {"matte", "mirror", "glassy", "tinted", "glass"})
        faces += std::string("usemtl ") + m + "\nf 1 2 3\n";
    const Scene s = obj(std::string(kQuad) + faces, mtl);
    ASSERT_EQ(s.materials.size(), 5u);
    auto mat = [&](const char* name) -> const Material& {
        for (const Material& m : s.materials) {
            if (m.name == name) return m;
        }
        throw std::runtime_error(name);
    };
    EXPECT_EQ(mat("matte").ks, Color(0.0));  // illum 1: no highlight
    EXPECT_EQ(mat("matte").kr, Color(0.0));
    EXPECT_EQ(mat("mirror").kr, Color(0.9));
    EXPECT_EQ(mat("mirror").transparency, Transparency::None);
    EXPECT_EQ(mat("glassy").transparency, Transparency::Interpolated);
    EXPECT_EQ(mat("glassy").kt, 0.75);
    EXPECT_EQ(mat("glassy").kr, Color(0.2));
    EXPECT_EQ(mat("tinted").transparency, Transparency::Filtered);
    EXPECT_EQ(mat("tinted").ot, Color(1, 0.5, 0.2));
    EXPECT_EQ(mat("glass").transparency, Transparency::Refractive);
    EXPECT_DOUBLE_EQ(mat("glass").kt, 0.9);
    EXPECT_EQ(mat("glass").ior, 1.45);
}

TEST(Obj, EmissionIsIgnoredWithANote) {
    const Scene s = obj(std::string(kQuad) + "usemtl lamp\nf 1 2 3\n", "newmtl lamp\nKd 0.5\nKe 10 10 10\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_THAT(s.warnings[0], ::testing::HasSubstr("Ke (emission), which Luz ignores"));
    EXPECT_THAT(s.warnings[0], ::testing::StartsWith("t.obj.mtl:1: "));
}

TEST(Obj, UndefinedMaterialFallsBackToTheDefaultWithAWarning) {
    const Scene s = obj(std::string(kQuad) + "usemtl nowhere\nf 1 2 3\n");
    EXPECT_EQ(s.materials[0].name, "default");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_THAT(s.warnings[0], ::testing::StartsWith("t.obj:5: usemtl 'nowhere': no MTL defines it"));
}

TEST(Obj, MapKdLoadsATextureRelativeToTheBaseFolder) {
    const Scene s = obj(std::string(kQuad) + "vt 0 0\nvt 1 0\nvt 1 1\nusemtl t\nf 1/1 2/2 3/3\n",
                        "newmtl t\nKd 1 1 1\nmap_Kd tiles.png\n", LUZ_SOURCE_DIR "/scenes/textures");
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].width, 128);
    EXPECT_EQ(s.materials[0].texture, 0);
}

TEST(Obj, IgnoredElementsAreNamedOnce) {
    const Scene s = obj(std::string(kQuad) + "o thing\ng a b\ns 1\nl 1 2\np 3\nf 1 2 3\nmg 1\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_THAT(s.warnings[0], ::testing::HasSubstr("line (l) and point (p) elements are ignored"));
}

TEST(Obj, DegenerateTrianglesAreSkippedCountedAndWarnedOnce) {
    const Scene s = obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\nf 1 2 4\nf 1 3 2 3\n");
    EXPECT_EQ(s.triangle_count(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "t.obj:5: skipped 3 degenerate face(s) (no area); this is the first");
}

TEST(Obj, FramingLooksAtTheBoundingBoxFromTheDocumentedDirection) {
    const Scene s = obj("v -1 0 -1\nv 3 0 -1\nv 3 2 1\nv -1 2 1\nf 1 2 3 4\n");
    const dvec3 centre(1, 1, 0);
    EXPECT_EQ(s.camera.look_at, centre);
    EXPECT_EQ(s.camera.up, dvec3(0, 1, 0));
    const dvec3 dir = glm::normalize(s.camera.eye - centre);
    EXPECT_NEAR(glm::length(dir - glm::normalize(dvec3(0.5, 0.35, 1.0))), 0.0, 1e-12);
    // The bounding sphere (radius 1.5·sqrt(2)... = half the diagonal 3) fits the vertical field.
    const double radius = 0.5 * glm::length(dvec3(4, 2, 2));
    const double distance = glm::length(s.camera.eye - centre);
    EXPECT_LT(std::asin(radius / distance), 0.5 * s.camera.fov_y_deg * std::acos(-1.0) / 180.0);
    EXPECT_EQ(s.camera.width, 640);
    EXPECT_EQ(s.camera.height, 480);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_GT(s.lights[0].intensity.r, s.lights[1].intensity.r);  // key brighter than fill
    EXPECT_EQ(s.ambient, Color(0.1));
    // Both lights are on the camera's side of the object.
    for (const Light& l : s.lights) EXPECT_GT(glm::dot(l.position - centre, dir), 0.0);
}

// A strip of two faces meeting at 10° along the edge 2-3 (well under the default crease).
const char* kStrip = "v 0 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 0\nv 2 0 0.1763\nv 2 1 0.1763\n";

// The normal of triangle t's corner k.
dvec3 corner_normal(const Mesh& m, std::size_t t, int k) {
    return m.normals[static_cast<std::size_t>(m.triangle_normals[t][k])];
}

// The normals of the corners at `position`, by index.
std::set<int> normals_at(const Mesh& m, const dvec3& position) {
    std::set<int> out;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (m.positions[static_cast<std::size_t>(m.triangles[t][k])] == position)
                out.insert(m.triangle_normals[t][k]);
    return out;
}

TEST(Obj, FacesOfOneSmoothingGroupShareNormalsAndOfTwoDoNot) {
    const Scene one = obj(std::string(kStrip) + "s 1\nf 1 3 4 2\nf 3 5 6 4\n");
    ASSERT_EQ(one.meshes.size(), 1u);
    EXPECT_EQ(normals_at(one.meshes[0], {1, 0, 0}).size(), 1u) << "vertex 3, on both faces: one normal";
    const Scene two = obj(std::string(kStrip) + "s 1\nf 1 3 4 2\ns 2\nf 3 5 6 4\n");
    EXPECT_EQ(normals_at(two.meshes[0], {1, 0, 0}).size(), 2u) << "one normal per group";
    // A group number used again is the same group: "s 2 ... s 1, s 2" smooths the two faces.
    const Scene again = obj(std::string(kStrip) + "s 2\nf 1 3 4 2\ns 1\ns 2\nf 3 5 6 4\n");
    EXPECT_EQ(normals_at(again.meshes[0], {1, 0, 0}).size(), 1u);
}

TEST(Obj, SmoothingOffIsFlatUnlessTheFaceHasNormals) {
    for (const char* off : {"s off\n", "s 0\n"}) {
        const Scene s = obj(std::string(kStrip) + "vn 0 0 1\nf 1 3 4 2\n" + off + "f 3 5 6 4\nf 1//1 3//1 4//1\n");
        // The flat face is a mesh of its own without normals (flat shading in both engines); the
        // smooth one and the one with its own vn keep theirs. One material for both meshes.
        ASSERT_EQ(s.meshes.size(), 2u) << off;
        EXPECT_EQ(s.meshes[0].triangles.size(), 3u) << off;
        EXPECT_EQ(s.meshes[0].triangle_normals.size(), 3u) << off;
        EXPECT_EQ(corner_normal(s.meshes[0], 2, 0), dvec3(0, 0, 1)) << "the given vn is kept";
        EXPECT_EQ(s.meshes[1].triangles.size(), 2u) << off;
        EXPECT_TRUE(s.meshes[1].triangle_normals.empty()) << off;
        EXPECT_EQ(s.meshes[0].material, s.meshes[1].material) << off;
        EXPECT_TRUE(s.warnings.empty()) << off;
    }
}

TEST(Obj, TheCreaseAngleKeepsSharpEdgesSharp) {
    // The strip folded by 60° along the edge 2-3: sharp under the default 30°, smooth with 61°.
    const std::string folded =
        "v 0 0 0\nv 0 1 0\nv 1 0 0\nv 1 1 0\nv 1.5 0 0.8660254\nv 1.5 1 0.8660254\nf 1 3 4 2\nf 3 5 6 4\n";
    const Scene sharp = obj(folded);
    const std::set<int> two = normals_at(sharp.meshes[0], {1, 0, 0});
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(sharp.meshes[0].normals[static_cast<std::size_t>(*two.begin())], dvec3(0, 0, 1));
    LoadOptions wide;
    wide.crease_deg = 61.0;
    const Scene round = parse_obj_scene(folded, "", "t.obj", "", wide);
    const std::set<int> one = normals_at(round.meshes[0], {1, 0, 0});
    ASSERT_EQ(one.size(), 1u);
    const dvec3 n = round.meshes[0].normals[static_cast<std::size_t>(*one.begin())];
    EXPECT_GT(glm::dot(n, dvec3(0, 0, 1)), 0.5);  // between the two faces' normals
    EXPECT_GT(glm::dot(n, dvec3(-0.8660254, 0, 0.5)), 0.5);
}

TEST(Obj, AUtf8ByteOrderMarkIsSkipped) {
    const std::string bom = "\xEF\xBB\xBF";
    const Scene s = obj(bom + std::string(kQuad) + "usemtl red\nf 1 2 3\n", bom + "newmtl red\nKd 1 0 0\n");
    EXPECT_EQ(s.materials[0].kd, Color(1, 0, 0));
    EXPECT_TRUE(s.warnings.empty());
    // Only at the start: elsewhere the bytes are what they are.
    EXPECT_USER_ERROR(obj(std::string(kQuad) + bom + "f 1 2 3\n"), "t.obj:5: ", "unknown keyword '\\xef\\xbb\\xbff'");
}

TEST(Obj, ZUpModelsAreFramedFromTheSide) {
    LoadOptions z_up;
    z_up.up = UpAxis::Z;
    const Scene s = parse_obj_scene("v -1 -1 0\nv 1 -1 0\nv 1 1 4\nv -1 1 4\nf 1 2 3 4\n", "", "t.obj", "", z_up);
    const dvec3 centre(0, 0, 2);
    EXPECT_EQ(s.camera.look_at, centre);
    EXPECT_EQ(s.camera.up, dvec3(0, 0, 1));
    // The Y-up direction (0.5, 0.35, 1) turned to Z up: in front (-Y), to the right, a little above.
    EXPECT_NEAR(glm::length(glm::normalize(s.camera.eye - centre) - glm::normalize(dvec3(0.5, -1.0, 0.35))), 0.0,
                1e-12);
    for (const Light& l : s.lights) EXPECT_GT(l.position.z, centre.z) << "lights above the model";
}

TEST(Obj, FramingFitsTheNarrowerFieldOfATallOrWideImage) {
    const std::string box = "v -1 0 -1\nv 3 0 -1\nv 3 2 1\nv -1 2 1\nf 1 2 3 4\n";
    const double radius = 0.5 * glm::length(dvec3(4, 2, 2));
    for (const glm::ivec2 size : {glm::ivec2(300, 900), glm::ivec2(1600, 400), glm::ivec2(640, 480)}) {
        LoadOptions o;
        o.width = size.x;
        o.height = size.y;
        const Scene s = parse_obj_scene(box, "", "t.obj", "", o);
        EXPECT_EQ(s.camera.width, size.x);
        EXPECT_EQ(s.camera.height, size.y);
        const double half_y = 0.5 * s.camera.fov_y_deg * std::acos(-1.0) / 180.0;
        const double half_x = std::atan(double(size.x) / size.y * std::tan(half_y));
        const double angular_radius = std::asin(radius / glm::length(s.camera.eye - s.camera.look_at));
        // Inside both fields, with the documented 10 % margin and no more: the narrower one decides.
        EXPECT_NEAR(std::sin(std::min(half_x, half_y)) / std::sin(angular_radius), 1.1, 1e-12)
            << size.x << "x" << size.y;
    }
}

// ---- bad input ----------------------------------------------------------------------------

TEST(ObjBadInput, IndicesOutOfRange) {
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 1 2 5\n"),
                      "t.obj:5: ", "position index 5 is out of range (4 positions defined");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 1 2 -5\n"), "t.obj:5: ", "position index -5 is out of range");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 1/1 2/1 3/1\n"),
                      "t.obj:5: ", "texture coordinate index 1 is out of range");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "vn 0 0 1\nf 1//2 2//1 3//1\n"),
                      "t.obj:6: ", "normal index 2 is out of range");
    // Indices count what is defined before the face, not in the whole file.
    EXPECT_USER_ERROR(obj("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"), "t.obj:3: ", "position index 3 is out of range");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 0 1 2\n"), "t.obj:5: ", "'0' is not a valid position index");
}

TEST(ObjBadInput, UnknownKeyword) {
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "face 1 2 3\n"), "t.obj:5: ", "unknown keyword 'face'");
    // tinyobjloader's own extensions are not OBJ.
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "vw 0 0 0.5\n"), "t.obj:5: ", "unknown keyword 'vw'");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "usemtlx a\n"), "t.obj:5: ", "unknown keyword 'usemtlx'");
}

TEST(ObjBadInput, WrongCountOfNumbers) {
    EXPECT_USER_ERROR(obj("v 1 2\n"), "t.obj:1: ", "v: expected 3 to 7 numbers, got 2");
    EXPECT_USER_ERROR(obj("v 1 2 3\nvn 0 1\n"), "t.obj:2: ", "vn: expected 3 numbers, got 2");
    EXPECT_USER_ERROR(obj("vt\n"), "t.obj:1: ", "vt: expected 1 to 3 numbers, got 0");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 1 2\n"), "t.obj:5: ", "face needs at least 3 vertices, got 2");
}

TEST(ObjBadInput, NonNumbersNanAndInf) {
    EXPECT_USER_ERROR(obj("v 1 x 3\n"), "t.obj:1: ", "'x' is not a number");
    EXPECT_USER_ERROR(obj("v 1 nan 3\n"), "t.obj:1: ", "'nan' is not finite");
    EXPECT_USER_ERROR(obj("v 1 2 inf\n"), "t.obj:1: ", "'inf' is not finite");
    EXPECT_USER_ERROR(obj("v 1 2 1e999\n"), "t.obj:1: ", "is not finite");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 1 2 3.5\n"), "t.obj:5: ", "'3.5' is not a valid position index");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "vt 0 0\nvn 0 0 1\nf 1/1/1/1 2 3\n"), "t.obj:7: ", "has too many '/'");
}

TEST(ObjBadInput, SmoothingGroupsAreANumberOrOff) {
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "s\n"), "t.obj:5: ", "s: missing the smoothing group");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "s on\n"),
                      "t.obj:5: ", "s: 'on' is not a smoothing group (a number, or off)");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "s -1\n"), "t.obj:5: ", "'-1' is not a smoothing group");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "s 1 2\n"), "t.obj:5: ", "s: expected one smoothing group");
}

TEST(ObjBadInput, NumbersBeyondFloatsRange) {
    EXPECT_USER_ERROR(obj("v 1 2 3\nv 1e39 0 0\n"), "t.obj:2: ", "v: '1e39' is beyond float's range");
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "vt -4e38 0\n"), "t.obj:5: ", "beyond float's range");
    const std::string faces = std::string(kQuad) + "usemtl m\nf 1 2 3\n";
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nNs 1e300\n"), "t.obj.mtl:2: ", "Ns: '1e300' is beyond float's range");
    // Normals are normalised on import: any finite length will do.
    const Scene s = obj(std::string(kQuad) + "vn 0 0 1e300\nf 1//1 2//1 3//1\n");
    EXPECT_EQ(s.meshes[0].normals[0], dvec3(0, 0, 1));
}

TEST(ObjBadInput, TruncatedOrEmptyFile) {
    EXPECT_USER_ERROR(obj(std::string(kQuad) + "f 1 2"), "t.obj:5: ", "face needs at least 3 vertices");
    EXPECT_USER_ERROR(obj("v 0 0 0\nv 1 0"), "t.obj:2: ", "expected 3 to 7 numbers");
    EXPECT_USER_ERROR(obj(""), "t.obj: ", "no faces");
    EXPECT_USER_ERROR(obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "t.obj: ", "every face is degenerate");
}

TEST(ObjBadInput, BinaryFileAndLineContinuation) {
    EXPECT_USER_ERROR(obj(std::string("v 0 0 0\nv 1\0 0 0\n", 18)), "t.obj:2: ", "NUL byte");
    EXPECT_USER_ERROR(obj("v 0 0 \\\n0\n"), "t.obj:1: ", "line continuation");
}

// Found by fuzzing: the strict scan and tinyobjloader must split lines into the same
// statements, or their counts disagree (an internal error).
TEST(ObjBadInput, OnlySpaceAndTabSeparate) {
    EXPECT_USER_ERROR(obj("v\v0 0 0\n"), "t.obj:1: ", "unknown keyword 'v\\x0b0'");
    // "newmtl\va" is no newmtl to either pass: an unknown statement (a warning in MTL).
    const Scene s = obj(std::string(kQuad) + "usemtl b\nf 1 2 3\n", "newmtl\va\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "b");
    EXPECT_EQ(s.materials[0].kd, Color(0, 1, 0));
    EXPECT_THAT(s.warnings, ::testing::Contains(::testing::HasSubstr("ignored unknown statements: 'newmtl\\x0ba'")));
}

TEST(ObjBadInput, MtlWithoutNewmtlDefinesNothing) {
    const Scene s = obj(std::string(kQuad) + "usemtl m\nf 1 2 3\n", "Kd 1 0 0\n");
    EXPECT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_EQ(s.warnings[0], "t.obj.mtl:1: statement before any newmtl is ignored");
}

TEST(ObjBadInput, MtlErrorsNameTheMtlAndItsLine) {
    const std::string faces = std::string(kQuad) + "usemtl m\nf 1 2 3\n";
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nKd 0.5 x 0.5\n"), "t.obj.mtl:2: ", "Kd: 'x' is not a number");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nKd 0.5 0.5\n"), "t.obj.mtl:2: ", "expected 1 or 3 numbers, got 2");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nKd -1 0 0\n"), "t.obj.mtl:2: ", "out of range (must be >= 0)");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nd 1.5\n"), "t.obj.mtl:2: ", "out of range (must be in [0, 1])");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nNs nan\n"), "t.obj.mtl:2: ", "not finite");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nillum 12\n"), "t.obj.mtl:2: ", "not an illumination model");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nKd spectral file.rfl\n"),
                      "t.obj.mtl:2: ", "spectral and xyz colours are not supported");
    EXPECT_USER_ERROR(obj(faces, "newmtl\n"), "t.obj.mtl:1: ", "missing material name");
    EXPECT_USER_ERROR(obj(faces, "newmtl m\nd -halo 0.5\n"), "t.obj.mtl:2: ", "-halo form is not supported");
    // Unknown MTL statements (vendor extensions are common) are one warning.
    const Scene s = obj(faces, "newmtl m\nKd 0.5\nfoo 1\nbar 2\nfoo 3\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "t.obj.mtl: ignored unknown statements: 'bar', 'foo'");
}

// ---- files: mtllib resolved next to the OBJ, map_Kd next to the MTL ----------------------

class ObjFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::path(LUZ_TEST_OUTPUT_DIR) / "obj-files" /
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_ / "sub");
    }
    void write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name, std::ios::binary) << text;
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void copy_tiles(const std::string& to) const {
        std::filesystem::create_directories((dir_ / to).parent_path());
        std::filesystem::copy_file(LUZ_SOURCE_DIR "/scenes/textures/tiles.png", dir_ / to);
    }
    std::filesystem::path dir_;
};

const char* kTexturedQuad = "vt 0 0\nvt 1 0\nvt 1 1\nusemtl t\nf 1/1 2/2 3/3\n";

TEST_F(ObjFiles, MtllibIsReadRelativeToTheObj) {
    write("sub/box.obj", std::string("mtllib box.mtl\n") + kQuad + "usemtl blue\nf 1 2 3 4\n");
    write("sub/box.mtl", "newmtl blue\nKd 0 0 1\n");
    const Scene s = load_scene(path("sub/box.obj"));
    EXPECT_EQ(s.materials[0].name, "blue");
    EXPECT_EQ(s.materials[0].kd, Color(0, 0, 1));
    EXPECT_TRUE(s.warnings.empty());
}

TEST_F(ObjFiles, MissingMtlIsAWarning) {
    write("a.obj", std::string("mtllib gone.mtl\n") + kQuad + "usemtl m\nf 1 2 3\n");
    const Scene s = load_scene(path("a.obj"));
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_THAT(s.warnings[0], ::testing::StartsWith(path("a.obj") + ":1: mtllib: "));
    EXPECT_THAT(s.warnings[0], ::testing::HasSubstr("cannot read"));
    EXPECT_THAT(s.warnings[1], ::testing::HasSubstr("no MTL defines it"));
}

TEST_F(ObjFiles, TexturesResolveBesideTheMtlNotTheObj) {
    write("a.obj", std::string("mtllib materials/a.mtl\n") + kQuad + kTexturedQuad);
    std::filesystem::create_directories(dir_ / "materials");
    write("materials/a.mtl", "newmtl t\nKd 1 1 1\nmap_Kd tiles.png\n");
    copy_tiles("materials/tiles.png");
    const Scene s = load_scene(path("a.obj"));
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].path, path("materials/tiles.png"));
    EXPECT_EQ(s.materials[0].texture, 0);
    EXPECT_TRUE(s.warnings.empty());
}

TEST_F(ObjFiles, AMissingTextureIsAWarningNamingTheMtlLineAndTheMaterialIsUntextured) {
    // tiles.png beside the OBJ is not beside the MTL: not the texture it names.
    write("a.obj", std::string("mtllib sub/a.mtl\n") + kQuad + kTexturedQuad + "usemtl u\nf 1/1 3/2 4/3\n");
    write("sub/a.mtl", "newmtl t\nKd 1 0 0\nmap_Kd tiles.png\nnewmtl u\nKd 0 1 0\nmap_Kd tiles.png\n");
    copy_tiles("tiles.png");
    const Scene s = load_scene(path("a.obj"));
    EXPECT_TRUE(s.textures.empty());
    ASSERT_EQ(s.materials.size(), 2u);
    for (const Material& m : s.materials) EXPECT_EQ(m.texture, -1) << m.name;
    EXPECT_EQ(s.materials[0].kd, Color(1, 0, 0));
    // One warning per missing file, at the first map_Kd that names it.
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], path("sub/a.mtl") + ":3: map_Kd: texture " + path("sub/tiles.png") +
                                 " not found; material 't' is drawn untextured");
}

TEST_F(ObjFiles, ATextureThatIsNoImageIsStillAnError) {
    write("a.obj", std::string("mtllib a.mtl\n") + kQuad + kTexturedQuad);
    write("a.mtl", "newmtl t\nKd 1 1 1\n\nmap_Kd notes.png\n");
    write("notes.png", "not a PNG");
    EXPECT_USER_ERROR(load_scene(path("a.obj")), path("a.mtl") + ":4: map_Kd: ", "notes.png");
}

TEST_F(ObjFiles, BackslashesInTexturePathsAreFolderSeparators) {
    write("a.obj", std::string("mtllib a.mtl\n") + kQuad + kTexturedQuad);
    write("a.mtl", "newmtl t\nKd 1 1 1\nmap_Kd textures\\tiles.png\n");
    copy_tiles("textures/tiles.png");
    const Scene s = load_scene(path("a.obj"));
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_EQ(s.textures[0].path, path("textures/tiles.png"));
}

TEST_F(ObjFiles, ABomBeforeMtllibIsSkipped) {
    write("a.obj", "\xEF\xBB\xBFmtllib a.mtl\n" + std::string(kQuad) + "usemtl blue\nf 1 2 3\n");
    write("a.mtl", "\xEF\xBB\xBFnewmtl blue\nKd 0 0 1\n");
    const Scene s = load_scene(path("a.obj"));
    EXPECT_EQ(s.materials[0].kd, Color(0, 0, 1));
    EXPECT_TRUE(s.warnings.empty());
}

}  // namespace
}  // namespace luz
