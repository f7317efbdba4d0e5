// The NFF reader: the SPD conventions (spd/README.md) and every bad-input class with its line.
#include "scene/load.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace luz {
namespace {

const char* kView =
    "v\n"
    "from 0 0 5\n"
    "at 0 0 0\n"
    "up 0 1 0\n"
    "angle 45\n"
    "hither 1\n"
    "resolution 64 48\n";

Scene nff(const std::string& body) { return parse_nff_scene(std::string(kView) + body, "t.nff"); }

TEST(Nff, ViewBecomesTheCamera) {
    const Scene s = parse_nff_scene(
        "v from 1 2 3 at 0 0 0 up 0 0 2 angle 30 hither 0.1 resolution 640 480\n"
        "f 1 1 1 1 0 1 0 0\ns 0 0 0 1\n",
        "t.nff");
    EXPECT_EQ(s.camera.eye, dvec3(1, 2, 3));
    EXPECT_EQ(s.camera.look_at, dvec3(0, 0, 0));
    EXPECT_EQ(s.camera.up, dvec3(0, 0, 1));  // normalised
    EXPECT_EQ(s.camera.fov_y_deg, 30.0);
    EXPECT_EQ(s.camera.width, 640);
    EXPECT_EQ(s.camera.height, 480);
    EXPECT_EQ(s.camera.sampling, PixelSampling::Centre);
}

TEST(Nff, MaterialFollowsTheSpdMapping) {
    const Scene s = nff("f 0.5 0.25 1 0.8 0.3 12.5 0 0\ns 0 0 0 1\n");
    ASSERT_EQ(s.materials.size(), 1u);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.kd, Color(0.4, 0.2, 0.8));  // colour·Kd
    EXPECT_EQ(m.ka, m.kd);                  // the same as the diffuse colour
    EXPECT_EQ(m.ks, Color(0.3));            // Ks weighs the highlight...
    EXPECT_EQ(m.kr, Color(0.3));            // ...and the mirror ray
    EXPECT_EQ(m.ns, 12.5);
    EXPECT_EQ(m.specular, SpecularModel::Phong);
    EXPECT_EQ(m.combine, CombineRule::Spd);
    EXPECT_EQ(m.transparency, Transparency::None);
    EXPECT_EQ(m.kt, 0.0);
}

TEST(Nff, TransmittanceMakesARefractiveMaterial) {
    const Scene s = nff("f 1 1 1 0.1 0.2 30 0.7 1.33\ns 0 0 0 1\n");
    const Material& m = s.materials[0];
    EXPECT_EQ(m.transparency, Transparency::Refractive);
    EXPECT_EQ(m.kt, 0.7);
    EXPECT_EQ(m.ior, 1.33);
}

TEST(Nff, IdenticalMaterialsAreShared) {
    const Scene s = nff("f 1 0 0 1 0 1 0 0\ns 0 0 0 1\nf 0 1 0 1 0 1 0 0\ns 3 0 0 1\nf 1 0 0 1 0 1 0 0\ns 6 0 0 1\n");
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.spheres[0].material, s.spheres[2].material);
    EXPECT_NE(s.spheres[0].material, s.spheres[1].material);
}

TEST(Nff, LightsWithoutColourShareTheSpdLevel) {
    const Scene s = nff("l 1 2 3\nl 4 5 6\nl 7 8 9\nf 1 1 1 1 0 1 0 0\ns 0 0 0 1\n");
    ASSERT_EQ(s.lights.size(), 3u);
    const double level = std::sqrt(3.0) / 6.0;
    for (const Light& l : s.lights) {
        EXPECT_EQ(l.kind, LightKind::Point);
        EXPECT_DOUBLE_EQ(l.intensity.r, level);
        EXPECT_DOUBLE_EQ(l.intensity.b, level);
    }
    EXPECT_DOUBLE_EQ(s.ambient.g, level);
    EXPECT_EQ(s.lights[1].position, dvec3(4, 5, 6));
}

TEST(Nff, OptionalLightColourIsUsed) {
    const Scene s = nff("l 1 2 3 0.5 0.25 0.125\nl 4 5 6\nf 1 1 1 1 0 1 0 0\ns 0 0 0 1\n");
    EXPECT_EQ(s.lights[0].intensity, Color(0.5, 0.25, 0.125));
    EXPECT_DOUBLE_EQ(s.lights[1].intensity.r, std::sqrt(2.0) / 4.0);
}

TEST(Nff, BackgroundAndSpheres) {
    const Scene s = nff("b 0.1 0.2 0.3\nf 1 1 1 1 0 1 0 0\ns 1 2 3 0.5\n");
    EXPECT_EQ(s.background, Color(0.1, 0.2, 0.3));
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_EQ(s.spheres[0].centre, dvec3(1, 2, 3));
    EXPECT_EQ(s.spheres[0].radius, 0.5);
}

TEST(Nff, ConeOnOneLineOrThree) {
    const Scene one = nff("f 1 1 1 1 0 1 0 0\nc 0 0 0 1 0 2 0 0.5\n");
    const Scene three = nff("f 1 1 1 1 0 1 0 0\nc\n0 0 0 1\n0 2 0 0.5\n");
    for (const Scene* s : {&one, &three}) {
        ASSERT_EQ(s->cones.size(), 1u);
        EXPECT_EQ(s->cones[0].base, dvec3(0, 0, 0));
        EXPECT_EQ(s->cones[0].base_radius, 1.0);
        EXPECT_EQ(s->cones[0].apex, dvec3(0, 2, 0));
        EXPECT_EQ(s->cones[0].apex_radius, 0.5);
    }
}

TEST(Nff, CommentsAnywhere) {
    const Scene s = nff("# a comment line\nf 1 1 1 1 0 1 0 0 # trailing\ns 0 0 0 # inside a statement\n 1\n");
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_EQ(s.spheres[0].radius, 1.0);
}

TEST(Nff, PolygonsOfOneMaterialShareAMeshPatchesAnother) {
    const Scene s =
        nff("f 1 1 1 1 0 1 0 0\n"
            "p 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
            "p 3\n2 0 0\n3 0 0\n3 1 0\n"
            "pp 3\n0 0 1 0 0 1\n1 0 1 0 0 1\n1 1 1 0 0 1\n");
    ASSERT_EQ(s.meshes.size(), 2u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 3u);  // quad (2) + triangle (1)
    EXPECT_TRUE(s.meshes[0].triangle_normals.empty());
    EXPECT_EQ(s.meshes[1].triangles.size(), 1u);
    ASSERT_EQ(s.meshes[1].triangle_normals.size(), 1u);
    EXPECT_EQ(s.meshes[1].normals[0], dvec3(0, 0, 1));
}

TEST(Nff, ConcavePolygonIsEarClipped) {
    // An L shape: a fan from vertex 0 would cover the notch.
    const Scene s = nff("f 1 1 1 1 0 1 0 0\np 6\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n");
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 4u);
    double area = 0.0;
    for (const auto& t : m.triangles) {
        const dvec3 n = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
        EXPECT_GT(n.z, 0.0);  // wound like the polygon
        area += 0.5 * n.z;
    }
    EXPECT_DOUBLE_EQ(area, 3.0);
}

TEST(Nff, PatchNormalsAreNormalised) {
    const Scene s = nff("f 1 1 1 1 0 1 0 0\npp 3\n0 0 0 0 0 2\n1 0 0 0 0 3\n0 1 0 0 0.6 0.8\n");
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.normals.size(), 3u);
    EXPECT_EQ(m.normals[0], dvec3(0, 0, 1));
    EXPECT_NEAR(glm::length(m.normals[2]), 1.0, 1e-15);
}

TEST(Nff, HugeAndTinyNormalsAreNormalisedWithoutOverflow) {
    const Scene s = nff("f 1 1 1 1 0 1 0 0\npp 3\n0 0 0 0 0 1e200\n1 0 0 0 0 1e-200\n0 1 0 0 0 1\nl 0 0 1\n");
    EXPECT_EQ(s.meshes[0].normals[0], dvec3(0, 0, 1));
    EXPECT_EQ(s.meshes[0].normals[1], dvec3(0, 0, 1));
    EXPECT_TRUE(s.warnings.empty());
}

TEST(Nff, ZeroLengthPatchNormalFallsBackToTheFaceNormalWithOneWarning) {
    const Scene s =
        nff("f 1 1 1 1 0 1 0 0\n"
            "pp 3\n0 0 0 0 0 0\n1 0 0 0 0 1\n0 1 0 0 0 1\n"
            "pp 3\n0 0 1 0 0 1\n1 0 1 0 0 0\n0 1 1 0 0 1\n"
            "pp 3\n5 0 1 0 0 1\n6 0 1 0 0 1\n5 1 1 0 0 1\n");
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 3u);
    for (int t = 0; t < 2; ++t) {
        const glm::ivec3 tn = m.triangle_normals[static_cast<std::size_t>(t)];
        EXPECT_EQ(tn.x, tn.y);  // one normal for the whole triangle: flat
        EXPECT_EQ(tn.y, tn.z);
        EXPECT_EQ(m.normals[static_cast<std::size_t>(tn.x)], dvec3(0, 0, 1));
    }
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_THAT(s.warnings[0], ::testing::StartsWith("t.nff:9: 2 patch triangle(s) with a zero-length vertex normal"));
}

TEST(Nff, DegeneratePolygonIsSkippedCountedAndWarnedOnce) {
    const Scene s =
        nff("f 1 1 1 1 0 1 0 0\n"
            "p 3\n0 0 0\n1 0 0\n2 0 0\n"
            "p 3\n0 0 0\n0 0 0\n0 0 0\n"
            "p 3\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_EQ(s.triangle_count(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_THAT(s.warnings[0], ::testing::StartsWith("t.nff:9: skipped 2 degenerate polygon(s)"));
}

TEST(Nff, HitherIsIgnoredButMustBeANumber) {
    const Scene a = parse_nff_scene(
        "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1 resolution 8 8 f 1 1 1 1 0 1 0 0 s 0 0 0 1", "a.nff");
    const Scene b = parse_nff_scene(
        "v from 0 0 5 at 0 0 0 up 0 1 0 angle 45 hither 1000 resolution 8 8 f 1 1 1 1 0 1 0 0 s 0 0 0 1", "b.nff");
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.spheres.size(), b.spheres.size());
    EXPECT_USER_ERROR(parse_nff_scene("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither x\n", "c.nff"),
                      "c.nff:6: ", "not a number");
}

TEST(Nff, CrlfAndLoneCrCountAsLineEnds) {
    EXPECT_USER_ERROR(parse_nff_scene("v\r\nfrom 0 0 5\r\nat 0 0 0\r\nup 0 1 0\r\nangle 45\r\nbogus\r\n", "crlf.nff"),
                      "crlf.nff:6: ", "unknown keyword 'bogus'");
    EXPECT_USER_ERROR(parse_nff_scene("v\rfrom 0 0 5\rbogus\r", "cr.nff"), "cr.nff:3: ", "unknown keyword");
}

// ---- bad input: one test per class, each naming the file and the line --------------------

TEST(NffBadInput, UnknownKeyword) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\nsphere 0 0 0 1\n"), "t.nff:9: ", "unknown keyword 'sphere'");
}

TEST(NffBadInput, TooFewNumbers) {
    // The sphere lacks its radius: the next keyword is where a number should be.
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0 0\ns 1 1 1 1\n"), "t.nff:10: ", "s: radius: 's' is not a number");
}

TEST(NffBadInput, TooManyNumbers) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0 0 1 5\n"),
                      "t.nff:9: ", "a number '5' where a keyword was expected");
}

TEST(NffBadInput, NonNumber) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 zero 0 1\n"), "t.nff:9: ", "'zero' is not a number");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0x10 0 1\n"), "t.nff:9: ", "'0x10' is not a number");
}

TEST(NffBadInput, NanAndInf) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 nan 0 1\n"), "t.nff:9: ", "'nan' is not finite");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0 -inf 1\n"), "t.nff:9: ", "'-inf' is not finite");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0 0 1e999\n"), "t.nff:9: ", "'1e999' is not finite");
}

TEST(NffBadInput, NumbersBeyondFloatsRange) {
    EXPECT_USER_ERROR(
        nff("f 1 1 1 1 0 1 0 0\ns 0 0 0 1e300\n"), "t.nff:9: ",
        "s: radius: '1e300' is beyond float's range (magnitude at most 3.4e38), in which the kernels compute");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 3\n0 0 0\n1e39 0 0\n0 1 0\n"),
                      "t.nff:11: ", "'1e39' is beyond float's range");
}

TEST(Nff, AUtf8ByteOrderMarkIsSkipped) {
    const Scene s = parse_nff_scene("\xEF\xBB\xBF" + std::string(kView) + "f 1 1 1 1 0 1 0 0\ns 0 0 0 1\n", "t.nff");
    EXPECT_EQ(s.spheres.size(), 1u);
}

TEST(NffBadInput, ZeroOrNegativeRadius) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0 0 0\n"), "t.nff:9: ", "radius must be > 0");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0 0 -2\n"), "t.nff:9: ", "negative radii are not supported");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\nc 0 0 0 -1 0 1 0 1\n"), "t.nff:9: ", "radii must not be negative");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\nc 0 0 0 0 0 1 0 0\n"), "t.nff:9: ", "must not both be 0");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\nc 0 1 0 1 0 1 0 1\n"), "t.nff:9: ", "base and apex must differ");
}

TEST(NffBadInput, ZeroLengthOrParallelCameraVectors) {
    EXPECT_USER_ERROR(parse_nff_scene("v\nfrom 0 0 5\nat 0 0 0\nup 0 0 0\nangle 45\n", "u.nff"),
                      "u.nff:4: ", "must not be zero");
    EXPECT_USER_ERROR(
        parse_nff_scene("v\nfrom 0 0 5\nat 0 0 0\nup 0 0 -3\nangle 45\nhither 1\nresolution 8 8\n", "p.nff"),
        "p.nff:4: ", "parallel to the view direction");
    EXPECT_USER_ERROR(
        parse_nff_scene("v\nfrom 1 1 1\nat 1 1 1\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\n", "e.nff"),
        "e.nff:3: ", "must differ from the eye");
}

TEST(NffBadInput, FieldOfViewOutsideTheOpenInterval) {
    for (const char* a : {"0", "180", "-10", "200"}) {
        EXPECT_USER_ERROR(parse_nff_scene(std::string("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle ") + a + "\n", "a.nff"),
                          "a.nff:5: ", "must be in (0, 180)");
    }
}

TEST(NffBadInput, CoefficientsOutOfRange) {
    EXPECT_USER_ERROR(nff("f 1 1 1 -0.5 0 1 0 0\n"), "t.nff:8: ", "Kd and Ks must not be negative");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 1.5 1.5\n"), "t.nff:8: ", "T must be in [0, 1]");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 -3 0 0\n"), "t.nff:8: ", "Shine must not be negative");
    EXPECT_USER_ERROR(nff("f 1 -1 1 1 0 1 0 0\n"), "t.nff:8: ", "colour must not be negative");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0.5 0\n"), "t.nff:8: ", "needs an index of refraction > 0");
    // Kd·colour above 1 renders (more light out than in): a warning, not an error.
    const Scene s = nff("f 1 1 1 2 0 1 0 0\ns 0 0 0 1\n");
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_THAT(s.warnings[0], ::testing::HasSubstr("above 1"));
}

TEST(NffBadInput, PolygonVertexCountDoesNotMatch) {
    // "p 4" with three vertices: the fourth vertex's first number is the next keyword.
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 4\n0 0 0\n1 0 0\n1 1 0\ns 0 0 0 1\n"),
                      "t.nff:13: ", "p: vertex: 's' is not a number");
    // "p 3" with four: the extra vertex's numbers are where a keyword should be.
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 3\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"),
                      "t.nff:13: ", "where a keyword was expected");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 2\n0 0 0\n1 0 0\n"), "t.nff:9: ", "at least 3 vertices");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np four\n"), "t.nff:9: ", "expected the vertex count, got 'four'");
}

TEST(NffBadInput, AbsurdCountIsRefusedBeforeAllocating) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 1000000000000\n0 0 0\n"), "t.nff:9: ", "at most 1024 are supported");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\npp 900\n0 0 0 0 0 1\n"), "t.nff:9: ", "too short to hold them");
}

TEST(NffBadInput, NonPlanarPolygon) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 4\n0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n"), "t.nff:9: ", "is not planar");
}

TEST(NffBadInput, TruncatedFile) {
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\ns 0 0"), "t.nff:9: ", "the file ends where");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 3\n0.0 0.0 0.0\n1.0 0.0 0.0\n1.0"),
                      "t.nff:12: ", "the file ends where vertex was expected");
    EXPECT_USER_ERROR(nff("f 1 1 1 1 0 1 0 0\np 3\n0 0 0\n1 0 0\n1"),
                      "t.nff:9: ", "too short to hold them (truncated?)");
}

TEST(NffBadInput, MissingOrRepeatedView) {
    EXPECT_USER_ERROR(parse_nff_scene("f 1 1 1 1 0 1 0 0\ns 0 0 0 1\n", "nv.nff"), "nv.nff:2: ", "no view (v)");
    EXPECT_USER_ERROR(parse_nff_scene("v\nfrom 0 0 5\nat 0 0 0\nangle 45\n", "na.nff"),
                      "na.nff:1: ", "the view lacks 'up'");
    EXPECT_USER_ERROR(nff("v\n"), "t.nff:8: ", "a second view");
    EXPECT_USER_ERROR(parse_nff_scene("from 0 0 5\n", "f.nff"), "f.nff:1: ", "outside a view");
}

TEST(NffBadInput, ResolutionOutOfRange) {
    EXPECT_USER_ERROR(
        parse_nff_scene("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 100000 8\n", "r.nff"),
        "r.nff:7: ", "width must be an integer in 1..16384");
    EXPECT_USER_ERROR(
        parse_nff_scene("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 0.5\n", "r.nff"),
        "r.nff:7: ", "height must be an integer");
}

TEST(NffBadInput, EmptyFileHasNoView) {
    EXPECT_USER_ERROR(parse_nff_scene("", "empty.nff"), "empty.nff:1: ", "no view");
}

}  // namespace
}  // namespace luz
