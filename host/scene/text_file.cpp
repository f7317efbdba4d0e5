#include "text_file.h"

#include "limits.h"
#include "util/error.h"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace luz {

namespace fs = std::filesystem;

void require_regular_file(const std::string& path, const std::string& what_for) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    const std::string prefix = what_for.empty() ? path : what_for + " " + path;
    if (ec || !fs::exists(st)) {
        throw UserError(prefix + ": cannot read: " + (ec ? ec.message() : std::string("no such file")));
    }
    if (fs::is_directory(st)) throw UserError(prefix + ": cannot read: it is a directory");
    if (!fs::is_regular_file(st)) throw UserError(prefix + ": cannot read: not a regular file");
}

std::string read_text_file(const std::string& path) {
    require_regular_file(path, "");
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec) throw UserError(path + ": cannot read: " + ec.message());
    if (size > limits::kMaxFileBytes) {
        throw UserError(path + ": cannot read: " + std::to_string(size) + " bytes is more than the " +
                        std::to_string(limits::kMaxFileBytes) + " a scene file may have");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UserError(path + ": cannot read: permission denied or I/O error");
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size)) {
        throw UserError(path + ": cannot read: the file changed or an I/O error occurred while reading");
    }
    return text;
}

std::string_view without_utf8_bom(std::string_view text) {
    constexpr std::string_view kBom = "\xEF\xBB\xBF";
    if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
    return text;
}

std::string parent_folder(const std::string& path) { return fs::path(path).parent_path().string(); }

std::string resolve_path(const std::string& base_dir, const std::string& relative) {
    const fs::path p(relative);
    if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
    return (fs::path(base_dir) / p).lexically_normal().string();
}

}  // namespace luz
