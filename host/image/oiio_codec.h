// The formats Luz leaves to OpenImageIO (writing anything but PNG and EXR, reading anything but
// PNG), through its module (oiio_module.h), loaded the first time one of these is called.
#pragma once

#include "image/image.h"

#include <string>

namespace luz {

// Writes width·height·channels samples (3: RGB, 4: RGBA): floats when `floating`, else bytes. The
// format follows the extension of `path`. Throws ImageFileError; InternalError when the module
// cannot be loaded.
void oiio_write(const std::string& path, int width, int height, int channels, bool floating, const void* samples);

struct OiioContents {
    Image image;  // RGB floats (and alpha, when the file has it), integer formats scaled to [0, 1]
    bool is_8bit = false;
};
OiioContents oiio_read(const std::string& path, long long max_pixels);

}  // namespace luz
