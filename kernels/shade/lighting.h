// The seed's local illumination terms (docs/model.md): Lambert, Phong and Blinn highlights and the
// distance attenuation f(d). Pure functions; dot products are clamped to max(0, ·) where they
// multiply light.
#pragma once

#include "geom/vec.h"
#include "shared/types.h"

// f(d) = min(1, 1/(a0 + a1·d + a2·d²)); a denominator of 0 (a0 = 0 at d = 0) gives 1.
LUZ_INLINE real attenuation_factor(real4 a, real d) {
    const real denom = a.x + a.y * d + a.z * d * d;
    return denom > 1.0f ? 1.0f / denom : 1.0f;
}

// <R,V>^ns with R = 2N<N,L> − L (Phong) or <N,H>^ns with H = (L+V)/|L+V| (Blinn).
// N, L, V unit; <N,L> > 0 is the caller's precondition.
LUZ_INLINE real specular_term(int model, real ns, real3 n, real3 l, real3 v) {
    real c;
    if (model == LUZ_SPEC_BLINN) {
        const real3 h = l + v;
        const real h2 = dot3(h, h);
        if (!(h2 > 1e-30f)) return 0.0f;  // L = −V: no halfway vector, and no highlight
        c = dot3(n, h) / sqrt(h2);
    } else {
        const real3 r = n * (2.0f * dot3(n, l)) - l;
        c = dot3(r, v);
    }
    // max(0, c)^ns with 0^0 = 1, as pow() defines it (and the reference computes): with ns = 0
    // the highlight is the constant Ks wherever the light is in front.
    if (ns == 0.0f) return 1.0f;
    if (!(c > 0.0f)) return 0.0f;
    // c^ns as exp2(ns·log2 c): PoCL's pow() took 40 % of a render of SPD balls, exp2 and log2
    // a fraction of that. With c in (0, 1], ns·log2(c) <= 0, so no overflow for any ns (ns = 0
    // gives exactly 1); the relative error is about ns·|log2 c|·2^-22 (~3e-6 where the term is
    // still above 2^-24), far below what a 8-bit image or the cross-checks can see.
    return exp2(ns * log2(fmin(c, (real)1)));
}
