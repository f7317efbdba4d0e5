// Computed vertex normals: area weighting over a fan, the crease angle, smoothing groups, and the
// edges that are sharp whatever the angle (boundary, non-manifold, inconsistent winding).
#include "scene/smooth_normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

namespace luz {
namespace {

constexpr double kEps = 1e-12;

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

dvec3 corner_normal(const CornerNormals& c, std::size_t triangle, int k) {
    const int i = c.triangles[triangle][k];
    EXPECT_GE(i, 0);
    return i >= 0 ? c.normals[static_cast<std::size_t>(i)] : dvec3(0.0);
}

// Two triangles sharing the edge 0-1 along the x axis: a large one in the z = 0 plane (area 2,
// normal +z) and a small one (area 0.5) folded up by `fold` radians about the edge.
struct Hinge {
    std::vector<dvec3> positions;
    std::vector<glm::ivec3> triangles{{0, 1, 2}, {0, 3, 1}};
    explicit Hinge(double fold) : positions{{0, 0, 0}, {1, 0, 0}, {0, 4, 0}, {0, -std::cos(fold), std::sin(fold)}} {}
    dvec3 large() const { return {0, 0, 1}; }
    dvec3 small() const { return glm::normalize(glm::cross(positions[3] - positions[0], positions[1] - positions[0])); }
};

TEST(SmoothNormals, ASmoothEdgeSharesAreaWeightedNormals) {
    const Hinge h(std::numbers::pi / 9);  // 20°: under the default crease
    ASSERT_NEAR(degrees(std::acos(glm::dot(h.large(), h.small()))), 20.0, 1e-9);
    const CornerNormals c = smooth_normals(h.positions, h.triangles, {0, 0}, 30.0);
    // Faces weighted by area, 4 : 1 (the cross products are twice the areas).
    const dvec3 expected = glm::normalize(4.0 * h.large() + 1.0 * h.small());
    EXPECT_NEAR(glm::length(corner_normal(c, 0, 0) - expected), 0.0, kEps);
    EXPECT_NEAR(glm::length(corner_normal(c, 0, 1) - expected), 0.0, kEps);
    EXPECT_EQ(c.triangles[0].x, c.triangles[1].x) << "vertex 0: one normal for both faces";
    EXPECT_EQ(c.triangles[0].y, c.triangles[1].z) << "vertex 1: one normal for both faces";
    // The corner off the edge belongs to one face: that face's normal.
    EXPECT_NEAR(glm::length(corner_normal(c, 0, 2) - h.large()), 0.0, kEps);
}

TEST(SmoothNormals, TheCreaseAngleDecidesWhatIsSharp) {
    const Hinge h(std::numbers::pi / 4);  // 45°
    for (const double crease : {30.0, 44.9}) {
        const CornerNormals c = smooth_normals(h.positions, h.triangles, {0, 0}, crease);
        EXPECT_NEAR(glm::length(corner_normal(c, 0, 0) - h.large()), 0.0, kEps) << crease;
        EXPECT_NEAR(glm::length(corner_normal(c, 1, 0) - h.small()), 0.0, kEps) << crease;
        EXPECT_NE(c.triangles[0].x, c.triangles[1].x) << crease;
    }
    for (const double crease : {45.1, 180.0}) {
        const CornerNormals c = smooth_normals(h.positions, h.triangles, {0, 0}, crease);
        EXPECT_EQ(c.triangles[0].x, c.triangles[1].x) << crease;
        const dvec3 shared = glm::normalize(4.0 * h.large() + h.small());
        EXPECT_NEAR(glm::length(corner_normal(c, 1, 0) - shared), 0.0, kEps) << crease;
    }
}

TEST(SmoothNormals, SmoothingGroupsShareOnlyWithinThemselves) {
    const Hinge h(0.1);
    const CornerNormals apart = smooth_normals(h.positions, h.triangles, {1, 2}, 180.0);
    EXPECT_NEAR(glm::length(corner_normal(apart, 0, 0) - h.large()), 0.0, kEps);
    EXPECT_NEAR(glm::length(corner_normal(apart, 1, 0) - h.small()), 0.0, kEps);
    // A flat triangle (-1) gets no normals and leaves its neighbour alone.
    const CornerNormals flat = smooth_normals(h.positions, h.triangles, {0, -1}, 180.0);
    EXPECT_EQ(flat.triangles[1], glm::ivec3(-1));
    EXPECT_NEAR(glm::length(corner_normal(flat, 0, 0) - h.large()), 0.0, kEps);
}

TEST(SmoothNormals, ACubeCornerKeepsThreeNormalsAndEachFaceOne) {
    // The three faces of a unit cube at the origin corner, two triangles each, wound outwards.
    const std::vector<dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    const std::vector<glm::ivec3> t = {{0, 2, 4}, {0, 4, 1},   // z = 0, normal -z
                                       {0, 3, 5}, {0, 5, 2},   // x = 0, normal -x
                                       {0, 1, 6}, {0, 6, 3}};  // y = 0, normal -y
    const CornerNormals c = smooth_normals(p, t, std::vector<int>(t.size(), 0), 30.0);
    std::set<int> at_origin;
    for (std::size_t i = 0; i < t.size(); ++i) at_origin.insert(c.triangles[i].x);
    EXPECT_EQ(at_origin.size(), 3u);
    const dvec3 outward[3] = {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}};
    for (std::size_t i = 0; i < t.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(glm::length(corner_normal(c, i, k) - outward[i / 2]), 0.0, kEps) << i << " " << k;
    }
    // Past 90° the corner is one fan: the three axes averaged.
    const CornerNormals round = smooth_normals(p, t, std::vector<int>(t.size(), 0), 91.0);
    EXPECT_NEAR(glm::length(corner_normal(round, 0, 0) - glm::normalize(dvec3(-1, -1, -1))), 0.0, kEps);
}

TEST(SmoothNormals, BoundaryNonManifoldAndMiswoundEdgesAreSharp) {
    const Hinge h(0.1);
    // The small face wound the other way round: its edge 0-1 runs the same way as the large one's.
    const CornerNormals miswound = smooth_normals(h.positions, {{0, 1, 2}, {0, 1, 3}}, {0, 0}, 180.0);
    EXPECT_NE(miswound.triangles[0].x, miswound.triangles[1].x);
    // A third face on the same edge: no pair of them is smooth.
    std::vector<dvec3> p = h.positions;
    p.push_back({0.5, 0.5, -3});
    const CornerNormals three = smooth_normals(p, {{0, 1, 2}, {0, 3, 1}, {0, 1, 4}}, {0, 0, 0}, 180.0);
    EXPECT_NEAR(glm::length(corner_normal(three, 0, 0) - h.large()), 0.0, kEps);
    EXPECT_NEAR(glm::length(corner_normal(three, 1, 0) - h.small()), 0.0, kEps);
}

TEST(SmoothNormals, AFanWhoseFacesCancelKeepsEachFacesOwn) {
    // Two faces of equal area folded flat onto each other across their shared edge (crease 180
    // lets the fold count as smooth): the sum of their normals vanishes.
    const std::vector<dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 1, 0}};
    const CornerNormals c = smooth_normals(p, {{0, 1, 2}, {1, 0, 3}}, {0, 0}, 180.0);
    EXPECT_EQ(corner_normal(c, 0, 0), dvec3(0, 0, 1));
    EXPECT_EQ(corner_normal(c, 1, 1), dvec3(0, 0, -1));
}

}  // namespace
}  // namespace luz
