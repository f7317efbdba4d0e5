// PNG files through libpng itself: one small library, where OpenImageIO's dependency graph
// costs a quarter of a second of loading in every process that writes an image.
#pragma once

#include "image/image.h"

#include <cstddef>
#include <string>

namespace luz {

// Writes `image` as an RGB PNG (RGBA when it has alpha, which is stored linear) of 8 or 16 bits
// per sample, encoded by encoding.h's rule.
// Throws ImageFileError.
void write_png(const std::string& path, const Image& image, int bit_depth, bool linear);

struct PngContents {
    Image image;             // samples scaled to [0, 1] as OpenImageIO scales them: s·(1/255) or s·(1/65535)
    int bit_depth = 8;       // 8 or 16 (1, 2 and 4-bit files are expanded to 8)
    bool has_alpha = false;  // the file had an alpha channel: in image.alpha
};

// Whether the file starts with PNG's signature (what read_image goes by, not the extension).
bool has_png_signature(const std::string& path);

// Reads any PNG as RGB: palettes and grey expanded, an alpha channel into Image::alpha (tRNS
// transparency dropped), no colour conversion. At most max_pixels pixels. Throws ImageFileError.
PngContents read_png(const std::string& path, std::size_t max_pixels);

}  // namespace luz
