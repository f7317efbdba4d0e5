// The native format's transform: scale, then rotate about X, Y, Z, then translate.
#include "scene/transform.h"

#include <gtest/gtest.h>

namespace luz {
namespace {

void expect_near(const dvec3& a, const dvec3& b) {
    EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12)
        << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(Transform, IdentityByDefault) {
    const Transform t;
    EXPECT_TRUE(t.is_identity());
    EXPECT_EQ(t.point({1, 2, 3}), dvec3(1, 2, 3));
}

TEST(Transform, RotationsAreRightHandedAboutWorldAxes) {
    expect_near(Transform({0, 0, 0}, {90, 0, 0}, {1, 1, 1}).point({0, 1, 0}), {0, 0, 1});  // X: y -> z
    expect_near(Transform({0, 0, 0}, {0, 90, 0}, {1, 1, 1}).point({0, 0, 1}), {1, 0, 0});  // Y: z -> x
    expect_near(Transform({0, 0, 0}, {0, 0, 90}, {1, 1, 1}).point({1, 0, 0}), {0, 1, 0});  // Z: x -> y
}

TEST(Transform, OrderIsScaleThenXThenYThenZThenTranslate) {
    const Transform t({10, 20, 30}, {90, 90, 0}, {2, 3, 4});
    // (1, 0, 0) scaled -> (2, 0, 0); about X: unchanged; about Y: (0, 0, -2); then translated.
    expect_near(t.point({1, 0, 0}), {10, 20, 28});
    // (0, 1, 0) -> (0, 3, 0); about X -> (0, 0, 3); about Y -> (3, 0, 0).
    expect_near(t.point({0, 1, 0}), {13, 20, 30});
    // Were Y applied before X, (0, 1, 0) would end at (0, 0, 3).
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
    const Transform t({1, 2, 3}, {30, -45, 60}, {1, 5, 0.5});
    const dvec3 a(1, 0, 0), b(0, 1, 1), n = glm::normalize(glm::cross(a, b));
    const dvec3 ta = t.vector(a), tb = t.vector(b), tn = t.normal(n);
    EXPECT_NEAR(glm::dot(ta, tn), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(tb, tn), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(tn), 1.0, 1e-12);
    EXPECT_FALSE(t.is_uniform());
}

TEST(Transform, UniformityAndMirroring) {
    EXPECT_TRUE(Transform({0, 0, 0}, {10, 20, 30}, {2, 2, 2}).is_uniform());
    EXPECT_TRUE(Transform({0, 0, 0}, {0, 0, 0}, {-2, 2, 2}).is_uniform());
    EXPECT_TRUE(Transform({0, 0, 0}, {0, 0, 0}, {-2, 2, 2}).mirrors());
    EXPECT_FALSE(Transform({0, 0, 0}, {0, 0, 0}, {-2, -2, 2}).mirrors());
    EXPECT_EQ(Transform({0, 0, 0}, {0, 0, 0}, {-3, 3, 3}).length_factor(), 3.0);
}

}  // namespace
}  // namespace luz
