// Flat, Gouraud and Phong shading of a triangle with vertex normals (docs/model.md "Shading
// polygonal surfaces"): Gouraud evaluates the model at the three vertices and interpolates the
// colours, so it misses a highlight inside the face that Phong (interpolated normals, the model
// at the hit) shows; with equal normals and a light at infinity all three agree.
#include "builders.h"

#include <cmath>

namespace luz {
namespace {

// An equilateral triangle in y = 0 about the origin whose vertex normals lean outwards like a
// dome's, 45° off +y: the interpolated normal at the centroid is +y.
struct Dome {
    glm::dvec3 p[3];
    glm::dvec3 n[3];
    Dome() {
        for (int k = 0; k < 3; ++k) {
            const double a = test::radians(90.0 + 120.0 * k);
            const glm::dvec3 out(std::cos(a), 0, -std::sin(a));  // counter-clockwise seen from +y
            p[k] = 2.5 * out;
            n[k] = glm::normalize(out + glm::dvec3(0, 1, 0));
        }
    }
};

const glm::dvec3 light_pos(0, 4, 0), eye(0, 4, 0);  // over the centroid

Scene dome_scene(MeshShading shading, double ns, Color ks = Color(1.0)) {
    const Dome d;
    Scene s;
    Material m = test::plain(Color(0.1), Color(0.6), ks, ns);
    m.shading = shading;
    s.materials = {m};
    Mesh mesh = test::triangle_mesh(d.p[0], d.p[1], d.p[2], 0);
    mesh.normals = {d.n[0], d.n[1], d.n[2]};
    mesh.triangle_normals = {{0, 1, 2}};
    s.meshes = {mesh};
    s.ambient = Color(1.0);
    s.lights = {test::point_light(light_pos, Color(1.0))};
    return s;
}

// The seed's lighting model at one point, written out independently (one white point light,
// Ka = 0.1, Kd = 0.6, Ks = ks, Phong). `side` is -1 where the ray meets the back of the face:
// the geometric side turns every normal (scene.h).
double model(glm::dvec3 p, glm::dvec3 n, glm::dvec3 v, double ns, double ks, glm::dvec3 light = light_pos,
             double side = 1.0) {
    n *= side;
    const glm::dvec3 l = glm::normalize(light - p);
    const double nl = glm::dot(n, l);
    if (nl <= 0) return 0.1;
    const glm::dvec3 r = 2.0 * nl * n - l;
    return 0.1 + 0.6 * nl + ks * std::pow(std::max(0.0, glm::dot(r, v)), ns);
}

double shade_at(const Scene& s, glm::dvec3 target, ref::RayCounts* counts = nullptr, glm::dvec3 from = eye) {
    ref::Renderer<double> r(s);
    const ref::Ray<double> ray = test::ray_towards(target, from);
    const auto hit = r.intersect(ray, 0, 0);
    EXPECT_TRUE(hit);
    if (!hit) return -1;
    return r.shade_local(ray, *hit, 0, 0, counts).r;
}

class GouraudPhong : public testing::TestWithParam<double> {};

TEST_P(GouraudPhong, GouraudInterpolatesTheVertexColoursPhongTheNormals) {
    const double ns = GetParam();
    const Dome d;
    double vertex[3];
    int lit_vertices = 0;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 v = glm::normalize(eye - d.p[k]);  // Gouraud: V from the vertex to the eye
        ASSERT_GT(glm::dot(d.n[k], v), 0.0);                // this eye sees the normals' side
        vertex[k] = model(d.p[k], d.n[k], v, ns, 1.0);
        lit_vertices += glm::dot(d.n[k], glm::normalize(light_pos - d.p[k])) > 0;
    }
    ASSERT_EQ(lit_vertices, 3);
    for (const glm::dvec3 w : {glm::dvec3(1, 1, 1) / 3.0, glm::dvec3(0.6, 0.3, 0.1), glm::dvec3(0.05, 0.05, 0.9)}) {
        const glm::dvec3 target = w.x * d.p[0] + w.y * d.p[1] + w.z * d.p[2];
        ref::RayCounts counts;
        const double gouraud = shade_at(dome_scene(MeshShading::Gouraud, ns), target, &counts);
        EXPECT_NEAR(gouraud, w.x * vertex[0] + w.y * vertex[1] + w.z * vertex[2], 1e-12);
        EXPECT_EQ(counts.shadow, 3u);  // scene.h: a Gouraud hit casts its three vertices' rays

        const glm::dvec3 n = glm::normalize(w.x * d.n[0] + w.y * d.n[1] + w.z * d.n[2]);
        counts = {};
        const double phong = shade_at(dome_scene(MeshShading::Phong, ns), target, &counts);
        EXPECT_NEAR(phong, model(target, n, glm::normalize(eye - target), ns, 1.0), 1e-12);
        EXPECT_EQ(counts.shadow, 1u);

        const double flat = shade_at(dome_scene(MeshShading::Flat, ns), target);
        EXPECT_NEAR(flat, model(target, {0, 1, 0}, glm::normalize(eye - target), ns, 1.0), 1e-12);
    }
}

TEST_P(GouraudPhong, GouraudMissesTheHighlightInsideTheFace) {
    // At the centroid the interpolated normal is +y with the viewer and the light straight above:
    // Phong shows the full highlight Ks·Il. Gouraud mixes the vertex colours, whose normals are
    // tilted away from the mirror direction, so inside the face it never exceeds the brightest
    // vertex and the highlight is lost.
    const double ns = GetParam();
    const Dome d;
    double brightest_vertex = 0;
    for (int k = 0; k < 3; ++k)
        brightest_vertex = std::max(brightest_vertex, model(d.p[k], d.n[k], glm::normalize(eye - d.p[k]), ns, 1.0));
    const Scene gouraud = dome_scene(MeshShading::Gouraud, ns), phong = dome_scene(MeshShading::Phong, ns);
    const glm::dvec3 centroid(0.0);
    EXPECT_NEAR(shade_at(phong, centroid), 0.1 + 0.6 + 1.0, 1e-12);
    double brightest_gouraud = 0;
    for (double a = 0.0; a <= 0.9; a += 0.1)
        for (double b = 0.0; a + b <= 0.9; b += 0.1) {
            const glm::dvec3 target = (1 - a - b) * centroid + a * d.p[1] + b * d.p[2];
            brightest_gouraud = std::max(brightest_gouraud, shade_at(gouraud, target));
        }
    EXPECT_LE(brightest_gouraud, brightest_vertex + 1e-12);
    EXPECT_LT(brightest_gouraud, shade_at(phong, centroid) - 0.5);
}

INSTANTIATE_TEST_SUITE_P(Exponents, GouraudPhong, testing::Values(10.0, 50.0, 200.0));

TEST(GouraudPhong, AllAgreeWithEqualNormalsAndALightAtInfinity) {
    // Lambert only, every vertex normal the face normal, a directional light: <N,L> is the same
    // everywhere, so the three models give one colour.
    for (MeshShading shading : {MeshShading::Flat, MeshShading::Gouraud, MeshShading::Phong}) {
        Scene s = dome_scene(shading, 1.0, Color(0.0));
        s.meshes[0].normals = {glm::dvec3(0, 1, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 1, 0)};
        s.lights = {test::directional_light({-1, -2, 0.5}, Color(1.0))};
        const double want = 0.1 + 0.6 * glm::dot(glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, 2, -0.5)));
        EXPECT_NEAR(shade_at(s, {0.3, 0, 0.2}), want, 1e-14);
    }
}

TEST(GouraudPhong, TheGeometricSideTurnsEveryNormal) {
    // Seen and lit from below. With the winding counter-clockwise from above, the ray meets the
    // back of the face, so the face normal and all vertex normals (pointing up) are turned down,
    // towards the viewer, and the face is lit. With the winding reversed (clockwise around the
    // normals, as exporters often write) the face normal is first turned to the vertex normals'
    // side (pbrt's rule, scene.h), so the same: lit, not ambient only as when the winding decided.
    // The vertex normals never turn alone: the side is still one for all of them.
    const Dome d;
    const glm::dvec3 target = 0.5 * d.p[0] + 0.3 * d.p[1] + 0.2 * d.p[2];
    const glm::dvec3 below_eye(0, -4, 0), below_light(0, -4, 0);
    double vertex[3];
    for (int k = 0; k < 3; ++k)
        vertex[k] = model(d.p[k], d.n[k], glm::normalize(below_eye - d.p[k]), 20.0, 1.0, below_light, -1.0);
    const glm::dvec3 n = glm::normalize(0.5 * d.n[0] + 0.3 * d.n[1] + 0.2 * d.n[2]);
    const double phong_want = model(target, n, glm::normalize(below_eye - target), 20.0, 1.0, below_light, -1.0);
    EXPECT_GT(phong_want, 0.1 + 0.3);  // really lit from below, not just ambient
    for (bool reversed : {false, true}) {
        for (MeshShading shading : {MeshShading::Gouraud, MeshShading::Phong}) {
            Scene s = dome_scene(shading, 20.0);
            s.lights[0].position = below_light;
            if (reversed) {
                s.meshes[0].triangles = {{0, 2, 1}};
                s.meshes[0].triangle_normals = {{0, 2, 1}};
            }
            double want =
                shading == MeshShading::Phong ? phong_want : 0.5 * vertex[0] + 0.3 * vertex[1] + 0.2 * vertex[2];
            EXPECT_NEAR(shade_at(s, target, nullptr, below_eye), want, 1e-12) << "reversed " << reversed;
        }
    }
}

TEST(GouraudPhong, AVertexNormalFacingAwayFromTheEyeIsNotTurnedOnItsOwn) {
    // With the eye low and to one side, vertex 0's normal faces away from it while the eye sees
    // the front of the face: the vertex normal keeps its direction (the geometric side decides),
    // whichever point of the face the ray hits.
    const Dome d;
    const glm::dvec3 low_eye(0, 1.5, 3);
    ASSERT_LT(glm::dot(d.n[0], glm::normalize(low_eye - d.p[0])), 0.0);
    ASSERT_GT(glm::dot(d.n[1], glm::normalize(low_eye - d.p[1])), 0.0);
    ASSERT_GT(glm::dot(d.n[2], glm::normalize(low_eye - d.p[2])), 0.0);
    double vertex[3];
    for (int k = 0; k < 3; ++k) vertex[k] = model(d.p[k], d.n[k], glm::normalize(low_eye - d.p[k]), 20.0, 1.0);
    for (const glm::dvec3 w : {glm::dvec3(1, 1, 1) / 3.0, glm::dvec3(0.8, 0.1, 0.1), glm::dvec3(0.1, 0.1, 0.8)}) {
        const glm::dvec3 target = w.x * d.p[0] + w.y * d.p[1] + w.z * d.p[2];
        EXPECT_NEAR(shade_at(dome_scene(MeshShading::Gouraud, 20.0), target, nullptr, low_eye),
                    w.x * vertex[0] + w.y * vertex[1] + w.z * vertex[2], 1e-12);
    }
}

}  // namespace
}  // namespace luz
