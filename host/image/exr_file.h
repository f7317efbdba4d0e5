// OpenEXR files through the OpenEXR library itself (not OpenImageIO, whose dependency graph
// costs a quarter of a second of loading in every process that writes an image).
#pragma once

#include "image/image.h"

#include <string>

namespace luz {

// Writes `image` as linear RGB (RGBA when it has alpha), 32-bit float samples (the film's values exactly) or 16-bit
// half (rounded to nearest), ZIP-compressed scanlines. Throws ImageFileError.
void write_exr(const std::string& path, const Image& image, bool half);

}  // namespace luz
