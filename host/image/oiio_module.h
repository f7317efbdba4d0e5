// The C interface of the OpenImageIO module (libluz_oiio.so). OpenImageIO pulls in some 250
// shared libraries whose loading costs 0.2–0.3 s at every start of any program linked to it; Luz
// loads this module with dlopen the first time an image is read or written, so that `luz info`,
// `luz devices` and the time to the first pixel do not pay for it.
#pragma once

#include <cstddef>

extern "C" {

// Writes width·height·channels values (floats when `floating`, else bytes): channels 3 (RGB) or
// 4 (RGBA, the 4th the alpha). Returns 0 on success, else writes a message into `error` (at most
// error_size bytes, terminated).
typedef int (*luz_oiio_write_fn)(const char* path, int width, int height, int channels, int floating,
                                 const void* pixels, char* error, std::size_t error_size);

// Reads an image as float RGB: *pixels receives malloc'd width·height·3 floats, and *alpha
// width·height floats when the file has an alpha channel, else null (the caller frees both),
// *is_8bit whether the file holds 8-bit data. At most max_pixels pixels.
typedef int (*luz_oiio_read_fn)(const char* path, long long max_pixels, int* width, int* height, int* is_8bit,
                                float** pixels, float** alpha, char* error, std::size_t error_size);
}
