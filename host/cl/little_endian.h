// Little-endian integers in byte buffers, whatever the host's order: the program cache's entry
// header (binary_cache.cpp) and PoCL's binaries (pocl_binary.cpp) are both written so.
#pragma once

#include <cstdint>

namespace luz {

inline void put_le(unsigned char* p, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}

inline std::uint64_t get_le(const unsigned char* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    return v;
}

}  // namespace luz
