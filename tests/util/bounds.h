// The float kernels' intersection errors, derived (docs/crosscheck.md, "Derived bounds"), for one
// ray and one primitive given exactly as the device holds them (float values, here in double):
//   - band: how close the exact ray passes to the boundary of the primitive's hit region (an
//     edge, a silhouette, the ends of the ray's interval), in the units of the bound it is
//     compared with; within the bound, float rounding may decide hit or miss the other way;
//   - t: the largest error of the kernels' t for a hit at the exact t.
// u = 2⁻²⁴, γ(n) = nu/(1 − nu) (Higham; pbrt-v4 §6.8.1). OpenCL allows 2.5 ulps (5u) for a
// division and 3 ulps (6u) for sqrt: the bounds use those, not correctly rounded operations.
#pragma once

#include <glm/glm.hpp>

#include <optional>

namespace luz::test::bounds {

using V3 = glm::dvec3;

inline constexpr double u = 1.0 / 16777216.0;
constexpr double gamma(int n) { return n * u / (1 - n * u); }

// A ray as the kernels see it: origin, direction (any length), [tmin, tmax].
struct Ray {
    V3 o, d;
    double tmin = 0, tmax = 1e300;
};

// The exact answer for one primitive and the kernels' error bounds around it.
struct Exact {
    bool hit = false;       // the exact test (in double) hits within [tmin, tmax]
    double t = 0;           // its distance
    double t_error = 0;     // bound on |t_kernel − t| when the kernels hit too
    bool in_band = false;   // the exact ray is within the float decision band: the kernels may
                            // answer hit/miss (or pick the other root) the other way
    double margin = 0;      // distance to the boundary, in units of the band (in_band: <= 1)
    double b1 = 0, b2 = 0;  // triangles: the exact barycentrics of p1 and p2 ...
    double b_error = 0;     // ... and the bound on the kernels' error in each
};

// Haines et al.'s stable quadratic as kernels/geom/sphere4.h computes it in each lane.
Exact sphere(const Ray& r, const V3& centre, double radius);
// Woop, Benthin and Wald's watertight test as kernels/geom/triangle4.h computes it in each lane; the band is
// a forward bound on each edge function's error in the sheared frame (pbrt-v4 §6.8.4's δE,
// per edge rather than from the maxima); t_error pbrt's δT plus the final division.
Exact triangle(const Ray& r, const V3& p0, const V3& p1, const V3& p2);
// t = (w − <n, o>)/<n, d> with w = <n, point> as stored (kernels/geom/plane.h).
Exact plane(const Ray& r, const V3& normal, double w);
// NFF's double-cone quadratic as kernels/geom/cone.h computes it.
Exact cone(const Ray& r, const V3& base, double base_radius, const V3& apex, double apex_radius);

}  // namespace luz::test::bounds
