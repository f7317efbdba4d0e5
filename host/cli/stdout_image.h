// `luz render -o -`: the image on standard output, in the format --format names (png, exr, or
// another extension OpenImageIO writes), for pipes (`luz render -o - --format png | display`).
#pragma once

#include "image/image.h"
#include "image/image_io.h"

#include <string>

namespace luz::cli {

// The file name whose extension stands for `format` ("png" -> "image.png"); a UserError naming
// --format when it is empty or not a plain extension.
std::string stdout_image_name(const std::string& format);

// Checks what write_image would check for that format, before the render.
void check_stdout_image(const std::string& format, const WriteOptions& options);

// Encodes the image into a private temporary folder as write_image would, then copies the bytes
// to standard output (an encoder needs a file: OpenEXR and OpenImageIO seek).
void write_image_to_stdout(const std::string& format, const Image& image, const WriteOptions& options);

}  // namespace luz::cli
