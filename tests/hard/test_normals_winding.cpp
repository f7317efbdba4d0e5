// Meshes from the wild whose vertex normals disagree with their winding (issue 13): clockwise
// faces around outward normals, or counter-clockwise faces around inward normals, both common in
// exported files. Both engines trust the normals over the winding (scene.h, pbrt's rule: the face
// normal is turned to the shading normal's side before the two-sided flip), so each renders as
// the consistent mesh does, on the kernels and on the reference, and loading warns once, naming
// the file. Before the rule the geometric side turned the shading normals away from the light:
// ambient only.
#include "../crosscheck/stage_scenes.h"
#include "hard_support.h"

#include "util/crosscheck.h"
#include "util/flip_floors.h"

#include <algorithm>

namespace luz {
namespace {

enum class Winding { Consistent, ClockwiseOutwardNormals, CounterClockwiseInwardNormals };

struct Case {
    const char* name;
    Winding winding;
    MeshShading shading;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// A smooth icosphere (outward normals, counter-clockwise seen from outside) on a floor, lit from
// the upper left; its terminator, its shadow and its highlight all in view.
Scene sphere_mesh_scene(Winding winding, MeshShading shading) {
    Scene s;
    s.source = "winding.obj";
    Material floor = test::diffuse(Color(0.6));
    Material m = test::diffuse(Color(0.7, 0.4, 0.3));
    m.ks = Color(0.4);
    m.ns = 30;
    m.shading = shading;
    s.materials = {floor, m};
    s.planes.push_back(test::make_plane({0, 0, 0}, {0, 1, 0}, 0));
    Mesh mesh = test::icosphere({0, 1, 0}, 1, 2);
    mesh.material = 1;
    if (winding == Winding::ClockwiseOutwardNormals) {
        for (glm::ivec3& t : mesh.triangles) std::swap(t.y, t.z);
        for (glm::ivec3& t : mesh.triangle_normals) std::swap(t.y, t.z);
    } else if (winding == Winding::CounterClockwiseInwardNormals) {
        for (glm::dvec3& n : mesh.normals) n = -n;
    }
    s.meshes.push_back(mesh);
    s.ambient = Color(0.1);
    s.lights.push_back(test::point_light({-3, 5, 3}, Color(1.0)));
    s.camera.eye = {0, 2, 5};
    s.camera.look_at = {0, 0.8, 0};
    s.camera.fov_y_deg = 40;
    s.camera.width = 96;
    s.camera.height = 72;
    validate_scene(s);
    return test::float_exact(s);
}

std::size_t winding_warnings(const Scene& s) {
    return static_cast<std::size_t>(std::count_if(s.warnings.begin(), s.warnings.end(), [](const std::string& w) {
        return w.find("winding.obj: mesh 0") == 0 && w.find("against the winding") != std::string::npos;
    }));
}

class NormalsAgainstWinding : public ::testing::TestWithParam<Case> {};

TEST_P(NormalsAgainstWinding, RenderAsTheConsistentMesh) {
    const Case& c = GetParam();
    const Scene scene = sphere_mesh_scene(c.winding, c.shading);
    const Scene consistent = sphere_mesh_scene(Winding::Consistent, c.shading);
    EXPECT_EQ(winding_warnings(consistent), 0u);
    EXPECT_EQ(winding_warnings(scene), c.winding == Winding::Consistent ? 0u : 1u)
        << ::testing::PrintToString(scene.warnings);

    // The reference: the same image as the consistent mesh's, to double rounding (the swapped
    // barycentrics sum the same normals in another order).
    const Image ref = test::checked_reference(ref::Renderer<double>(scene));
    const Image ref_consistent = test::checked_reference(ref::Renderer<double>(consistent));
    const ErrorMetrics rr = compare_images(ref, ref_consistent);
    EXPECT_LE(rr.max_abs, 1e-9) << c.name << ": reference against the consistent mesh: " << rr.summary();

    // The kernels against the reference, as every image cross-check: nothing over 1/255 that no
    // fragile decision explains, and no more differing pixels than the band floor allows.
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    EXPECT_TRUE(x.unexplained_pixels.empty()) << c.name << ": " << test::format_unexplained(x.unexplained_pixels);
    EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels))
        << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
    EXPECT_EQ(test::non_finite_values(x.kernel), 0u);

    // The kernels against their own image of the consistent mesh: the same pixels, but for
    // decisions float rounding may take either way (the band floor of the fragile ones).
    KernelRenderer kc(test::test_device(), consistent, test::test_settings());
    const Image kernel_consistent = test::checked_render(kc);
    const ErrorMetrics kk = compare_images(x.kernel, kernel_consistent);
    const std::size_t kk_over = static_cast<std::size_t>(std::llround(kk.fraction_over * double(kk.pixels)));
    EXPECT_TRUE(test::within_band_floor(kk_over, x.fragile_pixels))
        << c.name << ": kernels against the consistent mesh: " << kk.summary();
    EXPECT_GE(kk.psnr, 40.0) << c.name << ": kernels against the consistent mesh: " << kk.summary();
    std::printf("%s: reference vs consistent %s; kernels vs reference %s; kernels vs consistent %s\n", c.name,
                rr.summary().c_str(), x.metrics.summary().c_str(), kk.summary().c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, NormalsAgainstWinding,
    ::testing::Values(
        Case{"phong_clockwise_outward", Winding::ClockwiseOutwardNormals, MeshShading::Phong},
        Case{"phong_counter_clockwise_inward", Winding::CounterClockwiseInwardNormals, MeshShading::Phong},
        Case{"gouraud_clockwise_outward", Winding::ClockwiseOutwardNormals, MeshShading::Gouraud},
        Case{"gouraud_counter_clockwise_inward", Winding::CounterClockwiseInwardNormals, MeshShading::Gouraud}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace luz
