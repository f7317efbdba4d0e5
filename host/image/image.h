// A film of linear RGB floats (and, when asked for, its coverage) and what is done with one: written to disk (PNG sRGB
// or linear, EXR linear float) and compared with another (the metrics the cross-checks assert on).
#pragma once

#include "util/large_memory.h"

#include <cstddef>
#include <string>
#include <vector>

namespace luz {

struct Image {
    int width = 0;
    int height = 0;
    // Large vectors (util/large_memory.h): a 1080p image is 25 MB a render fills once.
    LargeVector<float> rgb;  // width·height·3, row 0 at the top
    // Coverage (luz render --alpha): width·height values, the fraction of each pixel's eye rays
    // that hit a surface (0: background only). Empty unless asked for; the writers add an alpha
    // channel when it is not.
    LargeVector<float> alpha;

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0.0f) {}
    float* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
    const float* pixel(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
    bool has_alpha() const { return !alpha.empty(); }
    void add_alpha() { alpha.assign(static_cast<std::size_t>(width) * height, 0.0f); }
};

}  // namespace luz
