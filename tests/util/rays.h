// Seeded ray sets for the stage cross-checks and the hard cases, and scenes whose geometry is
// exactly representable in float (so that the kernels and the double reference intersect the
// same primitives and every difference is the kernels' arithmetic).
#pragma once

#include "scene/scene.h"
#include "shared/types.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace luz::test {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi);
glm::dvec3 unit_vector(Rng& rng);
// A magnitude log-uniform in [lo, hi], random sign.
double log_uniform(Rng& rng, double lo, double hi);

// Every coordinate, radius and normal of the scene's geometry rounded to float (planes: their
// point; their normals must be axis-aligned for <n, point> to be exact in float as well).
Scene float_exact(Scene scene);

// A ray both engines take exactly: float origin and direction.
struct TestRay {
    glm::dvec3 o, d;  // float values
    double tmax = INFINITY;
    LuzRay device() const;
};
TestRay make_ray(const glm::dvec3& o, const glm::dvec3& d, double tmax = INFINITY);

// The box around the scene's geometry (planes excluded).
void scene_bounds(const Scene& s, glm::dvec3& lo, glm::dvec3& hi);

struct RaySet {
    std::string name;
    std::vector<TestRay> rays;
};

// n rays from points around the box (1.5× its size) towards random points inside it.
RaySet random_rays(const Scene& s, std::size_t n, std::uint64_t seed);
// n rays aimed at points on triangle edges and at vertices (shared ones included), from random
// directions: the watertightness cases.
RaySet edge_and_vertex_rays(const Scene& s, std::size_t n, std::uint64_t seed);
// n rays aimed at the silhouettes of spheres (passing at r·(1 ± 10^-k) from the centre,
// k = 3..7) and nearly parallel to triangles' planes (grazing at 10^-k radians).
RaySet grazing_rays(const Scene& s, std::size_t n, std::uint64_t seed);
// n segments (finite tmax) between random points of the box: the any-hit set.
RaySet segments(const Scene& s, std::size_t n, std::uint64_t seed);

// A float-exact scene of spheres and triangles with log-uniform positions in [1e-8, 1e8] and
// sizes at least `resolution` of their position (smaller ones are below a float ulp of it).
Scene log_scale_scene(std::uint64_t seed, int spheres, int triangles, double resolution);
// n rays from log-uniform origins aimed at random surface points of that scene's primitives.
RaySet log_scale_rays(const Scene& s, std::size_t n, std::uint64_t seed);

}  // namespace luz::test
