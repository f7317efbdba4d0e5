// A file embedded in the binary at build time by cmake/embed.cmake.
#pragma once

#include <cstddef>

namespace luz {

struct EmbeddedFile {
    const char* name;  // e.g. "kernels/geom/sphere.h"
    const char* text;
    std::size_t size;
};

}  // namespace luz
