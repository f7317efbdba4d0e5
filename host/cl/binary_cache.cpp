#include "cl/binary_cache.h"

#include "cl/little_endian.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace luz {

namespace {

constexpr char magic[8] = {'L', 'U', 'Z', 'C', 'L', 'B', 'I', 'N'};
// A program binary larger than this is a corrupt header, not a program (and must not become a
// huge allocation).
constexpr std::uint64_t max_payload_bytes = 1ull << 30;

std::optional<std::filesystem::path> absolute_or_refuse(const std::string& dir, const char* what,
                                                        std::string& why_not) {
    const std::filesystem::path p(dir);
    if (p.is_absolute()) return p;
    why_not = std::string(what) + " \"" + dir + "\" is not an absolute path; not caching";
    return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> cache_dir(const CacheOptions& options, std::string& why_not) {
    if (!options.enabled) {
        why_not = "the program cache is off";
        return std::nullopt;
    }
    if (!options.dir.empty()) return absolute_or_refuse(options.dir, "the cache folder", why_not);
    if (const char* env = std::getenv("LUZ_CACHE_DIR"); env && *env)
        return absolute_or_refuse(env, "LUZ_CACHE_DIR", why_not);
    // The XDG base-directory rules: a relative XDG_CACHE_HOME is invalid and ignored.
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg && std::filesystem::path(xdg).is_absolute())
        return std::filesystem::path(xdg) / "luz";
    if (const char* home = std::getenv("HOME"); home && *home && std::filesystem::path(home).is_absolute())
        return std::filesystem::path(home) / ".cache" / "luz";
    why_not = "neither LUZ_CACHE_DIR, XDG_CACHE_HOME nor HOME names a folder; not caching";
    return std::nullopt;
}

Digest cache_key(const CacheKeyParts& parts) {
    Sha256 h;
    h.add_field("luz program cache").add_field(std::to_string(cache_format_version));
    h.add_field(parts.source).add_field(parts.options);
    h.add_field(parts.platform_name).add_field(parts.platform_version);
    h.add_field(parts.device_name).add_field(parts.device_version).add_field(parts.driver_version);
    h.add_field(parts.binary_form);
    return h.finish();
}

std::filesystem::path cache_entry_path(const std::filesystem::path& dir, const Digest& key) {
    return dir / (hex(key) + ".clbin");
}

std::vector<unsigned char> encode_cache_entry(const Digest& key, std::span<const unsigned char> binary) {
    // Sized once and filled in place (GCC 12 misreads reserve + insert here as an overflow).
    std::vector<unsigned char> out(cache_header_bytes + binary.size());
    unsigned char* p = out.data();
    std::memcpy(p, magic, sizeof magic);
    put_le(p + 8, cache_format_version, 4);
    put_le(p + 12, cache_header_bytes, 4);
    std::memcpy(p + 16, key.data(), key.size());
    put_le(p + 48, binary.size(), 8);
    const Digest sum = sha256(binary.data(), binary.size());
    std::memcpy(p + 56, sum.data(), sum.size());
    if (!binary.empty()) std::memcpy(p + cache_header_bytes, binary.data(), binary.size());
    return out;
}

CacheLoad load_cache_entry(const std::filesystem::path& file, const Digest& key) {
    CacheLoad r;
    // The size comes from the opened file, not from a path lookup before it: another process
    // may rename a new entry into place between the two.
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in.is_open()) return r;  // no entry (or one that vanished meanwhile): a miss
    const std::streamoff end = in.tellg();
    if (end < 0) return r;
    const auto size = static_cast<std::uint64_t>(end);
    in.seekg(0);
    auto corrupt = [&](std::string problem) {
        r.status = CacheLoad::Status::Corrupt;
        r.problem = std::move(problem);
        r.binary.clear();
        return r;
    };
    if (size < cache_header_bytes) return corrupt("shorter than its header (" + std::to_string(size) + " bytes)");
    if (size - cache_header_bytes > max_payload_bytes)
        return corrupt("implausibly large (" + std::to_string(size) + " bytes)");

    unsigned char header[cache_header_bytes];
    if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return corrupt("unreadable header");
    if (std::memcmp(header, magic, sizeof magic) != 0) return corrupt("not a Luz cache entry (bad magic)");
    if (get_le(header + 8, 4) != cache_format_version)
        return corrupt("cache format version " + std::to_string(get_le(header + 8, 4)));
    if (get_le(header + 12, 4) != cache_header_bytes) return corrupt("unexpected header size");
    if (std::memcmp(header + 16, key.data(), key.size()) != 0) return corrupt("its key does not match its name");
    const std::uint64_t payload = get_le(header + 48, 8);
    if (payload != size - cache_header_bytes)
        return corrupt("payload is " + std::to_string(size - cache_header_bytes) + " bytes, header says " +
                       std::to_string(payload) + " (truncated?)");

    r.binary.resize(static_cast<std::size_t>(payload));
    if (!in.read(reinterpret_cast<char*>(r.binary.data()), static_cast<std::streamsize>(payload)))
        return corrupt("unreadable payload");
    const Digest sum = sha256(r.binary.data(), r.binary.size());
    if (std::memcmp(header + 56, sum.data(), sum.size()) != 0) return corrupt("payload checksum mismatch");
    r.status = CacheLoad::Status::Ok;
    return r;
}

std::string store_cache_entry(const std::filesystem::path& dir, const Digest& key,
                              std::span<const unsigned char> binary) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return "cannot create the cache folder " + dir.string() + ": " + ec.message();

    // Unique per process and per call, in the same folder so that the rename is atomic.
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path final_path = cache_entry_path(dir, key);
    const std::filesystem::path temp = final_path.string() + ".tmp." + std::to_string(::getpid()) + "." +
                                       std::to_string(counter.fetch_add(1)) + "." +
                                       std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
    const std::vector<unsigned char> bytes = encode_cache_entry(key, binary);
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) {
            std::filesystem::remove(temp, ec);
            return "cannot write the cache entry " + temp.string();
        }
    }
    std::filesystem::rename(temp, final_path, ec);
    if (ec) {
        const std::string why = ec.message();
        std::filesystem::remove(temp, ec);
        return "cannot move the cache entry into place at " + final_path.string() + ": " + why;
    }
    return {};
}

}  // namespace luz
