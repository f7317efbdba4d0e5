// Every scene file the project ships or copies loads with the expected counts; load_scene's
// own failures (missing, unreadable, not a regular file, unknown format); the default scene;
// describe_scene.
#include "scene/describe.h"
#include "scene/load.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace luz {
namespace {

namespace fs = std::filesystem;

struct Counts {
    std::size_t spheres, planes, cones, meshes, triangles, lights, materials;
};

void expect_counts(const Scene& s, const Counts& c, const std::string& what) {
    EXPECT_EQ(s.spheres.size(), c.spheres) << what;
    EXPECT_EQ(s.planes.size(), c.planes) << what;
    EXPECT_EQ(s.cones.size(), c.cones) << what;
    EXPECT_EQ(s.meshes.size(), c.meshes) << what;
    EXPECT_EQ(s.triangle_count(), c.triangles) << what;
    EXPECT_EQ(s.lights.size(), c.lights) << what;
    EXPECT_EQ(s.materials.size(), c.materials) << what;
}

std::string source(const std::string& relative) { return std::string(LUZ_SOURCE_DIR) + "/" + relative; }

// The example scenes, with what each must contain. A new scene must be added here.
const std::map<std::string, Counts>& examples() {
    static const std::map<std::string, Counts> table = {
        {"scenes/default.json", {4, 1, 0, 0, 0, 2, 5}},
        {"scenes/seed/01-ambient.json", {3, 1, 0, 0, 0, 0, 4}},
        {"scenes/seed/02-diffuse.json", {1, 1, 2, 0, 0, 1, 2}},
        {"scenes/seed/03-phong-vs-blinn.json", {2, 1, 0, 0, 0, 1, 3}},
        {"scenes/seed/04-attenuation.json", {4, 1, 0, 0, 0, 1, 2}},
        {"scenes/seed/05-coloured-lights.json", {1, 1, 0, 0, 0, 4, 1}},
        {"scenes/seed/06-area-light.json", {1, 1, 1, 0, 0, 2, 2}},
        {"scenes/seed/07-mirror.json", {3, 1, 0, 0, 0, 1, 3}},
        {"scenes/seed/08-glass-tir.json", {1, 1, 0, 1, 12, 1, 2}},
        {"scenes/seed/09-interpolated-transparency.json", {2, 1, 0, 1, 2, 1, 4}},
        {"scenes/seed/10-filtered-transparency.json", {1, 1, 0, 2, 4, 1, 4}},
        {"scenes/seed/11-mask-transparency.json", {1, 1, 0, 3, 6, 1, 4}},
        {"scenes/seed/12-mesh-shading.json", {0, 1, 0, 3, 240, 1, 4}},
        {"scenes/seed/13-textures.json", {1, 1, 0, 1, 2, 1, 2}},
        {"scenes/seed/14-cornell-box.json", {0, 0, 0, 8, 36, 1, 8}},
    };
    return table;
}

TEST(Files, EveryExampleSceneLoadsWithItsCounts) {
    for (const auto& [file, counts] : examples()) {
        SCOPED_TRACE(file);
        const Scene s = load_scene(source(file));
        expect_counts(s, counts, file);
        // Examples are clean: the only warning allowed is the Cornell box's emitting quad.
        for (const std::string& w : s.warnings) EXPECT_THAT(w, ::testing::HasSubstr("Ke (emission)")) << w;
    }
}

TEST(Files, EveryJsonUnderScenesIsInTheTable) {
    std::set<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(source("scenes"))) {
        if (e.path().extension() == ".json") found.insert(fs::relative(e.path(), LUZ_SOURCE_DIR).generic_string());
    }
    for (const std::string& f : found) EXPECT_TRUE(examples().count(f)) << f << " is not checked by this test: add it";
    EXPECT_EQ(found.size(), examples().size());
}

TEST(Files, ExamplesUseWhatTheirNamesPromise) {
    const Scene mesh = load_scene(source("scenes/seed/12-mesh-shading.json"));
    std::set<MeshShading> modes;
    for (const Mesh& m : mesh.meshes) modes.insert(mesh.materials[static_cast<std::size_t>(m.material)].shading);
    EXPECT_EQ(modes.size(), 3u);
    const Scene area = load_scene(source("scenes/seed/06-area-light.json"));
    EXPECT_EQ(area.lights[0].kind, LightKind::Rectangle);
    EXPECT_EQ(area.lights[1].kind, LightKind::Sphere);
    const Scene tex = load_scene(source("scenes/seed/13-textures.json"));
    ASSERT_EQ(tex.textures.size(), 2u);
    EXPECT_EQ(tex.textures[1].kind, TextureKind::Image);
    const Scene mask = load_scene(source("scenes/seed/11-mask-transparency.json"));
    EXPECT_EQ(mask.materials[2].transparency, Transparency::Mask);
}

TEST(Files, DefaultSceneIsTheEmbeddedDefaultJson) {
    const Scene d = default_scene();
    EXPECT_EQ(d.source, "<default>");
    const Scene f = load_scene(source("scenes/default.json"));
    EXPECT_EQ(d.camera.width, 640);
    EXPECT_EQ(d.camera.height, 480);
    ASSERT_EQ(d.spheres.size(), f.spheres.size());
    for (std::size_t i = 0; i < d.spheres.size(); ++i) EXPECT_EQ(d.spheres[i].centre, f.spheres[i].centre);
    EXPECT_TRUE(d.warnings.empty());
    // What it promises to show: two coloured lights, a mirror, a glass ball, a Blinn sphere,
    // a checkered plane.
    EXPECT_NE(d.lights[0].intensity.r, d.lights[0].intensity.b);
    bool mirror = false, glass = false, blinn = false;
    for (const Material& m : d.materials) {
        mirror |= m.kr.r > 0.5;
        glass |= m.transparency == Transparency::Refractive;
        blinn |= m.specular == SpecularModel::Blinn;
    }
    EXPECT_TRUE(mirror && glass && blinn);
    EXPECT_EQ(d.textures.at(0).kind, TextureKind::Checker);
}

// The SPD copies: the primitive counts of spd/README.md (quads become two triangles).
TEST(Files, SpdScenesHaveTheReadmeCounts) {
    const std::map<std::string, Counts> spd = {
        {"balls_s3", {820, 0, 0, 1, 2, 3, 2}},       {"balls_s4", {7381, 0, 0, 1, 2, 3, 2}},
        {"tetra_s4", {0, 0, 0, 1, 256, 1, 1}},       {"tetra_s6", {0, 0, 0, 1, 4096, 1, 1}},
        {"teapot_s3", {0, 0, 0, 3, 552 + 18, 2, 3}}, {"teapot_s12", {0, 0, 0, 3, 9120 + 288, 2, 3}},
    };
    for (const auto& [name, counts] : spd) {
        SCOPED_TRACE(name);
        const Scene s = load_scene(source("tests/scenes/spd/" + name + ".nff"));
        expect_counts(s, counts, name);
        EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
        EXPECT_EQ(s.background, Color(0.078, 0.361, 0.753));
        EXPECT_EQ(s.camera.width, 512);
        EXPECT_EQ(s.camera.fov_y_deg, 45.0);
        for (const Material& m : s.materials) EXPECT_EQ(m.combine, CombineRule::Spd);
    }
}

TEST(Files, SpdSceneDetails) {
    const Scene balls = load_scene(source("tests/scenes/spd/balls_s3.nff"));
    // Floor Kd 0.8 Ks 0; spheres Kd 0.5 Ks 0.5 Shine 3.0827 (spd/README.md).
    const Material& sphere = balls.materials[static_cast<std::size_t>(balls.spheres[0].material)];
    EXPECT_EQ(sphere.ks, Color(0.5));
    EXPECT_EQ(sphere.kr, Color(0.5));
    EXPECT_DOUBLE_EQ(sphere.ns, 3.0827);
    EXPECT_DOUBLE_EQ(balls.ambient.r, std::sqrt(3.0) / 6.0);
    const Scene teapot = load_scene(source("tests/scenes/spd/teapot_s12.nff"));
    std::size_t smooth = 0;
    for (const Mesh& m : teapot.meshes) smooth += m.triangle_normals.empty() ? 0 : m.triangles.size();
    EXPECT_EQ(smooth, 9120u);  // the patches: one mesh with per-vertex normals
    const Scene tetra = load_scene(source("tests/scenes/spd/tetra_s4.nff"));
    EXPECT_EQ(tetra.camera.eye, dvec3(1.02285, -3.17715, -2.17451));
    EXPECT_NEAR(glm::length(tetra.camera.up), 1.0, 1e-15);  // not perpendicular to d: projected by the renderers
}

TEST(Files, CopiedModels) {
    const Scene box = load_scene(source("tests/scenes/models/CornellBox-Original.obj"));
    expect_counts(box, {0, 0, 0, 8, 36, 2, 8}, "Cornell box");
    std::set<std::string> names;
    for (const Material& m : box.materials) names.insert(m.name);
    EXPECT_TRUE(names.count("leftWall") && names.count("rightWall") && names.count("light"));
    for (const Material& m : box.materials) {
        if (m.name != "leftWall") continue;
        // tinyobjloader's number parser is not correctly rounded: "0.63" comes out one ulp
        // away from the nearest double (the strict scan's from_chars would be exact).
        EXPECT_DOUBLE_EQ(m.kd.r, 0.63);
        EXPECT_DOUBLE_EQ(m.kd.g, 0.065);
        EXPECT_DOUBLE_EQ(m.kd.b, 0.05);
    }
    const Scene spot = load_scene(source("tests/scenes/models/spot.obj"));
    expect_counts(spot, {0, 0, 0, 1, 5856, 2, 1}, "spot");
    EXPECT_EQ(spot.meshes[0].triangle_uvs.size(), 5856u);
    EXPECT_EQ(spot.meshes[0].triangle_normals.size(), 5856u);  // computed
}

// The shared models too large or not licensed to copy, read from ../shared beside the source
// tree as the benchmarks read them (LUZ_SHARED_SCENES overrides). CI's clone has a copy of
// shared/ beside it (.ci/run checks, and fails on any skipped test); elsewhere the test says
// where it looked and skips.
TEST(Files, SharedModelsLoad) {
    const char* env = std::getenv("LUZ_SHARED_SCENES");
    const fs::path dir = env && *env ? fs::path(env) : fs::path(LUZ_SOURCE_DIR) / ".." / "shared" / "scenes" / "models";
    if (!fs::exists(dir / "3dbenchy.obj"))
        GTEST_SKIP() << "needs ../shared beside the source tree: no 3dbenchy.obj in " << dir.lexically_normal()
                     << " (set LUZ_SHARED_SCENES to the models folder)";
    const Scene bunny = load_scene((dir / "stanford-bunny.obj").string());
    EXPECT_EQ(bunny.triangle_count(), 69451u);
    const Scene benchy = load_scene((dir / "3dbenchy.obj").string());
    // 225,154 triangles, 11 of them with collinear corners (skipped, one warning).
    EXPECT_EQ(benchy.triangle_count(), 225154u - 11u);
    ASSERT_EQ(benchy.warnings.size(), 1u);
    EXPECT_THAT(benchy.warnings[0], ::testing::HasSubstr("skipped 11 degenerate face(s)"));
}

// ---- load_scene's own failures ------------------------------------------------------------

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(LUZ_TEST_OUTPUT_DIR) / "scene-files";
    fs::create_directories(dir);
    return dir / name;
}

TEST(FilesBadInput, MissingFile) {
    const std::string p = scratch("does-not-exist.json").string();
    EXPECT_USER_ERROR(load_scene(p), p + ": ", "cannot read");
}

TEST(FilesBadInput, DirectoryFifoAndUnknownFormat) {
    const fs::path dir = scratch("a-folder.nff");
    fs::create_directories(dir);
    EXPECT_USER_ERROR(load_scene(dir.string()), dir.string() + ": ", "it is a directory");
    const fs::path fifo = scratch("a-fifo.obj");
    fs::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_USER_ERROR(load_scene(fifo.string()), fifo.string() + ": ", "not a regular file");  // and no hang
    EXPECT_USER_ERROR(load_scene("/dev/zero"), "/dev/zero: ", "unknown scene format");
    const fs::path txt = scratch("scene.txt");
    std::ofstream(txt) << "{}";
    EXPECT_USER_ERROR(load_scene(txt.string()), txt.string() + ": ",
                      "unknown scene format '.txt'; expected .json, .nff or .obj");
}

TEST(FilesBadInput, PathThroughAFile) {
    const fs::path file = scratch("plain.json");
    std::ofstream(file) << "{}";
    const std::string p = (file / "inner.json").string();  // ENOTDIR, whoever runs the test
    EXPECT_USER_ERROR(load_scene(p), p + ": ", "cannot read");
}

// A file that exists but cannot be opened, whoever runs the test: permissions would not stop
// root (CI runs as root), a symbolic link to itself does (ELOOP).
TEST(FilesBadInput, FileThatCannotBeOpened) {
    const fs::path p = scratch("loop.nff");
    fs::remove(p);
    fs::create_symlink(p.filename(), p);
    EXPECT_USER_ERROR(load_scene(p.string()), p.string() + ": ", "cannot read: Too many levels of symbolic links");
}

TEST(FilesBadInput, ExtensionsAreCaseInsensitive) {
    const fs::path p = scratch("UPPER.JSON");
    std::ofstream(p) << R"({"objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1}], "ambient": 1})";
    EXPECT_EQ(load_scene(p.string()).spheres.size(), 1u);
}

TEST(Describe, CountsEverything) {
    const Scene s = load_scene(source("scenes/seed/13-textures.json"));
    const std::vector<std::string> lines = describe_scene(s);
    std::string all;
    for (const auto& l : lines) all += l + "\n";
    EXPECT_THAT(all, ::testing::HasSubstr("camera: 320x240, fov 40 deg"));
    EXPECT_THAT(all, ::testing::HasSubstr("sampling stratified 2x2"));
    EXPECT_THAT(all, ::testing::HasSubstr("objects: 1 spheres, 1 planes, 0 cones, 1 meshes"));
    EXPECT_THAT(all, ::testing::HasSubstr("triangles: 2 (0 with vertex normals, 2 with uvs)"));
    EXPECT_THAT(all, ::testing::HasSubstr("lights: 1 (1 point, 0 directional, 0 rectangle, 0 sphere)"));
    EXPECT_THAT(all, ::testing::HasSubstr("materials: 2"));
    EXPECT_THAT(all, ::testing::HasSubstr("textures: 2 (1 image, 1 checker)"));
    EXPECT_THAT(all, ::testing::HasSubstr("warnings: 0"));
    for (const auto& l : lines) EXPECT_EQ(l.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace luz
