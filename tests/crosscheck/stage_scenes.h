// The scenes of the stage cross-checks, one per primitive kind plus mixed BVH scenes, every
// coordinate exactly representable in float (tests/util/rays.h, float_exact) so that both
// engines intersect the same geometry.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace luz::test {

struct StageScene {
    std::string name;
    Scene scene;
};

// spheres, triangles (random ones and a closed icosphere), planes, cones, mixed (all four),
// SPD balls_s3, tetra_s4 and teapot_s3, and the log-scale scene.
const std::vector<std::string>& stage_scene_names();
StageScene make_stage_scene(const std::string& name);

// A closed icosahedron subdivided `levels` times, on the sphere of radius r about c (shared
// vertices: every edge belongs to exactly two triangles).
Mesh icosphere(const glm::dvec3& c, double r, int levels);
// The closed tetrahedron with vertices a, b, c, d (outward winding).
Mesh tetrahedron(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

}  // namespace luz::test
