// The floors under `luz verify`'s excuses: what no explanation of fragile pixels can excuse.
//
// The fragility probe (fragility.h) explains a pixel over 1/255 by a decision within float
// rounding of its boundary. One by one that is right, but a check that explains away most of an
// image cannot fail: a ground sphere of radius 1e20 loses the ground in two thirds of the pixels
// and every one of them has a fragile decision (the float ground is nowhere near its double
// place; such a sphere is now refused by validation, and a ground polygon 2e8 across, whose
// float triangles lose half the ground, does the same to the probe). So two floors hold whatever the probe says
// (docs/crosscheck.md, "luz verify"):
//
// 1. The share of sampled pixels over 1/255, explained or not. Correct kernels differ from the
//    reference only where a decision lies within float rounding of its boundary: a thin band
//    around edges, silhouettes and shadow edges. The largest share of such pixels over 1/255 in
//    any correct scene of the catalogue and SPD is balls_s4's 1.2 % of the whole image (its
//    mirror trees hold many boundaries; xc_verify_study's worst of 200 seeds of 1,000 pixels
//    drew 2.4 %). A correct scene may then have at most p = 2.5 % (twice that) of its pixels
//    over, and a sample of n of them holds a binomial(n, p) count: the floor allows its mean
//    and three standard deviations, n·p + 3·√(n·p·(1 − p)): 4.0 % of 1,000 pixels, 17 % of 10.
// 2. The PSNR over all sampled pixels. A legitimately flipped decision changes a pixel by the
//    contrast across the boundary; the floor lets every pixel the share floor allows be off by
//    1/2 in every channel (the largest sample MSE of a correct run in the study, seed/14-cornell-
//    box's 28.0 dB, is a sixth of that): PSNR >= 10·log10(1/(s·(1/2)²)) for the allowed share s:
//    20.0 dB at 1,000 pixels, 13.6 dB at 10.
// Both are far below what the probe-backed verdict asks of the pixels it does not excuse (60 dB);
// they bound what it excuses.
#pragma once

#include <cmath>
#include <cstddef>

namespace luz {

// p above: the share of a correct image's pixels that may legitimately be over 1/255.
constexpr double kLegitimateShareOver = 0.025;
// The error per channel the PSNR floor allows each of those pixels.
constexpr double kLegitimateFlipError = 0.5;

// The largest count of a sample of n pixels that may be over 1/255.
inline double share_floor_count(std::size_t n) {
    const double m = double(n) * kLegitimateShareOver;
    return m + 3.0 * std::sqrt(m * (1.0 - kLegitimateShareOver));
}

// The smallest PSNR (dB) a sample of n pixels may have.
inline double psnr_floor(std::size_t n) {
    if (n == 0) return 0.0;
    const double share = std::fmin(1.0, share_floor_count(n) / double(n));
    return 10.0 * std::log10(1.0 / (share * kLegitimateFlipError * kLegitimateFlipError));
}

}  // namespace luz
