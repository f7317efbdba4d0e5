// The shadow terminator of a coarse smooth mesh (issue 13 item 3): an icosphere of 80 faces with
// the true sphere's vertex normals, Phong-shaded, lit from the side so that the terminator runs
// down the middle of the view (tests/scenes/hard/terminator-icosphere.json). Without Hanika's fix
// (kernels/geom/terminator.h, reference/terminator.h) a shadow ray from a flat facet whose interpolated normal faces
// the light but whose own plane faces away from it runs into the mesh: the facets' steps cut notches into the lit side
// (docs/terminator-before.png). With it the rays start from the smooth surface.
//
// Measured here, per pixel whose eye ray meets the mesh where the smooth normal faces the light by
// more than kFacing (<N,L>, N the interpolated normal): "notched" where the pixel is nevertheless
// in the mesh's own shadow (nothing else is in the scene). The facet's own shadow ray (the rule
// before the fix, traced by the reference) notches a measurable share of them; the kernels' and
// the reference's images notch none; and the kernels agree with the reference as in every image
// cross-check.
#include "hard_support.h"

#include "util/crosscheck.h"
#include "util/flip_floors.h"

#include "offset.h"  // reference/: the facet's own shadow-ray origin (the rule before the fix)

#include <cstdio>

namespace luz {
namespace {

// <N,L> above which a pixel of the mesh must be lit: any that faces the light, less a margin
// for float's rounding of <N,L> (about 1e-6 here: the kernels may cast no shadow ray where the
// reference casts one, the probe's `terminator`).
constexpr double kFacing = 0.01;

Scene terminator_scene() {
    Scene s = load_scene(LUZ_SOURCE_DIR "/tests/scenes/hard/terminator-icosphere.json");
    s.camera.width = 128;
    s.camera.height = 96;
    validate_scene(s);
    return test::float_exact(s);
}

struct Notches {
    std::size_t facing = 0;   // mesh pixels with <N,L> > kFacing
    std::size_t before = 0;   // of those, shadowed by the facet's own shadow ray (no lift)
    std::size_t kernels = 0;  // of those, dark in the kernels' image
    std::size_t reference = 0;
};

// Dark: under half the diffuse term its <N,L> lights it by, over the ambient term (the light's
// intensity is 1, unattenuated; the material has no highlight).
bool dark(const Image& image, int x, int y, const Scene& s, double n_dot_l) {
    const Material& m = s.materials[0];
    return image.pixel(x, y)[0] < m.ka.r * s.ambient.r + 0.5 * m.kd.r * n_dot_l;
}

Notches count_notches(const Scene& scene, const Image& kernel, const Image& reference) {
    const ref::Renderer<double> r(scene);
    const glm::dvec3 light = scene.lights.at(0).position;
    Notches n;
    for (int y = 0; y < scene.camera.height; ++y) {
        for (int x = 0; x < scene.camera.width; ++x) {
            const ref::Ray<double> ray = r.camera_ray(x + 0.5, y + 0.5);
            const auto hit = r.intersect(ray, x, y);
            if (!hit) continue;
            const double side = glm::dot(ray.direction, hit->geometric_normal) > 0 ? -1.0 : 1.0;
            const glm::dvec3 l = glm::normalize(light - hit->point);
            const double n_dot_l = glm::dot(side * hit->shading_normal, l);
            if (n_dot_l <= kFacing) continue;
            ++n.facing;
            const glm::dvec3 facet_origin = ref::offset_origin(hit->point, hit->error, hit->geometric_normal, l);
            n.before += r.shadow_transmission(facet_origin, light, false, x, y, nullptr).r == 0.0;
            n.kernels += dark(kernel, x, y, scene, n_dot_l);
            n.reference += dark(reference, x, y, scene, n_dot_l);
        }
    }
    return n;
}

TEST(ShadowTerminator, CoarseSmoothMeshHasNoNotches) {
    const Scene scene = terminator_scene();
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    const Notches n = count_notches(scene, x.kernel, x.reference);
    std::printf(
        "terminator: %zu mesh pixels with <N,L> > %.2f; notched by the facets' own shadow rays: %zu; in the kernels' "
        "image: %zu; in the reference's: %zu\n",
        n.facing, kFacing, n.before, n.kernels, n.reference);
    // The scene shows the defect: without the lift, a visible share of the lit side is notched
    // (measured: 195 of 2,823 pixels; 47 of them above <N,L> = 0.1, none above 0.25).
    EXPECT_GT(n.facing, 2000u) << "the test needs mesh pixels facing the light";
    EXPECT_GT(n.before, n.facing / 20) << "the facets' own shadow rays should notch this mesh";
    // With it, none in either engine.
    EXPECT_EQ(n.kernels, 0u);
    EXPECT_EQ(n.reference, 0u);

    // The kernels lift their shadow rays as the reference does: the image cross-check's rules.
    EXPECT_TRUE(x.unexplained_pixels.empty()) << test::format_unexplained(x.unexplained_pixels);
    EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels))
        << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
    EXPECT_GE(x.metrics.psnr, 60.0) << x.metrics.summary();
    EXPECT_EQ(test::non_finite_values(x.kernel), 0u);
    std::printf("terminator: kernels vs reference %s; %zu over 1/255, %zu fragile\n", x.metrics.summary().c_str(),
                x.over, x.fragile_pixels);
}

}  // namespace
}  // namespace luz
