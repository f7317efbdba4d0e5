// The float instantiation against the double oracle on simple scenes: what precision alone costs.
//
// The stated bound (docs/reference.md, "Precision"): the mean over pixels of the largest channel
// difference stays below 1e-6, and at most 0.2 % of pixels differ by more than 1e-4. Why: float
// directions and points carry relative errors of ~1e-6 after a few operations; a Phong highlight
// of exponent ns amplifies a cosine error by ns (50 here), so shaded values move by ~1e-5 at worst,
// while the film itself is float. Only a pixel whose ray changes primitive (a silhouette, or a
// refraction edge) can differ by more, and such pixels are rare.
#include "builders.h"

#include <algorithm>
#include <cstdio>

namespace luz {
namespace {

Scene spheres_on_a_plane(bool mirror_and_glass) {
    Scene s;
    s.camera.eye = {0, 1.5, 6};
    s.camera.look_at = {0, 0.6, 0};
    s.camera.width = s.camera.height = 128;
    s.background = {0.1, 0.15, 0.3};
    s.ambient = Color(0.2);
    Material floor = test::plain(Color(0.8), Color(0.8));
    Material red = test::plain(Color(0.8, 0.1, 0.1), Color(0.8, 0.1, 0.1), Color(0.5), 50);
    Material grey = test::plain(Color(0.3), Color(0.5), Color(0.6), 100);
    Material other = test::plain(Color(0.2, 0.3, 0.5), Color(0.5), Color(0.8), 20);
    if (mirror_and_glass) {
        grey.kr = Color(0.8);
        other = test::plain(Color(0.0), Color(0.0), Color(0.8), 200);
        other.kr = Color(0.1);
        other.transparency = Transparency::Refractive;
        other.kt = 0.9;
    }
    s.materials = {floor, red, grey, other};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    s.spheres = {Sphere{{-1.5, 0.7, 0}, 0.7, 1}, Sphere{{0.2, 0.8, -1}, 0.8, 2}, Sphere{{1.3, 0.6, 1.2}, 0.6, 3}};
    s.lights = {test::point_light({3, 5, 4}, Color(0.8))};
    return s;
}

class FloatAgainstDouble : public testing::TestWithParam<bool> {};

TEST_P(FloatAgainstDouble, StaysWithinTheStatedBound) {
    const Scene s = spheres_on_a_plane(GetParam());
    ref::RayCounts dc, fc;
    const Image d = ref::Renderer<double>(s).render(&dc);
    const Image f = ref::Renderer<float>(s).render(&fc);
    ASSERT_EQ(d.rgb.size(), f.rgb.size());
    std::vector<double> diff;
    for (std::size_t i = 0; i < d.rgb.size(); i += 3) {
        double m = 0;
        for (int k = 0; k < 3; ++k) m = std::max(m, double(std::abs(d.rgb[i + k] - f.rgb[i + k])));
        diff.push_back(m);
    }
    double sum = 0, worst = 0;
    std::size_t over = 0, differing = 0;
    for (double x : diff) {
        sum += x;
        worst = std::max(worst, x);
        over += x > 1e-4;
        differing += x > 0;
    }
    const double mean = sum / diff.size(), fraction_over = double(over) / diff.size();
    std::printf("float vs double (%s): mean %.3g, max %.3g, %.3f %% of pixels over 1e-4, %.1f %% differ at all\n",
                GetParam() ? "mirror and glass" : "diffuse and specular", mean, worst, 100 * fraction_over,
                100.0 * differing / diff.size());
    EXPECT_LT(mean, 1e-6);
    EXPECT_LE(fraction_over, 0.002);
    EXPECT_GT(differing, 0u);  // the two instantiations really compute in different precisions
    EXPECT_EQ(fc.invalid, 0u);
    EXPECT_EQ(fc.eye, dc.eye);
}

INSTANTIATE_TEST_SUITE_P(Scenes, FloatAgainstDouble, testing::Bool());

}  // namespace
}  // namespace luz
