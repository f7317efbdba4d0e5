// Axis-aligned boxes and the ray/box slab test, for the BVH.
#pragma once

#include "reference.h"

#include <cmath>
#include <limits>

namespace luz::ref {

template <class Real>
struct Box {
    Vec3<Real> lo{std::numeric_limits<Real>::infinity()};
    Vec3<Real> hi{-std::numeric_limits<Real>::infinity()};

    void grow(const Vec3<Real>& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    Vec3<Real> centre() const { return (lo + hi) * Real(0.5); }

    // Enlarged by more than the rounding error of any hit the primitive tests can report inside
    // it, so that the BVH never culls a primitive that brute force would hit (they must agree
    // exactly). The slack is relative to the box's magnitude: a few dozen ulps.
    Box padded() const {
        const Real m = std::fmax(max_abs(lo), max_abs(hi));
        const Real slack = gamma<Real>(32) * m;
        return {lo - Vec3<Real>(slack), hi + Vec3<Real>(slack)};
    }
};

// Whether the ray overlaps the box within [tmin, tmax] (both ends inclusive, so ties with the
// current closest hit are still visited). The far distances are enlarged by 2·gamma(3) as in
// pbrt-v4 (§6.8.2), which makes the test conservative against its own rounding. A NaN from
// 0·inf (a ray in a slab's plane) fails the comparisons and leaves the interval unchanged.
template <class Real>
bool hit_box(const Box<Real>& b, const Ray<Real>& ray, const Vec3<Real>& inv_dir, Real tmax) {
    Real t0 = ray.tmin, t1 = tmax;
    for (int i = 0; i < 3; ++i) {
        Real tnear = (b.lo[i] - ray.origin[i]) * inv_dir[i];
        Real tfar = (b.hi[i] - ray.origin[i]) * inv_dir[i];
        if (tnear > tfar) std::swap(tnear, tfar);
        tfar *= 1 + 2 * gamma<Real>(3);
        t0 = tnear > t0 ? tnear : t0;
        t1 = tfar < t1 ? tfar : t1;
        if (t0 > t1) return false;
    }
    return true;
}

}  // namespace luz::ref
