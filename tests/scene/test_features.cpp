#include "scene/features.h"

#include <gtest/gtest.h>

namespace luz {
namespace {

Scene two_sphere_scene() {
    Scene s;
    s.materials.push_back(Material{});
    s.spheres.push_back(Sphere{{0, 0, 0}, 1.0, 0});
    s.lights.push_back(Light{});
    return s;
}

TEST(Features, DiffuseSceneNeedsNoSecondaryRays) {
    const SceneFeatures f = analyse_features(two_sphere_scene());
    EXPECT_EQ(f.spheres, 1u);
    EXPECT_FALSE(f.reflection);
    EXPECT_FALSE(f.refraction);
    EXPECT_EQ(f.max_branching, 0);
    EXPECT_EQ(f.ray_stack_depth, 1);
}

TEST(Features, GlassWithMirrorBranchesAndSizesTheStack) {
    Scene s = two_sphere_scene();
    Material& m = s.materials[0];
    m.transparency = Transparency::Refractive;
    m.kt = 0.8;
    m.kr = Color(0.2);
    s.max_depth = 5;
    const SceneFeatures f = analyse_features(s);
    EXPECT_TRUE(f.refraction);
    EXPECT_TRUE(f.reflection);
    EXPECT_TRUE(f.transparent_shadows);
    EXPECT_EQ(f.max_branching, 2);
    EXPECT_EQ(f.ray_stack_depth, 5);
}

TEST(Features, DepthOneTurnsOffSecondaryRays) {
    Scene s = two_sphere_scene();
    s.materials[0].kr = Color(0.5);
    s.max_depth = 1;
    const SceneFeatures f = analyse_features(s);
    EXPECT_FALSE(f.reflection);
    EXPECT_EQ(f.ray_stack_depth, 1);
}

TEST(Features, UnusedMaterialsDoNotAddFeatures) {
    Scene s = two_sphere_scene();
    Material glass;
    glass.transparency = Transparency::Refractive;
    glass.kt = 1.0;
    s.materials.push_back(glass);  // no object uses it
    EXPECT_FALSE(analyse_features(s).refraction);
}

}  // namespace
}  // namespace luz
