// Degeneracy and plane texture axes (computed vertex normals: test_smooth_normals.cpp).
#include "scene/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace luz {
namespace {

TEST(Geometry, DegenerateTriangles) {
    EXPECT_FALSE(degenerate_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
    EXPECT_TRUE(degenerate_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}));         // collinear
    EXPECT_TRUE(degenerate_triangle({1, 1, 1}, {1, 1, 1}, {0, 1, 0}));         // repeated corner
    EXPECT_TRUE(degenerate_triangle({0, 0, 0}, {1, 0, 0}, {0.5, 1e-14, 0}));   // a sliver below rounding
    EXPECT_FALSE(degenerate_triangle({0, 0, 0}, {1e-6, 0, 0}, {0, 1e-6, 0}));  // tiny but well shaped
    EXPECT_TRUE(degenerate_triangle({0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}));
    EXPECT_TRUE(degenerate_triangle({0, 0, 0}, {1e300, 0, 0}, {0, 1e300, 0}));  // overflowing products
}

TEST(Geometry, NormalizeSafelyAvoidsOverflowAndUnderflow) {
    dvec3 huge(1e200, 0, 1e200), tiny(0, 3e-300, 4e-300), zero(0.0), inf(INFINITY, 0, 0);
    ASSERT_TRUE(normalize_safely(huge));
    EXPECT_NEAR(huge.x, std::sqrt(0.5), 1e-15);  // glm::normalize gives 0: the length overflows
    ASSERT_TRUE(normalize_safely(tiny));
    EXPECT_NEAR(tiny.z, 0.8, 1e-15);
    EXPECT_FALSE(normalize_safely(zero));
    EXPECT_FALSE(normalize_safely(inf));
    EXPECT_EQ(inf.x, INFINITY);  // untouched
}

TEST(Geometry, NewellNormalOfAConcavePolygon) {
    const dvec3 l[] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    const dvec3 n = newell_normal(l);
    EXPECT_DOUBLE_EQ(n.z, 6.0);  // twice the area 3
    EXPECT_EQ(n.x, 0.0);
    EXPECT_EQ(n.y, 0.0);
}

TEST(Geometry, PlaneAxesAreTheDocumentedChoice) {
    Plane floor;
    floor.normal = {0, 1, 0};
    assign_plane_axes(floor);
    EXPECT_EQ(floor.u_axis, dvec3(1, 0, 0));   // X wins the tie with Z
    EXPECT_EQ(floor.v_axis, dvec3(0, 0, -1));  // cross(normal, u)

    Plane wall;
    wall.normal = {1, 0, 0};
    assign_plane_axes(wall);
    EXPECT_EQ(wall.u_axis, dvec3(0, 1, 0));  // Y wins the tie with Z
    EXPECT_EQ(wall.v_axis, dvec3(0, 0, 1));
}

TEST(Geometry, PlaneAxesAreOrthonormalForAnyNormal) {
    for (int i = 0; i < 200; ++i) {
        const double a = i * 0.37, b = i * 0.11 - 1.0;
        Plane p;
        p.normal = glm::normalize(dvec3(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)));
        assign_plane_axes(p);
        EXPECT_NEAR(glm::length(p.u_axis), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(p.u_axis, p.normal), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(p.v_axis - glm::cross(p.normal, p.u_axis)), 0.0, 1e-12);
    }
}

TEST(Geometry, PlaneAxesFollowAHint) {
    Plane p;
    p.normal = {0, 0, 1};
    assign_plane_axes(p, {1, 1, 5});  // projected onto the plane
    EXPECT_NEAR(p.u_axis.x, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(p.u_axis.y, std::sqrt(0.5), 1e-15);
    EXPECT_EQ(p.u_axis.z, 0.0);
    Plane q;
    q.normal = {0, 0, 1};
    assign_plane_axes(q, {0, 0, 3});  // parallel to the normal: the default choice
    EXPECT_EQ(q.u_axis, dvec3(1, 0, 0));
}

}  // namespace
}  // namespace luz
