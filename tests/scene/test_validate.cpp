// validate_scene on scenes built in code: each rule of scene.h is an error or a warning, and
// the message names the scene and the offending element.
#include "scene/load.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace luz {
namespace {

Scene valid() {
    Scene s;
    s.source = "code";
    s.materials.push_back(Material{});
    s.spheres.push_back(Sphere{{0, 0, 0}, 1.0, 0});
    s.lights.push_back(Light{});
    return s;
}

void expect_error(const std::function<void(Scene&)>& edit, const std::string& fragment) {
    Scene s = valid();
    edit(s);
    EXPECT_USER_ERROR(validate_scene(s), "code: ", fragment);
}

std::vector<std::string> warnings_of(const std::function<void(Scene&)>& edit) {
    Scene s = valid();
    edit(s);
    validate_scene(s);
    return s.warnings;
}

TEST(Validate, AValidSceneHasNoWarnings) {
    Scene s = valid();
    validate_scene(s);
    EXPECT_TRUE(s.warnings.empty());
}

TEST(Validate, Camera) {
    expect_error([](Scene& s) { s.camera.look_at = s.camera.eye; }, "eye and look_at must differ");
    expect_error([](Scene& s) { s.camera.up = dvec3(0); }, "up must not be zero");
    expect_error([](Scene& s) { s.camera.up = dvec3(0, 0, -2); }, "parallel to the view direction");
    expect_error([](Scene& s) { s.camera.eye.x = NAN; }, "must be finite");
    expect_error([](Scene& s) { s.camera.fov_y_deg = 180; }, "fov must be in (0, 180)");
    expect_error([](Scene& s) { s.camera.fov_y_deg = 0; }, "fov must be in (0, 180)");
    expect_error([](Scene& s) { s.camera.width = 0; }, "width and height must be in 1..16384");
    expect_error([](Scene& s) { s.camera.height = 16385; }, "width and height must be in 1..16384");
    expect_error(
        [](Scene& s) {
            s.camera.sampling = PixelSampling::Stratified;
            s.camera.samples_per_axis = 17;
        },
        "N in 1..16");
    expect_error([](Scene& s) { s.camera.samples_per_axis = 2; }, "samples_per_axis must be 1 unless");
}

TEST(Validate, SceneSettings) {
    expect_error([](Scene& s) { s.max_depth = 0; }, "max_depth must be in 1..16");
    expect_error([](Scene& s) { s.max_depth = 17; }, "max_depth must be in 1..16");
    expect_error([](Scene& s) { s.cutoff = -0.1; }, "cutoff must be >= 0");
    expect_error([](Scene& s) { s.ambient = Color(-1, 0, 0); }, "ambient must be finite and not negative");
    expect_error([](Scene& s) { s.background = Color(0, INFINITY, 0); }, "background must be finite");
    const auto w = warnings_of([](Scene& s) { s.cutoff = 1.5; });
    ASSERT_EQ(w.size(), 1u);
    EXPECT_THAT(w[0], ::testing::HasSubstr("cutoff 1.5 > 1"));
}

TEST(Validate, Lights) {
    expect_error([](Scene& s) { s.lights[0].intensity = Color(-1); },
                 "light 0: intensity must be finite and not negative");
    expect_error(
        [](Scene& s) {
            s.lights[0].attenuation = {0, 0, 0};
        },
        "light 0: attenuation coefficients must not all be 0");
    expect_error([](Scene& s) { s.lights[0].attenuation = {1, -0.5, 0}; }, "must be finite and not negative");
    expect_error([](Scene& s) { s.lights[0].samples = 4; }, "samples must be 1 for point and directional lights");
    expect_error(
        [](Scene& s) {
            s.lights[0].kind = LightKind::Directional;
            s.lights[0].direction = {0, -2, 0};
        },
        "direction must be a unit vector");
    expect_error(
        [](Scene& s) {
            s.lights[0].kind = LightKind::Rectangle;
            s.lights[0].edge_u = {1, 0, 0};
            s.lights[0].edge_v = {-3, 0, 0};
        },
        "not parallel");
    expect_error(
        [](Scene& s) {
            s.lights[0].kind = LightKind::Sphere;
            s.lights[0].radius = 1;
            s.lights[0].samples = 0;
        },
        "samples must be in 1..1024");
    expect_error(
        [](Scene& s) {
            s.lights[0].kind = LightKind::Sphere;
            s.lights[0].radius = 0;
        },
        "radius must be > 0");
    const auto w = warnings_of([](Scene& s) { s.lights[0].intensity = Color(0); });
    ASSERT_EQ(w.size(), 1u);
    EXPECT_THAT(w[0], ::testing::HasSubstr("light 0: intensity 0 adds nothing"));
}

TEST(Validate, MaterialsErrorsAndWarnings) {
    expect_error([](Scene& s) { s.materials[0].kd = Color(-0.1); }, "material 0: kd must be finite and not negative");
    expect_error([](Scene& s) { s.materials[0].kr = Color(NAN); }, "kr must be finite");
    expect_error([](Scene& s) { s.materials[0].ns = -1; }, "ns must be >= 0");
    expect_error([](Scene& s) { s.materials[0].kt = 1.01; }, "kt must be in [0, 1]");
    expect_error([](Scene& s) { s.materials[0].ior = 0; }, "ior and ior_outside must be > 0");
    expect_error([](Scene& s) { s.materials[0].texture = 0; }, "texture index 0 out of range");
    EXPECT_THAT(warnings_of([](Scene& s) { s.materials[0].ks = Color(1.5, 0, 0); }),
                ::testing::ElementsAre(::testing::HasSubstr("ks has a channel above 1")));
    EXPECT_THAT(warnings_of([](Scene& s) { s.materials[0].kt = 0.5; }),
                ::testing::ElementsAre(::testing::HasSubstr("kt > 0 without a transparency mode")));
    EXPECT_THAT(warnings_of([](Scene& s) { s.materials[0].transparency = Transparency::Mask; }),
                ::testing::ElementsAre(::testing::HasSubstr("transparent with kt = 0")));
}

TEST(Validate, Textures) {
    expect_error(
        [](Scene& s) {
            s.textures.push_back(Texture{});
            s.textures[0].scale = 0;
        },
        "checker scale must be > 0");
    expect_error(
        [](Scene& s) {
            Texture t;
            t.kind = TextureKind::Image;
            t.width = 2;
            t.height = 2;
            t.texels.assign(11, 0.5f);
            s.textures.push_back(t);
        },
        "texels must hold width*height*3 floats");
}

TEST(Validate, Shapes) {
    expect_error([](Scene& s) { s.spheres[0].radius = 0; }, "sphere 0: radius must be > 0");
    expect_error([](Scene& s) { s.spheres[0].radius = -1; }, "sphere 0: radius must be > 0");
    expect_error([](Scene& s) { s.spheres[0].material = 3; }, "sphere 0: material index 3 out of range");
    expect_error(
        [](Scene& s) {
            s.planes.push_back(Plane{{0, 0, 0}, {0, 2, 0}, {1, 0, 0}, {0, 0, -1}, 0});
        },
        "normal must be a unit vector");
    expect_error(
        [](Scene& s) {
            s.planes.push_back(Plane{{0, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, -1}, 0});
        },
        "u_axis must be a unit vector perpendicular");
    // A plane whose v_axis is not cross(normal, u_axis) (the default plane's is).
    expect_error(
        [](Scene& s) {
            Plane p;
            p.v_axis = {0, 0, 1};
            s.planes.push_back(p);
        },
        "v_axis must be cross(normal, u_axis)");
    EXPECT_TRUE(warnings_of([](Scene& s) { s.planes.push_back(Plane{}); }).empty());
    expect_error(
        [](Scene& s) {
            s.cones.push_back(Cone{{0, 0, 0}, 1, {0, 0, 0}, 1, 0});
        },
        "cone 0: base and apex must differ");
    expect_error([](Scene& s) { s.cones.push_back(Cone{{0, 0, 0}, 0, {0, 1, 0}, 0, 0}); }, "radii must not both be 0");
    expect_error(
        [](Scene& s) {
            s.cones.push_back(Cone{{0, 0, 0}, -1, {0, 1, 0}, 1, 0});
        },
        "radii must be finite and >= 0");
    // Finite in double, infinite in the kernels' float.
    expect_error([](Scene& s) { s.spheres[0].radius = 1e300; }, "sphere 0: radius 1e+300 is beyond float's range");
    expect_error([](Scene& s) { s.spheres[0].centre.y = -1e39; }, "sphere 0: centre -1e+39 is beyond float's range");
    expect_error(
        [](Scene& s) {
            s.cones.push_back(Cone{{0, 0, 0}, 1, {0, 1e39, 0}, 1, 0});
        },
        "cone 0: apex 1e+39 is beyond");
    expect_error(
        [](Scene& s) {
            s.planes.push_back(Plane{{4e38, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}, 0});
        },
        "plane 0: point");
    expect_error([](Scene& s) { s.lights[0].position.x = 1e39; }, "light 0: position 1e+39 is beyond");
    expect_error([](Scene& s) { s.camera.eye.z = 1e39; }, "camera: eye 1e+39 is beyond");
}

Mesh triangle_mesh() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    return m;
}

TEST(Validate, Meshes) {
    expect_error(
        [](Scene& s) {
            Mesh m = triangle_mesh();
            m.triangles[0].z = 3;
            s.meshes.push_back(m);
        },
        "mesh 0: triangle 0: position index 3 out of range (3)");
    expect_error(
        [](Scene& s) {
            Mesh m = triangle_mesh();
            m.normals = {{0, 0, 1}};
            m.triangle_normals = {{0, 0, 1}};
            s.meshes.push_back(m);
        },
        "normal index 1 out of range");
    expect_error(
        [](Scene& s) {
            Mesh m = triangle_mesh();
            m.normals = {{0, 0, 3}};
            m.triangle_normals = {{0, 0, 0}};
            s.meshes.push_back(m);
        },
        "normals must be unit vectors");
    expect_error(
        [](Scene& s) {
            Mesh m = triangle_mesh();
            m.uvs = {{0, 0}};
            m.triangle_uvs = {{0, 0, 0}, {0, 0, 0}};
            s.meshes.push_back(m);
        },
        "triangle_uvs must be empty or match triangles");
    expect_error(
        [](Scene& s) {
            Mesh m = triangle_mesh();
            m.positions[2] = {2, 0, 0};
            s.meshes.push_back(m);
        },
        "triangle 0 is degenerate");
    expect_error(
        [](Scene& s) {
            Mesh m = triangle_mesh();
            m.positions[1].y = INFINITY;
            s.meshes.push_back(m);
        },
        "positions must be finite");
}

// A mesh long enough that validation runs on the host's threads (check_in_order.h: loops of
// 65,536 items or more): triangle t is its own corners 3t..3t+2, a unit right triangle at x = t.
Mesh long_mesh(std::size_t triangles) {
    Mesh m;
    m.name = "strip";
    for (std::size_t t = 0; t < triangles; ++t) {
        const double x = static_cast<double>(t);
        m.positions.push_back({x, 0, 0});
        m.positions.push_back({x + 1, 0, 0});
        m.positions.push_back({x, 1, 0});
        const int c = static_cast<int>(3 * t);
        m.triangles.push_back({c, c + 1, c + 2});
        m.normals.push_back({0, 0, 1});
        m.triangle_normals.push_back({0, 0, 0});
    }
    return m;
}

std::string error_of(const Mesh& m) {
    Scene s = valid();
    s.meshes.push_back(m);
    return test::user_error_of([&] { validate_scene(s); });
}

// Whatever the thread count, the error is the one a single thread reports: the first bad item
// in the mesh's order, of the first rule in validate.cpp's order. The bad items are placed so
// that a later chunk meets its own first (just after the middle, where a second thread's chunk
// starts, and at the very end) while the reported one is near the end of the first chunk.
TEST(Validate, ALongMeshReportsItsFirstBadItem) {
    constexpr std::size_t n = 200000;
    const Mesh good = long_mesh(n);
    {
        Scene s = valid();
        s.meshes.push_back(good);
        validate_scene(s);
        EXPECT_TRUE(s.warnings.empty());
    }
    const auto degenerate = [](Mesh& m, std::size_t t) { m.positions[3 * t + 2] = {static_cast<double>(t) + 2, 0, 0}; };
    {
        Mesh m = good;
        for (std::size_t t : {n / 2 + 1, n - 1, n / 2 - 10, std::size_t{70000}}) degenerate(m, t);
        EXPECT_THAT(error_of(m), ::testing::HasSubstr("mesh 0 (strip): triangle 70000 is degenerate"));
    }
    {
        Mesh m = good;
        for (std::size_t t : {n - 1, n / 2, n / 2 - 3}) m.triangles[t].y = static_cast<int>(3 * n + t);
        m.triangles[n / 2 - 3].x = -1;  // the first corner of the first bad triangle is the one named
        EXPECT_THAT(error_of(m),
                    ::testing::HasSubstr("triangle " + std::to_string(n / 2 - 3) + ": position index -1 out of range"));
    }
    {
        // An earlier rule wins over an earlier item: positions are checked before triangles.
        Mesh m = good;
        degenerate(m, 5);
        m.positions[3 * (n - 2)].z = 1e39;
        m.positions[3 * (n / 2 + 5)].y = NAN;
        EXPECT_THAT(error_of(m), ::testing::HasSubstr("positions must be finite"));
        m.positions[3 * (n / 2 + 5)].y = 0;
        EXPECT_THAT(error_of(m), ::testing::HasSubstr("a position 1e+39 is beyond float's range"));
    }
    {
        Mesh m = good;
        m.normals[n - 1] = {0, 0, 2};
        m.normals[n / 2 + 2] = {0, 2, 0};
        m.triangle_normals[n - 1] = {static_cast<int>(n + 5), 0, 0};
        m.triangle_normals[n / 2 + 1] = {static_cast<int>(n + 1), 0, 0};
        m.triangle_normals[n / 2 - 1] = {0, static_cast<int>(n), 0};
        EXPECT_THAT(error_of(m), ::testing::HasSubstr("normals must be unit vectors"));
        m.normals[n - 1] = m.normals[n / 2 + 2] = {0, 0, 1};
        EXPECT_THAT(error_of(m), ::testing::HasSubstr("triangle " + std::to_string(n / 2 - 1) + ": normal index " +
                                                      std::to_string(n) + " out of range"));
    }
}

// The winding warning's counts are exact sums over every thread's share.
TEST(Validate, ALongMeshCountsEveryFaceAgainstItsNormals) {
    constexpr std::size_t n = 150000;
    Mesh m = long_mesh(n);
    m.normals[0] = {0, 0, -1};
    for (std::size_t t = 0; t < n; ++t)
        if (t % 3 != 0)
            m.triangle_normals[t] = {0, 0, 0};
        else
            m.triangle_normals[t] = {static_cast<int>(t + 1), static_cast<int>(t + 1), static_cast<int>(t + 1)};
    // Faces t % 3 != 0 use normal 0, now against the winding: 100,000 of 150,000.
    Scene s = valid();
    s.meshes.push_back(m);
    validate_scene(s);
    EXPECT_THAT(s.warnings,
                ::testing::ElementsAre(::testing::HasSubstr("against the winding on 100000 of 150000 faces")));
}

TEST(Validate, EmptyOrDarkScenesAreWarnings) {
    Scene s;
    s.source = "code";
    validate_scene(s);
    EXPECT_THAT(s.warnings, ::testing::ElementsAre(::testing::HasSubstr("no objects"),
                                                   ::testing::HasSubstr("no lights and no ambient")));
    validate_scene(s);  // validating twice adds nothing
    EXPECT_EQ(s.warnings.size(), 2u);
}

TEST(SpdProfile, SetsTheSpdTestingProcedure) {
    Scene s = valid();
    s.camera.width = 100;
    s.camera.sampling = PixelSampling::Stratified;
    s.camera.samples_per_axis = 3;
    s.max_depth = 9;
    s.cutoff = 0.05;
    apply_spd_profile(s);
    EXPECT_EQ(s.camera.width, 512);
    EXPECT_EQ(s.camera.height, 512);
    EXPECT_EQ(s.camera.sampling, PixelSampling::SpdCorners);
    EXPECT_EQ(s.camera.samples_per_axis, 1);
    EXPECT_EQ(s.max_depth, 5);
    EXPECT_EQ(s.cutoff, 0.0);
    validate_scene(s);  // still valid
}

}  // namespace
}  // namespace luz
