// Image textures for materials (JSON "image" textures and MTL map_Kd).
#pragma once

#include "scene.h"

#include <string>

namespace luz {

// Reads `path` (PNG through libpng, other formats through OpenImageIO) into a Texture of linear
// RGB floats (PNGs and other 8-bit files are sRGB-decoded, float files taken as linear; grey
// images are spread to RGB, alpha is dropped).
// `where` prefixes error messages (e.g. "scene.json: /textures/wood/file"). Throws UserError
// when the file is missing, not an image, or larger than limits::kMaxTextureSide on a side.
Texture load_image_texture(const std::string& path, const std::string& where);

}  // namespace luz
