// Instancing in the JSON format (issue 17 item 2): a mesh defined once in "meshes" and drawn by
// "instance" objects, repeated "obj" objects made instances on their own, "matrix" transforms,
// and the errors. The flattened form (scene/instances.h) is what an instance must mean: the
// same scene written with the copies baked in.
#include "scene/features.h"
#include "scene/instances.h"
#include "scene/load.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <string>

namespace luz {
namespace {

const std::string kDir = LUZ_SOURCE_DIR "/tests/scene";

Scene json(const std::string& body) {
    return parse_json_scene(R"({"lights": [{"type": "point", "position": [0, 5, 0]}], )" + body + "}", "t.json", kDir);
}

const char* kTriangleMesh =
    R"("meshes": {"tri": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
                                   "normals": [[0, 0, 1], [0, 0.6, 0.8], [0.6, 0, 0.8]], "uvs": [[0, 0], [1, 0], [0, 1]]}})";

void expect_near(const dvec3& a, const dvec3& b, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, 1e-12) << what;
    EXPECT_NEAR(a.y, b.y, 1e-12) << what;
    EXPECT_NEAR(a.z, b.z, 1e-12) << what;
}

// The flattened instance equals the same triangle written as an inline mesh with that transform.
void expect_flattens_like_inline(const std::string& transform) {
    const Scene inst = json(std::string(kTriangleMesh) +
                            R"(, "objects": [{"type": "instance", "mesh": "tri", "transform": )" + transform + "}]");
    ASSERT_EQ(inst.meshes.size(), 0u);
    ASSERT_EQ(inst.instances.size(), 1u);
    ASSERT_EQ(inst.prototypes.size(), 1u);
    const Scene flat = flattened(inst);
    const Scene baked =
        json(R"("objects": [{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
        "normals": [[0, 0, 1], [0, 0.6, 0.8], [0.6, 0, 0.8]], "uvs": [[0, 0], [1, 0], [0, 1]], "transform": )" +
             transform + "}]");
    ASSERT_EQ(flat.meshes.size(), 1u);
    ASSERT_EQ(baked.meshes.size(), 1u);
    const Mesh& a = flat.meshes[0];
    const Mesh& b = baked.meshes[0];
    EXPECT_EQ(a.triangles, b.triangles) << transform;  // the winding swapped alike where it mirrors
    EXPECT_EQ(a.triangle_normals, b.triangle_normals) << transform;
    EXPECT_EQ(a.triangle_uvs, b.triangle_uvs) << transform;
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) expect_near(a.positions[i], b.positions[i], transform);
    for (std::size_t i = 0; i < a.normals.size(); ++i) expect_near(a.normals[i], b.normals[i], transform);
}

TEST(Instances, AnInstanceFlattensLikeTheBakedMesh) {
    expect_flattens_like_inline(R"({"translate": [1, 2, 3]})");
    expect_flattens_like_inline(R"({"rotate": [10, 20, 30], "scale": [1, 3, 0.5]})");  // normals: inverse transpose
    expect_flattens_like_inline(R"({"scale": [-1, 1, 1]})");                           // a mirror: the winding
    expect_flattens_like_inline(
        R"({"matrix": [[1, 0.5, 0, 2], [0, 2, 0, 0], [0, 0, 1, -1], [0, 0, 0, 1]]})");  // a shear
}

TEST(Instances, ADefinitionsTransformIsBakedBeneathTheInstances) {
    const Scene s = json(R"("meshes": {"tri": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
                                        "transform": {"scale": 2}}},
                           "objects": [{"type": "instance", "mesh": "tri", "transform": {"translate": [10, 0, 0]}}])");
    EXPECT_EQ(s.prototypes[0].meshes[0].positions[1], dvec3(2, 0, 0));
    EXPECT_EQ(flattened(s).meshes[0].positions[1], dvec3(12, 0, 0));
}

TEST(Instances, NonUniformScaleTurnsNormalsByTheInverseTranspose) {
    const Scene s =
        flattened(json(std::string(kTriangleMesh) +
                       R"(, "objects": [{"type": "instance", "mesh": "tri", "transform": {"scale": [2, 1, 1]}}])"));
    // (0, 0.6, 0.8) is unchanged by x-scaling; (0.6, 0, 0.8) becomes (0.3, 0, 0.8), normalised.
    expect_near(s.meshes[0].normals[1], dvec3(0, 0.6, 0.8), "n1");
    expect_near(s.meshes[0].normals[2], glm::normalize(dvec3(0.3, 0, 0.8)), "n2");
}

TEST(Instances, OneMeshStoredOnceForEveryInstance) {
    const Scene s = json(std::string(kTriangleMesh) + R"(, "objects": [
        {"type": "instance", "mesh": "tri"},
        {"type": "instance", "mesh": "tri", "transform": {"translate": [2, 0, 0]}},
        {"type": "instance", "mesh": "tri", "transform": {"translate": [4, 0, 0]}}])");
    EXPECT_EQ(s.prototypes.size(), 1u);
    EXPECT_EQ(s.instances.size(), 3u);
    EXPECT_EQ(s.triangle_count(), 0u);
    EXPECT_EQ(s.instanced_triangle_count(), 3u);
    EXPECT_EQ(s.instances[2].to_world[3], glm::dvec4(4, 0, 0, 1));
}

TEST(Instances, FeaturesCountTheDrawnMeshOnceAndAnUndrawnOneNot) {
    const Scene s = json(
        std::string(R"("meshes": {"tri": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]},
        "spare": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]}}, "objects": [
        {"type": "instance", "mesh": "tri"},
        {"type": "instance", "mesh": "tri", "transform": {"translate": [2, 0, 0]}},
        {"type": "mesh", "positions": [[0, 0, 1], [1, 0, 1], [0, 1, 1]], "triangles": [[0, 1, 2]]}])"));
    const SceneFeatures f = analyse_features(s);
    EXPECT_EQ(f.meshes, 2u);     // the world's mesh and "tri", stored once; "spare" is drawn by none
    EXPECT_EQ(f.triangles, 2u);  // stored
    EXPECT_EQ(f.instanced_triangles, 2u);
    EXPECT_NE(f.describe().front().find("2 triangles in 2 meshes"), std::string::npos) << f.describe().front();
}

TEST(Instances, AMaterialOfTheInstanceMakesItsOwnPrototype) {
    const Scene s = json(std::string(kTriangleMesh) + R"(, "materials": {"red": {"kd": [1, 0, 0]}}, "objects": [
        {"type": "instance", "mesh": "tri"},
        {"type": "instance", "mesh": "tri", "material": "red"},
        {"type": "instance", "mesh": "tri", "material": "red"}])");
    ASSERT_EQ(s.prototypes.size(), 2u);
    EXPECT_EQ(s.instances[1].prototype, s.instances[2].prototype);
    EXPECT_NE(s.instances[0].prototype, s.instances[1].prototype);
    EXPECT_EQ(s.materials[static_cast<std::size_t>(s.prototypes[1].meshes[0].material)].name, "red");
}

TEST(Instances, RepeatedObjObjectsBecomeInstances) {
    const std::string a = R"({"type": "mesh", "obj": "data/two-quads.obj", "transform": {"translate": [0, 10, 0]}})";
    const std::string c = R"({"type": "mesh", "obj": "data/two-quads.obj", "transform": {"scale": 2}})";
    const std::string once = R"({"type": "mesh", "obj": "data/fold.obj"})";
    const std::string other_crease = R"({"type": "mesh", "obj": "data/two-quads.obj", "crease_angle": 61})";
    const Scene s = json(R"("objects": [)" + a + ", " + once + ", " + c + ", " + other_crease + "]");
    // fold.obj once and two-quads.obj at another crease angle once: baked; two-quads.obj twice: one prototype.
    EXPECT_EQ(s.prototypes.size(), 1u);
    EXPECT_EQ(s.instances.size(), 2u);
    const Scene copies =
        json(R"("instancing": false, "objects": [)" + a + ", " + once + ", " + c + ", " + other_crease + "]");
    EXPECT_TRUE(copies.instances.empty());
    EXPECT_EQ(flattened(s).triangle_count(), copies.triangle_count());
    EXPECT_EQ(s.triangle_count() + s.instanced_triangle_count(), copies.triangle_count());
    // The file's materials join the scene once for its prototype, not once per copy.
    EXPECT_LT(s.materials.size(), copies.materials.size());
}

TEST(Instances, InstancingFalseFlattensExplicitInstances) {
    const Scene s = json(std::string(kTriangleMesh) + R"(, "instancing": false, "objects": [
        {"type": "instance", "mesh": "tri"}, {"type": "instance", "mesh": "tri", "transform": {"translate": [2, 0, 0]}}])");
    EXPECT_TRUE(s.instances.empty());
    EXPECT_EQ(s.meshes.size(), 2u);
}

TEST(Instances, BadInputNamesTheFieldAndWhatIsWrong) {
    const std::string mesh = kTriangleMesh;
    EXPECT_USER_ERROR(
        json(mesh + R"(, "objects": [{"type": "instance", "mesh": "tri"}, {"type": "instance", "mesh": "boat"}])"),
        "t.json: /objects/1/mesh: ", "no mesh named \"boat\"");
    EXPECT_USER_ERROR(json(mesh + R"(, "objects": [{"type": "instance", "mesh": "boat"}])"),
                      "t.json: /objects/0/mesh: ", "(defined: \"tri\")");
    EXPECT_USER_ERROR(json(R"("objects": [{"type": "instance", "mesh": "boat"}])"),
                      "t.json: /objects/0/mesh: ", "there is none");
    EXPECT_USER_ERROR(json(mesh + R"(, "objects": [{"type": "instance", "mesh": "tri",
                           "transform": {"matrix": [[1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}])"),
                      "t.json: /objects/0/transform/matrix: ", "singular");
    EXPECT_USER_ERROR(json(mesh + R"(, "objects": [{"type": "instance", "mesh": "tri",
                           "transform": {"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 1, 0, 1]]}}])"),
                      "t.json: /objects/0/transform/matrix/3: ", "[0, 0, 0, 1]");
    EXPECT_USER_ERROR(json(mesh + R"(, "objects": [{"type": "instance", "mesh": "tri",
                           "transform": {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}}])"),
                      "t.json: /objects/0/transform/matrix", "");
    EXPECT_USER_ERROR(
        json(mesh + R"(, "objects": [{"type": "instance", "mesh": "tri", "transform": {"matrix": [[1, 0, 0, 0],
                           [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "scale": 2}}])"),
        "t.json: /objects/0/transform", "scale");
    EXPECT_USER_ERROR(json(mesh + R"(, "objects": [{"type": "instance", "mesh": "tri", "radius": 1}])"),
                      "t.json: /objects/0", "radius");
    EXPECT_USER_ERROR(
        json(R"("meshes": {"m": {"obj": "data/missing.obj"}}, "objects": [{"type": "instance", "mesh": "m"}])"),
        "t.json: /meshes/m/obj: ", "missing.obj");
    EXPECT_USER_ERROR(json(R"("meshes": {"m": {"radius": 1}}, "objects": [])"),
                      "t.json: /meshes/m: ", "\"obj\" file or inline");
    EXPECT_USER_ERROR(json(R"("meshes": [1, 2], "objects": [])"), "t.json: /meshes: ", "object");
}

// The kernels hold an instance's transform and its inverse in float (shared/types.h): a scale
// whose inverse falls under float's smallest normal number (1e38: 1e-38), or whose own entries
// do (1e-39), or that carries the mesh's corners beyond float (1e20 on a mesh the definition
// already scaled by 1e20), is refused with the instance's place; the largest scale float holds
// both ways (1e37) loads.
TEST(Instances, AScaleBeyondFloatIsRefused) {
    const auto tile = [](const char* definition, const char* instance) {
        Scene s = json(std::string(R"("meshes": {"tile": {"positions": [[0, 0, 0], [1, 0, 0], [0, 0, 1]],
            "triangles": [[0, 1, 2]], "transform": {"scale": )") +
                       definition + R"(}}}, "objects": [{"type": "sphere", "centre": [0, 1, 0], "radius": 0.5},
            {"type": "instance", "mesh": "tile", "transform": {"scale": )" +
                       instance + "}}]");
        validate_scene(s);
        return s;
    };
    EXPECT_USER_ERROR(tile("1", "1e38"), "t.json: /objects/1: ",
                      "instance 0: its inverse transform's row 0 has no entry above 1.17549e-38 (float's smallest "
                      "normal number), in which the kernels hold it: the scale is beyond float's range");
    EXPECT_USER_ERROR(tile("1", "1e-39"),
                      "t.json: /objects/1: ", "instance 0: its transform's row 0 has no entry above");
    EXPECT_USER_ERROR(tile("1e20", "1e20"),
                      "t.json: /objects/1: ", "instance 0: a corner of its mesh 1e+40 is beyond float's range");
    EXPECT_NO_THROW(tile("1e-30", "1e37"));
}

// A triangle beyond what double places (a ground of half-size 1e15 under a sphere of radius 0.5)
// is refused as a sphere beyond double is: one line at the place the mesh or the instance was
// read, in world space for the instance (a unit tile it scales by 1e15).
TEST(Instances, ATriangleBeyondDoubleIsRefusedAtItsPlace) {
    const std::string sphere = R"({"type": "sphere", "centre": [0, 1, 0], "radius": 0.5})";
    const auto refused = [](const std::string& body) {
        Scene s = json(body);
        validate_scene(s);
    };
    EXPECT_USER_ERROR(refused(R"("objects": [)" + sphere + R"(, {"type": "polygon", "vertices": [[-1e15, 0, -1e15],
                           [-1e15, 0, 1e15], [1e15, 0, 1e15], [1e15, 0, -1e15]]}])"),
                      "t.json: /objects/1: ",
                      "mesh 0 triangle 0 (longest edge 2.83e+15) is beyond what double precision can place: its "
                      "longest edge is 5.66e+15 times the smallest feature of the other objects (0.5)");
    const std::string tile =
        R"("meshes": {"tile": {"positions": [[-1, 0, -1], [-1, 0, 1], [1, 0, 1], [1, 0, -1]], "triangles": [[0, 1, 2], [0, 2, 3]]}}, )";
    EXPECT_USER_ERROR(refused(tile + R"("objects": [)" + sphere +
                              R"(, {"type": "instance", "mesh": "tile", "transform": {"scale": 1e15}}])"),
                      "t.json: /objects/1: ", "instance 0 (of \"tile\") triangle 0 (longest edge 2.83e+15) is beyond");
    EXPECT_NO_THROW(refused(tile + R"("objects": [)" + sphere +
                            R"(, {"type": "instance", "mesh": "tile", "transform": {"scale": 1e12}}])"));
}

TEST(Instances, AMeshNoInstanceDrawsIsAWarning) {
    const Scene s =
        json(std::string(kTriangleMesh) + R"(, "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1}])");
    bool warned = false;
    for (const std::string& w : s.warnings)
        warned = warned || w.find("\"tri\" is defined but no instance draws it") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(Instances, AMistakeInAMeshNoInstanceDrawsIsStillAnError) {
    // Not drawn, but read: its error names the file and the field, as in a drawn mesh.
    EXPECT_USER_ERROR(
        json(R"("meshes": {"spare": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 7]]}},
                           "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1}])"),
        "t.json: /meshes/spare/triangles", "");
}

TEST(Instances, AMatrixPlacesASphereWhenItIsASimilarity) {
    const Scene s = json(R"("objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1,
        "transform": {"matrix": [[0, -2, 0, 1], [2, 0, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]}}])");
    EXPECT_EQ(s.spheres[0].centre, dvec3(1, 0, 0));
    EXPECT_DOUBLE_EQ(s.spheres[0].radius, 2.0);
    EXPECT_USER_ERROR(json(R"("objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1,
        "transform": {"matrix": [[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}}])"),
                      "t.json: /objects/0/transform", "non-uniformly");
}

}  // namespace
}  // namespace luz
