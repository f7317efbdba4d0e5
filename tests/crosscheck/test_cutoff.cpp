// The weight cut-off (Scene::cutoff: a secondary ray whose accumulated weight falls below it is
// not traced), which no catalogue scene sets: the default scene at depth 16 with the cut-off
// luz_report calls the free lunch (1/256).
//   - The kernels against the reference, both cutting: the usual bounds of the image
//     cross-check (every pixel over 1/255 and every work-item whose counts differ explained; the
//     fragility probe knows the weight-against-cut-off decision), the same ray counts.
//   - What the cut-off costs, on the reference: against its own untruncated tree (depth 16, no
//     cut-off), every pixel within the bound below, and the error printed.
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/image_check.h"
#include "util/reference_samples.h"

#include "scene/load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace luz {
namespace {

constexpr double kCutoff = 1.0 / 256;

Scene cut_default_scene(double cutoff) {
    Scene s = default_scene();
    s.camera.width = 160;
    s.camera.height = 120;
    s.max_depth = 16;
    s.cutoff = cutoff;
    validate_scene(s);
    return s;
}

TEST(CutOffCrossCheck, KernelsAgreeWithTheReference) {
    const Scene scene = cut_default_scene(kCutoff);
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings());
    EXPECT_EQ(test::non_finite_values(x.kernel), 0u);
    EXPECT_EQ(x.stats.bad_samples, 0u);
    test::ImageThresholds t;
    t.min_psnr = 50.0;  // the target with refraction
    t.max_fraction_over = 0.01;
    EXPECT_TRUE(test::images_agree("crosscheck", "default_cutoff", x.kernel, x.reference, t));
    EXPECT_TRUE(x.unexplained_pixels.empty())
        << x.unexplained_pixels.size() << " of " << x.over << " pixels over 1/255 unexplained";
    EXPECT_TRUE(x.unexplained_counts.empty())
        << x.unexplained_counts.size() << " of " << x.differing_items << " work-items";
    for (const std::string& m : x.count_mismatches) ADD_FAILURE() << m;
    // The cut-off is at work: the untruncated tree spawns more secondary rays.
    ref::RayCounts untruncated;
    ref::Renderer<double>(cut_default_scene(0)).render(&untruncated);
    EXPECT_LT(x.ref_totals.reflected + x.ref_totals.refracted, untruncated.reflected + untruncated.refracted);
    std::printf(
        "cut-off %g at depth 16: %s; over 1/255: %zu (%s); secondary rays %llu (kernels) %llu (reference) of %llu "
        "untruncated\n",
        kCutoff, x.metrics.summary().c_str(), x.over, test::format_causes(x.over_causes).c_str(),
        static_cast<unsigned long long>(x.stats.rays.reflected + x.stats.rays.refracted),
        static_cast<unsigned long long>(x.ref_totals.reflected + x.ref_totals.refracted),
        static_cast<unsigned long long>(untruncated.reflected + untruncated.refracted));
}

// The largest colour a ray of depth >= 2 can carry, per channel (scene.h's combination rules):
// a hit gives at most Lloc = Ka·Ia·T + Σ Il·(Kd·T + Ks) (T the texture's largest value, <N,L>,
// spec and attenuation at most 1) times a local weight <= 1, plus s·L(next) where s is the sum of
// its secondary weights (kr, (1 − kt)·kr + kt, kr + kt·Ot, ...); a miss gives the background.
// L(depth) = max(background, max over materials of Lloc + s·L(depth + 1)), and L(max_depth) has
// no children.
double brightest_secondary_ray(const Scene& s) {
    double lloc = 0, spread = 0;
    for (const Material& m : s.materials) {
        double t = 1;
        if (m.texture >= 0) {
            const Texture& tex = s.textures[std::size_t(m.texture)];
            t = tex.kind == TextureKind::Checker ? std::max({tex.colour_a.r, tex.colour_a.g, tex.colour_a.b,
                                                             tex.colour_b.r, tex.colour_b.g, tex.colour_b.b})
                                                 : *std::max_element(tex.texels.begin(), tex.texels.end());
        }
        for (int c = 0; c < 3; ++c) {
            double local = m.ka[c] * s.ambient[c] * t;
            for (const Light& l : s.lights) local += l.intensity[c] * (m.kd[c] * t + m.ks[c]);
            double children = m.kr[c];
            if (m.transparency == Transparency::Interpolated || m.transparency == Transparency::Refractive)
                children = (1 - m.kt) * m.kr[c] + m.kt;
            else if (m.transparency == Transparency::Filtered)
                children = m.kr[c] + m.kt * m.ot[c];
            lloc = std::max(lloc, local);
            spread = std::max(spread, children);
        }
    }
    const double background = std::max({s.background.r, s.background.g, s.background.b});
    double l = std::max(background, lloc);
    for (int depth = s.max_depth - 1; depth >= 2; --depth) l = std::max(background, lloc + spread * l);
    return l;
}

// A ray is cut when its accumulated weight w < c in every channel; what it would have added is
// w·L(ray) <= c·Lmax. The rays cut from a sample's tree are among the secondary rays its
// untruncated tree has and its cut tree lacks (ΔN), so the sample's error is <= c·Lmax·ΔN and a
// pixel's, the mean of its N×N samples, <= c·Lmax·ΔN(pixel)/N².
TEST(CutOffCrossCheck, ErrorAgainstTheUntruncatedTreeIsWithinItsBound) {
    const Scene cut = cut_default_scene(kCutoff), full = cut_default_scene(0);
    const test::ReferenceSamples a = test::render_reference_samples(ref::Renderer<double>(cut));
    const test::ReferenceSamples b = test::render_reference_samples(ref::Renderer<double>(full));
    const double lmax = brightest_secondary_ray(cut);
    const int n = std::max(1, cut.camera.samples_per_axis);
    double worst = 0, worst_ratio = 0;
    std::size_t over = 0, cut_pixels = 0;
    for (int y = 0; y < cut.camera.height; ++y)
        for (int x = 0; x < cut.camera.width; ++x) {
            const test::SampleCounts &ca = a.at(x, y), &cb = b.at(x, y);
            const double lacking = double(cb.reflected + cb.refracted) - double(ca.reflected + ca.refracted);
            EXPECT_GE(lacking, 0) << "(" << x << ", " << y << "): the cut tree has more secondary rays";
            cut_pixels += lacking > 0;
            const double bound = kCutoff * lmax * lacking / (n * n) + 2e-7;  // + the film's float rounding
            for (int c = 0; c < 3; ++c) {
                const double e = std::fabs(double(a.image.pixel(x, y)[c]) - double(b.image.pixel(x, y)[c]));
                worst = std::max(worst, e);
                worst_ratio = std::max(worst_ratio, e / bound);
                if (e > bound && ++over <= 5)
                    ADD_FAILURE() << "(" << x << ", " << y << ") channel " << c << ": " << e << " over its bound "
                                  << bound;
            }
        }
    EXPECT_GT(cut_pixels, 0u) << "no pixel's tree is cut: the test checks nothing";
    const ErrorMetrics m = compare_images(a.image, b.image);
    std::printf(
        "cut-off %g against the untruncated tree: %s; %zu pixels cut; worst error %.3g, worst error/bound %.3g (Lmax "
        "%.3g)\n",
        kCutoff, m.summary().c_str(), cut_pixels, worst, worst_ratio, lmax);
}

}  // namespace
}  // namespace luz
