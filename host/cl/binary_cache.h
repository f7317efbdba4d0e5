// The persistent program-binary cache: where it lives, its key, and its entry files.
//
// An entry is <dir>/<hex key>.clbin:
//   offset  0  8 bytes  magic "LUZCLBIN"
//           8  u32      cache format version (little-endian)
//          12  u32      header size (88)
//          16  32 bytes key (SHA-256, see cache_key)
//          48  u64      payload size in bytes
//          56  32 bytes SHA-256 of the payload
//          88  payload: the program binary as clGetProgramInfo(CL_PROGRAM_BINARIES) gave it, or
//              for PoCL the same without its LLVM bitcode (pocl_binary.h)
// Everything is checked on load; a bad entry is reported as Corrupt (the caller deletes it and
// builds from source). Entries are written to a temporary name in the same folder and renamed,
// so a reader never sees half an entry.
#pragma once

#include "cl/sha256.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace luz {

// Bump when the entry layout or the key's contents change: old entries then simply miss.
constexpr std::uint32_t cache_format_version = 2;  // 2: PoCL binaries without bitcode
constexpr std::size_t cache_header_bytes = 88;

struct CacheOptions {
    bool enabled = true;  // false: --no-cache
    std::string dir;      // empty: LUZ_CACHE_DIR, else $XDG_CACHE_HOME/luz, else ~/.cache/luz
};

// The folder the options name, or nothing (with the reason in why_not) when caching is off or
// no folder can be named. Relative folders are refused: they would depend on the working directory.
std::optional<std::filesystem::path> cache_dir(const CacheOptions& options, std::string& why_not);

// What a cached binary depends on.
struct CacheKeyParts {
    std::string source, options;
    std::string platform_name, platform_version;
    std::string device_name, device_version, driver_version;
    std::string binary_form;  // how the payload is kept: empty as the driver gives it (pocl_binary.h)
};
Digest cache_key(const CacheKeyParts& parts);

std::filesystem::path cache_entry_path(const std::filesystem::path& dir, const Digest& key);

// The bytes of an entry file.
std::vector<unsigned char> encode_cache_entry(const Digest& key, std::span<const unsigned char> binary);

struct CacheLoad {
    enum class Status { Missing, Ok, Corrupt } status = Status::Missing;
    std::vector<unsigned char> binary;  // when Ok
    std::string problem;                // when Corrupt: what is wrong, for the warning
};
CacheLoad load_cache_entry(const std::filesystem::path& file, const Digest& key);

// Writes the entry atomically; returns what went wrong, or an empty string.
std::string store_cache_entry(const std::filesystem::path& dir, const Digest& key,
                              std::span<const unsigned char> binary);

}  // namespace luz
