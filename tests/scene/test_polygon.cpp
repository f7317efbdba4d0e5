// Ear clipping: every triangulation covers the polygon exactly (areas add up, every triangle
// is wound like the polygon), for convex, concave, collinear and repeated-vertex cases.
#include "scene/geometry.h"
#include "scene/limits.h"
#include "scene/polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace luz {
namespace {

// Signed area in the plane z = 0 of the polygon (shoelace).
double shoelace(const std::vector<dvec3>& v) {
    double a = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const dvec3& p = v[i];
        const dvec3& q = v[(i + 1) % v.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5 * a;
}

// Checks a triangulation of a polygon in z = 0 and returns the summed area.
double check(const std::vector<dvec3>& v, const Triangulation& t) {
    EXPECT_TRUE(t.error.empty()) << t.error;
    double area = 0.0;
    for (const glm::ivec3& tri : t.triangles) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(tri[k], 0);
            EXPECT_LT(tri[k], static_cast<int>(v.size()));
        }
        EXPECT_FALSE(degenerate_triangle(v[tri.x], v[tri.y], v[tri.z]));
        const double z = glm::cross(v[tri.y] - v[tri.x], v[tri.z] - v[tri.x]).z;
        EXPECT_GT(z * shoelace(v), 0.0) << "a triangle is wound against the polygon";
        area += 0.5 * z;
    }
    return area;
}

TEST(Polygon, TriangleAndConvexQuad) {
    const std::vector<dvec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const Triangulation a = triangulate_polygon(tri, limits::kPlanarity);
    ASSERT_EQ(a.triangles.size(), 1u);
    EXPECT_EQ(a.triangles[0], glm::ivec3(0, 1, 2));

    const std::vector<dvec3> quad = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
    const Triangulation b = triangulate_polygon(quad, limits::kPlanarity);
    ASSERT_EQ(b.triangles.size(), 2u);
    EXPECT_DOUBLE_EQ(check(quad, b), 2.0);
}

TEST(Polygon, ClockwisePolygonKeepsItsWinding) {
    const std::vector<dvec3> cw = {{0, 0, 0}, {0, 1, 0}, {2, 1, 0}, {2, 0, 0}};
    const Triangulation t = triangulate_polygon(cw, limits::kPlanarity);
    EXPECT_DOUBLE_EQ(check(cw, t), -2.0);
}

TEST(Polygon, ConcaveShapes) {
    const std::vector<std::vector<dvec3>> shapes = {
        {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}},                        // L
        {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {2, 3, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}},  // U
        {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {1, 1, 0}, {1, 2, 0}, {4, 2, 0}, {4, 3, 0}, {0, 3, 0}},  // E-ish
    };
    for (const auto& s : shapes) {
        const Triangulation t = triangulate_polygon(s, limits::kPlanarity);
        EXPECT_EQ(t.triangles.size(), s.size() - 2);
        EXPECT_NEAR(check(s, t), shoelace(s), 1e-12);
    }
}

TEST(Polygon, StarsAndGearsOfManyVertices) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> r(0.3, 1.0);
    for (int n : {5, 12, 40, 144, 400}) {
        std::vector<dvec3> v;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n;
            const double rad = i % 2 ? r(rng) : 1.0;  // alternate: a star-shaped, very concave polygon
            v.push_back({rad * std::cos(a), rad * std::sin(a), 0.0});
        }
        const Triangulation t = triangulate_polygon(v, limits::kPlanarity);
        EXPECT_EQ(t.triangles.size(), static_cast<std::size_t>(n - 2)) << n;
        EXPECT_NEAR(check(v, t), shoelace(v), 1e-12) << n;
    }
}

TEST(Polygon, CollinearAndRepeatedVerticesAreDropped) {
    // A square with a vertex in the middle of each edge and a repeated corner.
    const std::vector<dvec3> v = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                  {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}, {0, 0, 0}};
    const Triangulation t = triangulate_polygon(v, limits::kPlanarity);
    EXPECT_DOUBLE_EQ(check(v, t), 4.0);
    EXPECT_GE(t.triangles.size(), 2u);
}

TEST(Polygon, TiltedPlanesWork) {
    // The L shape rotated out of z = 0: the areas are preserved.
    const std::vector<dvec3> flat = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    std::vector<dvec3> tilted;
    for (const dvec3& p : flat) tilted.push_back({p.x, 0.6 * p.y, 0.8 * p.y});
    const Triangulation t = triangulate_polygon(tilted, limits::kPlanarity);
    ASSERT_TRUE(t.error.empty()) << t.error;
    double area = 0.0;
    const dvec3 normal = glm::normalize(newell_normal(tilted));
    for (const auto& tri : t.triangles) {
        const dvec3 c = glm::cross(tilted[tri.y] - tilted[tri.x], tilted[tri.z] - tilted[tri.x]);
        EXPECT_GT(glm::dot(c, normal), 0.0);
        area += 0.5 * glm::length(c);
    }
    EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(Polygon, NonPlanarIsAnErrorUnlessAllowed) {
    const std::vector<dvec3> warped = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}};
    const Triangulation strict = triangulate_polygon(warped, limits::kPlanarity);
    EXPECT_TRUE(strict.triangles.empty());
    EXPECT_NE(strict.error.find("not planar"), std::string::npos);
    const Triangulation lenient = triangulate_polygon(warped, -1.0);
    EXPECT_TRUE(lenient.error.empty());
    EXPECT_EQ(lenient.triangles.size(), 2u);
    EXPECT_GT(lenient.non_planarity, 0.01);
    // Noise of printed coordinates (6 digits) passes.
    const std::vector<dvec3> noisy = {{0, 0, 0}, {1, 0, 1e-7}, {1, 1, 0}, {0, 1, -1e-7}};
    EXPECT_TRUE(triangulate_polygon(noisy, limits::kPlanarity).error.empty());
}

TEST(Polygon, NoAreaAndSelfIntersection) {
    const std::vector<dvec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    EXPECT_NE(triangulate_polygon(line, limits::kPlanarity).error.find("no area"), std::string::npos);
    const std::vector<dvec3> point = {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}};
    EXPECT_NE(triangulate_polygon(point, limits::kPlanarity).error.find("no area"), std::string::npos);
    // A bow tie with unequal loops: its Newell area is not zero, but no ear is clean.
    const std::vector<dvec3> bowtie = {{0, 0, 0}, {3, 2, 0}, {3, 0, 0}, {0, 1, 0}};
    const Triangulation b = triangulate_polygon(bowtie, limits::kPlanarity);
    EXPECT_TRUE(b.triangles.empty());
    EXPECT_FALSE(b.error.empty());
    const std::vector<dvec3> nan = {{0, 0, 0}, {1, NAN, 0}, {0, 1, 0}};
    EXPECT_NE(triangulate_polygon(nan, limits::kPlanarity).error.find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace luz
