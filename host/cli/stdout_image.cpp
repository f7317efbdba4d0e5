#include "cli/stdout_image.h"

#include "util/error.h"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace luz::cli {

namespace {

// A folder only this process writes in, removed with everything in it.
class TempFolder {
public:
    TempFolder() {
        std::string pattern = (std::filesystem::temp_directory_path() / "luz-stdout.XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw UserError("-o -: cannot make a temporary folder: " + std::string(std::strerror(errno)));
        path_ = pattern;
    }
    ~TempFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace

std::string stdout_image_name(const std::string& format) {
    if (format.empty()) throw UserError("-o -: standard output needs --format (png, exr, or another image extension)");
    for (char ch : format)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
            throw UserError("--format: expected an image extension such as png or exr, not '" + format + "'");
    return "image." + format;
}

void check_stdout_image(const std::string& format, const WriteOptions& options) {
    check_output_path(stdout_image_name(format), options);
}

void write_image_to_stdout(const std::string& format, const Image& image, const WriteOptions& options) {
    const TempFolder folder;
    const std::filesystem::path file = folder.path() / stdout_image_name(format);
    write_image(file.string(), image, options);
    std::ifstream in(file, std::ios::binary);
    std::cout << in.rdbuf();
    std::cout.flush();
    if (!in || !std::cout) throw UserError("-o -: cannot write the image to standard output");
}

}  // namespace luz::cli
