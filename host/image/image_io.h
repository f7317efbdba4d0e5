// Writing and reading films. The format follows the file extension: .png (8 or 16-bit,
// sRGB-encoded unless linear) through libpng, .exr (linear float or half) through OpenEXR;
// other extensions OpenImageIO writes go through its module, with the PNG rules for 8-bit
// formats. Every file is written beside its target and renamed over it (replacing_file.h).
#pragma once

#include "image.h"
#include "image/encoding.h"

#include <string>

namespace luz {

struct WriteOptions {
    bool linear = false;  // integer formats hold round(k·clamp(c, 0, 1)) instead of sRGB-encoded values
    int bit_depth = 0;    // 0: the format's own (EXR 32, else 8); PNG takes 8 or 16, EXR 16 (half) or 32
};

// Throws a UserError when `path` cannot be an output image (a directory, or in a folder that
// does not exist) or the options do not fit its format: the render command checks before it
// renders.
void check_output_path(const std::string& path, const WriteOptions& options = {});

// Whether the file's format can carry an alpha channel (Image::alpha): PNG, EXR and TIFF, by
// the extension (luz render --alpha refuses the others before it renders).
bool format_holds_alpha(const std::string& path);

// Writes `image` (with an alpha channel when it has one); throws UserError naming the file when it cannot be written
// (the old file, if any, is then left as it was). Writing to /dev/null writes nothing and succeeds.
void write_image(const std::string& path, const Image& image, const WriteOptions& options = {});

// Reads an image as linear RGB, and its alpha channel into Image::alpha when it has one (8-bit
// files and PNGs of any depth are sRGB-decoded unless `linear`, alpha never); throws UserError. PNGs are read by
// libpng, other formats by OpenImageIO.
Image read_image(const std::string& path, bool linear = false);

}  // namespace luz
