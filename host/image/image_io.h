// Writing and reading films through OpenImageIO. The format follows the file extension:
// .png 8-bit (sRGB-encoded unless linear), .exr linear 32-bit float; other extensions that
// OpenImageIO writes are accepted with the PNG rules for 8-bit formats.
#pragma once

#include "image.h"

#include <string>

namespace luz {

// Linear value -> sRGB-encoded value, both in [0, 1] (IEC 61966-2-1).
float srgb_encode(float linear);
float srgb_decode(float encoded);

// Throws a UserError when `path` cannot be an output image (a directory, or in a folder that
// does not exist): the render command checks before it renders.
void check_output_path(const std::string& path);

// Writes `image`; throws UserError naming the file when it cannot be written.
// `linear_png`: 8-bit outputs hold round(255·clamp(c, 0, 1)) instead of sRGB-encoded values.
// Writing to /dev/null writes nothing and succeeds.
void write_image(const std::string& path, const Image& image, bool linear_png = false);

// Reads an image as linear RGB (8-bit files are sRGB-decoded unless `linear`); throws UserError.
Image read_image(const std::string& path, bool linear = false);

}  // namespace luz
