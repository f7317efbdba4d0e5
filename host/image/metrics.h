// How far one image (or a sample of its pixels) is from another: the metrics every comparison
// in Luz states (cross-check tests, `luz verify`, the speed-against-error report).
// Values are linear and unclamped; PSNR takes a peak of 1.
#pragma once

#include "image.h"

#include <cstddef>
#include <string>
#include <vector>

namespace luz {

struct ErrorMetrics {
    std::size_t pixels = 0;
    double max_abs = 0.0;        // largest channel difference
    double rmse = 0.0;           // over all channels of all pixels
    double psnr = 0.0;           // 10·log10(1/MSE), +inf when identical
    double fraction_over = 0.0;  // pixels whose largest channel difference exceeds `tolerance`
    double tolerance = 1.0 / 255.0;
    int worst_x = -1, worst_y = -1;  // where max_abs is
    std::size_t non_finite = 0;      // pixels with NaN or Inf in either image

    std::string summary() const;  // "max 1.2e-05, RMSE 3.4e-07, PSNR 129.4 dB, 0.00% over 1/255"
};

// Accumulates pixel pairs one at a time (for sampled comparisons).
class ErrorAccumulator {
public:
    explicit ErrorAccumulator(double tolerance = 1.0 / 255.0) { m_.tolerance = tolerance; }
    void add(int x, int y, const float* a, const float* b);
    ErrorMetrics result() const;

private:
    ErrorMetrics m_;
    double sum_sq_ = 0.0;
    std::size_t over_ = 0;
};

// Both images must have the same size (an InternalError otherwise).
ErrorMetrics compare_images(const Image& a, const Image& b, double tolerance = 1.0 / 255.0);

// |a − b| per channel, scaled by `gain` (for looking at small differences).
Image difference_image(const Image& a, const Image& b, float gain = 1.0f);

}  // namespace luz
