// What the image tests share: films with the values that matter to an encoder, and file bytes.
// Each test writes into own_test_dir("image", true).
#pragma once

#include "image/image.h"
#include "util/test_dir.h"

#include <filesystem>
#include <string>

namespace luz::test {

// A width×height film whose samples run through the values an encoder must get right: below 0,
// 0, the sRGB knee (0.0031308), every 8-bit rounding boundary's neighbours, 1 and above, in a
// seeded order.
Image encoder_film(int width, int height);

std::string file_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::string& bytes);

}  // namespace luz::test
