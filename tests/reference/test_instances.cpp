// The reference's instances (reference/world.cpp flattens them with its own double transform)
// against the scene's own flattening (scene/instances.h, which the kernels' image is compared
// with): two independent implementations of scene.h's Instance, the same image to double
// rounding and the same ray counts.
#include "reference.h"
#include "scene/instances.h"
#include "scene/load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace luz {
namespace {

TEST(ReferenceInstances, RenderAsTheFlattenedCopies) {
    Scene scene = load_scene(LUZ_SOURCE_DIR "/tests/crosscheck/data/instances-spot.json");
    scene.camera.width = 64;
    scene.camera.height = 48;
    ASSERT_EQ(scene.instances.size(), 5u);
    const Scene flat = flattened(scene);
    ref::RayCounts ci, cf;
    const Image a = ref::Renderer<double>(scene).render(&ci);
    const Image b = ref::Renderer<double>(flat).render(&cf);
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        worst = std::max(worst, std::abs(double(a.rgb[i]) - double(b.rgb[i])));
    EXPECT_LT(worst, 1e-5);
    EXPECT_EQ(ci.eye, cf.eye);
    EXPECT_EQ(ci.eye_hit, cf.eye_hit);
    EXPECT_EQ(ci.shadow, cf.shadow);
    EXPECT_EQ(ci.reflected, cf.reflected);
    EXPECT_EQ(ci.refracted, cf.refracted);
    EXPECT_GT(ci.refracted, 0u);
}

}  // namespace
}  // namespace luz
