#include "image/metrics.h"

#include "util/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace luz {

void ErrorAccumulator::add(int x, int y, const float* a, const float* b) {
    ++m_.pixels;
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
        if (!std::isfinite(a[c]) || !std::isfinite(b[c])) {
            ++m_.non_finite;
            return;
        }
        const double d = std::fabs(static_cast<double>(a[c]) - static_cast<double>(b[c]));
        sum_sq_ += d * d;
        worst = std::max(worst, d);
    }
    if (worst > m_.tolerance) ++over_;
    if (worst > m_.max_abs || m_.worst_x < 0) {
        if (worst > m_.max_abs) m_.max_abs = worst;
        m_.worst_x = x;
        m_.worst_y = y;
    }
}

ErrorMetrics ErrorAccumulator::result() const {
    ErrorMetrics m = m_;
    const std::size_t finite = m.pixels - m.non_finite;
    if (finite > 0) {
        const double mse = sum_sq_ / (3.0 * static_cast<double>(finite));
        m.rmse = std::sqrt(mse);
        m.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
        m.fraction_over = static_cast<double>(over_) / static_cast<double>(m.pixels);
    }
    return m;
}

ErrorMetrics compare_images(const Image& a, const Image& b, double tolerance) {
    if (a.width != b.width || a.height != b.height)
        throw InternalError("compare_images: sizes differ (" + std::to_string(a.width) + "x" +
                            std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                            std::to_string(b.height) + ")");
    ErrorAccumulator acc(tolerance);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) acc.add(x, y, a.pixel(x, y), b.pixel(x, y));
    return acc.result();
}

Image difference_image(const Image& a, const Image& b, float gain) {
    Image d(a.width, a.height);
    for (std::size_t i = 0; i < d.rgb.size() && i < b.rgb.size(); ++i) d.rgb[i] = gain * std::fabs(a.rgb[i] - b.rgb[i]);
    return d;
}

std::string ErrorMetrics::summary() const {
    char buf[256];
    std::snprintf(buf, sizeof buf, "max %.3g at (%d, %d), RMSE %.3g, PSNR %.1f dB, %.3f%% of pixels over %.3g", max_abs,
                  worst_x, worst_y, rmse, psnr, 100.0 * fraction_over, tolerance);
    std::string s = buf;
    if (non_finite) s += ", " + std::to_string(non_finite) + " non-finite pixels";
    return s;
}

}  // namespace luz
