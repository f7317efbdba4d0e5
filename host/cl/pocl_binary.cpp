#include "cl/pocl_binary.h"

#include "cl/little_endian.h"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace luz {
namespace {

// PoCL 3.1's lib/CL/pocl_binary.c: the header is the magic, the device id (u64), the format
// version (u32), the kernel count (u32), flags (u64), the root-entry count (u32) and the
// program's build hash (41 bytes: "XY/" and 37 letters A-P, then a NUL; PoCL's cache folder is
// named by it). Integers are little-endian.
constexpr std::string_view magic{"poclbin\0", 8};
constexpr std::uint32_t known_version = 9;
constexpr std::size_t version_at = 16, kernels_at = 20, roots_at = 32, hash_at = 36, hash_bytes = 41;
constexpr std::size_t header_bytes = hash_at + hash_bytes;
constexpr std::string_view bitcode_path = "/program.bc";
constexpr std::string_view marker_path = "/luz-no-program.bc";

// Bounds-checked little-endian reads over the binary; any read past the end fails the whole parse.
class Reader {
public:
    Reader(std::span<const unsigned char> bytes, std::size_t at = 0) : bytes_(bytes), at_(at) {}

    template <typename T>
    std::optional<T> number() {
        if (at_ > bytes_.size() || bytes_.size() - at_ < sizeof(T)) return std::nullopt;
        const T value = static_cast<T>(get_le(bytes_.data() + at_, sizeof(T)));
        at_ += sizeof(T);
        return value;
    }
    // A u32 length and that many bytes, as PoCL writes strings and file contents.
    std::optional<std::string_view> counted() {
        const std::optional<std::uint32_t> n = number<std::uint32_t>();
        if (!n || bytes_.size() - at_ < *n) return std::nullopt;
        std::string_view text(reinterpret_cast<const char*>(bytes_.data() + at_), *n);
        at_ += *n;
        return text;
    }
    std::size_t at() const { return at_; }
    bool at_end() const { return at_ == bytes_.size(); }

private:
    std::span<const unsigned char> bytes_;
    std::size_t at_;
};

struct File {
    std::string_view path, content;
};

// The files of one serialised folder, which fills exactly `bytes` from the reader's place.
std::optional<std::vector<File>> read_files(std::span<const unsigned char> all, std::size_t from, std::uint64_t bytes) {
    if (from > all.size() || all.size() - from < bytes) return std::nullopt;
    Reader r(all.subspan(from, bytes));
    std::vector<File> files;
    while (!r.at_end()) {
        const std::optional<std::string_view> path = r.counted();
        const std::optional<std::string_view> content = path ? r.counted() : std::nullopt;
        if (!content || path->empty()) return std::nullopt;
        files.push_back({*path, *content});
    }
    return files;
}

void append_le(std::vector<unsigned char>& out, std::uint64_t v, int bytes) {
    out.resize(out.size() + bytes);
    put_le(out.data() + out.size() - bytes, v, bytes);
}
void put_counted(std::vector<unsigned char>& out, std::string_view text) {
    append_le(out, text.size(), 4);
    out.insert(out.end(), text.begin(), text.end());
}

bool is_pocl_hash(std::span<const unsigned char> h) {
    for (std::size_t i = 0; i + 1 < hash_bytes; ++i)
        if (i == 2 ? h[i] != '/' : (h[i] < 'A' || h[i] > 'P')) return false;
    return h[hash_bytes - 1] == 0;
}

// A build hash of PoCL's shape made from Luz's key: letters A-P for its nibbles.
void write_own_hash(unsigned char* h, const Digest& key) {
    std::size_t nibble = 0;
    for (std::size_t i = 0; i + 1 < hash_bytes; ++i) {
        if (i == 2) {
            h[i] = '/';
            continue;
        }
        const unsigned char byte = key[nibble / 2];
        h[i] = static_cast<unsigned char>('A' + ((nibble % 2 == 0) ? byte >> 4 : byte & 15));
        ++nibble;
    }
    h[hash_bytes - 1] = 0;
}

// One kernel's record: its size, the size of its cache folder's files (the record's last bytes)
// and its name. True when the folder holds a non-empty generic work-group function.
std::optional<std::size_t> kernel_record_with_generic_function(std::span<const unsigned char> all, std::size_t at) {
    Reader r(all, at);
    const std::optional<std::uint64_t> record = r.number<std::uint64_t>();
    const std::optional<std::uint64_t> files_bytes = r.number<std::uint64_t>();
    const std::optional<std::uint32_t> arginfo = r.number<std::uint32_t>();
    const std::optional<std::string_view> name = arginfo ? r.counted() : std::nullopt;
    if (!name || name->empty() || *record > all.size() - at || *files_bytes > *record ||
        r.at() - at > *record - *files_bytes)
        return std::nullopt;
    const std::optional<std::vector<File>> files = read_files(all, at + *record - *files_bytes, *files_bytes);
    if (!files) return std::nullopt;
    std::string generic;  // "/<name>/0-0-0/<name>.so", appended piece by piece (GCC 12 warns on a chain of +)
    generic.append("/").append(*name).append("/0-0-0/").append(*name).append(".so");
    for (const File& f : *files)
        if (f.path == generic && !f.content.empty()) return static_cast<std::size_t>(*record);
    return std::nullopt;
}

}  // namespace

std::vector<unsigned char> pocl_binary_without_bitcode(std::span<const unsigned char> binary, const Digest& key) {
    if (binary.size() < header_bytes || std::memcmp(binary.data(), magic.data(), magic.size()) != 0) return {};
    Reader header(binary, version_at);
    if (header.number<std::uint32_t>() != known_version) return {};
    Reader counts(binary, kernels_at);
    const std::uint32_t kernels = *counts.number<std::uint32_t>();
    Reader roots_reader(binary, roots_at);
    const std::uint32_t roots = *roots_reader.number<std::uint32_t>();
    if (kernels == 0 || roots == 0 || !is_pocl_hash(binary.subspan(hash_at, hash_bytes))) return {};

    std::vector<unsigned char> out(binary.begin(), binary.begin() + header_bytes);
    write_own_hash(out.data() + hash_at, key);

    // The root entries (program.bc among them), each a u64 size and its files.
    std::size_t at = header_bytes;
    int bitcode_files = 0;
    for (std::uint32_t i = 0; i < roots; ++i) {
        Reader r(binary, at);
        const std::optional<std::uint64_t> bytes = r.number<std::uint64_t>();
        const std::optional<std::vector<File>> files = bytes ? read_files(binary, r.at(), *bytes) : std::nullopt;
        if (!files || files->empty()) return {};
        std::vector<unsigned char> entry;
        for (const File& f : *files) {
            const bool bitcode = f.path == bitcode_path;
            bitcode_files += bitcode;
            put_counted(entry, bitcode ? marker_path : f.path);
            put_counted(entry, bitcode ? std::string_view() : f.content);
        }
        append_le(out, entry.size(), 8);
        out.insert(out.end(), entry.begin(), entry.end());
        at = r.at() + *bytes;
    }
    if (bitcode_files != 1) return {};

    // The kernels' records, unchanged, once each is known to hold what PoCL runs.
    const std::size_t kernels_from = at;
    for (std::uint32_t i = 0; i < kernels; ++i) {
        const std::optional<std::size_t> record = kernel_record_with_generic_function(binary, at);
        if (!record) return {};
        at += *record;
    }
    if (at != binary.size()) return {};
    out.insert(out.end(), binary.begin() + kernels_from, binary.end());
    return out;
}

}  // namespace luz
