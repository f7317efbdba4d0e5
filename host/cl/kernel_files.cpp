// Where kernel files come from: the embedded table, or a kernels/ folder on disk.
#include "cl/kernel_source.h"

#include "util/error.h"

#include <cstdlib>
#include <fstream>
#include <system_error>

namespace luz {

namespace {

// A kernel file larger than this is not a kernel file (and must not become a huge allocation).
constexpr std::uintmax_t max_kernel_file_bytes = 16u << 20;

// A relative LUZ_KERNEL_DIR is taken from the executable's folder, never the working directory.
std::filesystem::path executable_dir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec)
        throw UserError(
            "LUZ_KERNEL_DIR: a relative path needs the executable's folder, which /proc/self/exe does not give; use an "
            "absolute path");
    return exe.parent_path();
}

}  // namespace

std::span<const EmbeddedFile> embedded_kernels() { return {luz_embedded_kernels, luz_embedded_kernels_count}; }

KernelFiles KernelFiles::embedded(std::span<const EmbeddedFile> table) {
    KernelFiles f;
    f.table_ = table;
    return f;
}

KernelFiles KernelFiles::directory(std::filesystem::path kernels_dir) {
    if (kernels_dir.is_relative()) kernels_dir = executable_dir() / kernels_dir;
    KernelFiles f;
    f.dir_ = kernels_dir.lexically_normal();
    return f;
}

KernelFiles KernelFiles::from_environment() {
    if (const char* dir = std::getenv("LUZ_KERNEL_DIR"); dir && *dir) return directory(dir);
    return embedded(embedded_kernels());
}

std::string KernelFiles::location(const std::string& name) const {
    if (dir_.empty()) return name;
    // name is "kernels/<path>"; the folder is kernels/ itself.
    return (dir_ / name.substr(name.find('/') + 1)).string();
}

std::optional<std::string> KernelFiles::read(const std::string& name) const {
    if (dir_.empty()) {
        for (const EmbeddedFile& f : table_)
            if (name == f.name) return std::string(f.text, f.size);
        return std::nullopt;
    }
    const std::filesystem::path path = location(name);
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || status.type() == std::filesystem::file_type::not_found) return std::nullopt;
    if (status.type() != std::filesystem::file_type::regular) throw UserError(path.string() + ": not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw UserError(path.string() + ": cannot read: " + ec.message());
    if (size > max_kernel_file_bytes)
        throw UserError(path.string() + ": too large for a kernel file (" + std::to_string(size) + " bytes)");
    std::ifstream in(path, std::ios::binary);
    if (!in.is_open()) throw UserError(path.string() + ": cannot open");
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size)) throw UserError(path.string() + ": cannot read");
    return text;
}

}  // namespace luz
