// The pure terms of the illumination model (docs/model.md; scene.h "Lights" and "Materials"):
// attenuation and the two specular models, for one light point. All vectors unit length.
#pragma once

#include "vec.h"

#include "scene/scene.h"

#include <algorithm>
#include <cmath>

namespace luz::ref {

// f(d) = min(1, 1/(a0 + a1·d + a2·d²)). A zero denominator (a0 = a1 = a2 = 0, or a0 = 0 at
// d = 0) gives 1/0 = inf and so f = 1; a negative one (invalid coefficients) is taken as 1 too.
inline double attenuation(const Attenuation& a, double d) {
    const double denominator = a.a0 + a.a1 * d + a.a2 * d * d;
    if (!(denominator > 0)) return 1.0;
    return std::min(1.0, 1.0 / denominator);
}

// Phong: <R,V>^ns with R = 2N<N,L> − L. Blinn: <N,H>^ns with H = (L+V)/|L+V|.
// Dot products are clamped at 0 before the power, and pow(0, 0) = 1 (ns = 0 is a constant
// highlight, not a NaN). Where L = −V the halfway vector does not exist: no highlight.
template <class Real>
Real specular(SpecularModel model, const Vec3<Real>& n, const Vec3<Real>& l, const Vec3<Real>& v, double ns) {
    Real cosine = 0;
    if (model == SpecularModel::Phong) {
        const Vec3<Real> r = Real(2) * glm::dot(n, l) * n - l;
        cosine = std::max(Real(0), glm::dot(r, v));
    } else {
        const Vec3<Real> h = l + v;
        const Real length = glm::length(h);
        if (!(length > 0)) return 0;
        cosine = std::max(Real(0), glm::dot(n, h) / length);
    }
    return std::pow(cosine, Real(ns));
}

}  // namespace luz::ref
