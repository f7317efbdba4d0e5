// Image comparisons with stated metrics (max abs, RMSE, PSNR, the
// fraction of pixels over 1/255), thresholds a test asserts, and on failure the two images and a
// difference image written under LUZ_TEST_OUTPUT_DIR, their paths in the failure message.
#pragma once

#include "image/image.h"
#include "image/metrics.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace luz::test {

struct ImageThresholds {
    double min_psnr = 60.0;          // dB over the whole image
    double max_abs = 1.0;            // largest channel difference
    double max_fraction_over = 0.0;  // of pixels whose largest channel difference exceeds 1/255
};

// Pixels (or channels) that are NaN or ±Inf.
std::size_t non_finite_values(const Image& image);

// "<LUZ_TEST_OUTPUT_DIR>/<area>/<name>" with the folder made.
std::string output_file(const std::string& area, const std::string& name);

// Writes <stem>.kernel.exr, <stem>.reference.exr (linear float: the values compared), the same
// two as sRGB PNGs for looking at, and <stem>.difference.png (|a − b| × 16, sRGB-encoded) under
// LUZ_TEST_OUTPUT_DIR/<area>/, and returns a line naming them.
std::string save_comparison(const std::string& area, const std::string& stem, const Image& kernel,
                            const Image& reference);

// Compares and asserts: no non-finite value in either image, then every threshold. On any
// failure the images are saved and their paths printed with the metrics.
::testing::AssertionResult images_agree(const std::string& area, const std::string& stem, const Image& kernel,
                                        const Image& reference, const ImageThresholds& limits,
                                        ErrorMetrics* out = nullptr);

}  // namespace luz::test
