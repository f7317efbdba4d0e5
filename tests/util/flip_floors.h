// Floors under the fragility probe's excuse (host/verify/fragility.h). The probe says that a
// sample *may* differ; these say how many may, so that a bug which lands where the probe has
// something to excuse (a shadow edge under every bad pixel) still fails. docs/testing.md
// ("Floors under the excuses") has the derivations; in short:
//
// 1. Within the band. A fragile sample has a decision within the float error band of its
//    boundary; float rounding flips it only when the error happens to push it across. Rounding
//    errors are as likely either way (the sign of a rounding is not biased), so each fragile
//    sample flips with probability at most 1/2, whatever the distribution of the error within
//    its bound: the number that differ is at most a binomial(F, 1/2), mean F/2, standard
//    deviation √F/2. Allowing three of them: differing <= F/2 + 1.5·√F. More is a bias: a bug
//    (or an offset) that pushes decisions one way.
//
// 2. Float precision. Where a float implementation of the reference's own algorithms
//    (ref::Renderer<float>) differs from the double reference in N_f samples, correct float
//    kernels differ in about as many: two draws of the same kind of rounding noise. The
//    difference of two such counts has a variance of at most N_k + N_f, so the kernels may
//    differ in N_k <= N_f + 3·√(N_k + N_f) samples; more means they lose precision the float
//    reference does not.
#pragma once

#include <cmath>
#include <cstddef>

namespace luz::test {

inline double band_floor(std::size_t fragile) { return 0.5 * double(fragile) + 1.5 * std::sqrt(double(fragile)); }

inline bool within_band_floor(std::size_t differing, std::size_t fragile) {
    return double(differing) <= band_floor(fragile);
}

inline bool within_precision_floor(std::size_t kernel_differing, std::size_t float_differing) {
    const double k = double(kernel_differing), f = double(float_differing);
    return k <= f + 3.0 * std::sqrt(k + f);
}

}  // namespace luz::test
