// The shadow terminator of a coarse smooth mesh (scenes/figures/terminator.json: a sphere of 10
// segments and 6 rings with the true sphere's vertex normals, lit from the side). Without
// Hanika's fix (kernels/geom/terminator.h, reference/terminator.h) the facets near the
// terminator shadow each other where the interpolated normal faces the light: the notched edge
// of docs/terminator.png. With it, no point whose shading normal faces the light clearly is in
// the mesh's own shadow, on the reference; and the kernels render what the reference does.
#include "hard_support.h"

#include "util/crosscheck.h"
#include "util/flip_floors.h"

namespace luz {
namespace {

Scene terminator_scene() {
    Scene s = load_scene(test::source_path("scenes/figures/terminator.json"));
    s.camera.width = 160;
    s.camera.height = 120;
    validate_scene(s);
    return test::float_exact(s);
}

// Every pixel whose eye ray meets the mesh where <N,L> > 0.2 (N the interpolated normal, turned
// to the viewer) is lit: nothing but the mesh itself could shadow it there (the light is to the
// side, the floor below), and the facets bulge below the smooth surface by far less than the
// shadow ray climbs at that angle once it starts from the smooth surface.
TEST(ShadowTerminator, NoSelfShadowWhereTheNormalFacesTheLight) {
    const Scene scene = terminator_scene();
    const ref::Renderer<double> r(scene);
    const glm::dvec3 light = scene.lights.at(0).position;
    const Material& m = scene.materials.at(static_cast<std::size_t>(scene.meshes.at(0).material));
    const double ambient_only = m.ka.r * scene.ambient.r;
    std::size_t facing = 0, shadowed = 0;
    for (int y = 0; y < scene.camera.height; ++y) {
        for (int x = 0; x < scene.camera.width; ++x) {
            const ref::Ray<double> ray = r.camera_ray(x + 0.5, y + 0.5);
            const auto hit = r.intersect(ray, x, y);
            if (!hit || hit->kind != ref::Kind::Triangle) continue;
            const double side = glm::dot(ray.direction, hit->geometric_normal) > 0 ? -1.0 : 1.0;
            const glm::dvec3 n = side * hit->shading_normal, l = glm::normalize(light - hit->point);
            if (glm::dot(n, l) <= 0.2) continue;
            ++facing;
            // lit: at least the diffuse term of <N,L> = 0.2 above the ambient term
            shadowed += r.shade_local(ray, *hit, x, y, nullptr).r < ambient_only + 0.5 * m.kd.r * 0.2;
        }
    }
    EXPECT_GT(facing, 1000u) << "the test needs mesh pixels facing the light";
    EXPECT_EQ(shadowed, 0u) << shadowed << " of " << facing << " mesh pixels facing the light are in the mesh's own shadow";
    std::printf("%zu mesh pixels with <N,L> > 0.2, %zu of them self-shadowed\n", facing, shadowed);
}

// The kernels lift their shadow rays as the reference does: the image cross-check's rules.
TEST(ShadowTerminator, KernelsAgreeWithTheReference) {
    const Scene scene = terminator_scene();
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    EXPECT_TRUE(x.unexplained_pixels.empty()) << x.unexplained_pixels.size() << " unexplained, first "
                                              << (x.unexplained_pixels.empty() ? "" : x.unexplained_pixels[0].what);
    EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels)) << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
    EXPECT_EQ(test::non_finite_values(x.kernel), 0u);
    std::printf("terminator scene: %s; %zu over 1/255, %zu fragile\n", x.metrics.summary().c_str(), x.over, x.fragile_pixels);
}

}  // namespace
}  // namespace luz
