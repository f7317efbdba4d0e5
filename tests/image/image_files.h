// What the image tests share: a folder of their own per test, films with the values that
// matter to an encoder, and file bytes.
#pragma once

#include "image/image.h"

#include <filesystem>
#include <string>

namespace luz::test {

// LUZ_TEST_OUTPUT_DIR/image/<suite>.<test>, emptied.
std::filesystem::path image_test_dir();

// A width×height film whose samples run through the values an encoder must get right: below 0,
// 0, the sRGB knee (0.0031308), every 8-bit rounding boundary's neighbours, 1 and above, in a
// seeded order.
Image encoder_film(int width, int height);

std::string file_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::string& bytes);

}  // namespace luz::test
