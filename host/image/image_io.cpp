#include "image_io.h"

#include "image/oiio_module.h"
#include "util/error.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>

namespace luz {

float srgb_encode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

namespace {

constexpr const char* kModuleName = "libluz_oiio.so";

struct Module {
    luz_oiio_write_fn write = nullptr;
    luz_oiio_read_fn read = nullptr;
};

// The module beside the executable (an installed or copied luz), else where this build put it
// (tests and benchmarks live in other folders of the build tree). Never the working directory.
std::vector<std::filesystem::path> module_candidates() {
    std::vector<std::filesystem::path> out;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) out.push_back(exe.parent_path() / kModuleName);
#ifdef LUZ_OIIO_MODULE_PATH
    out.emplace_back(LUZ_OIIO_MODULE_PATH);
#endif
    return out;
}

const Module& module() {
    static Module m;
    static std::once_flag once;
    static std::string failure;
    std::call_once(once, [] {
        std::string tried;
        for (const auto& path : module_candidates()) {
            void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle) {
                tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
                continue;
            }
            m.write = reinterpret_cast<luz_oiio_write_fn>(dlsym(handle, "luz_oiio_write"));
            m.read = reinterpret_cast<luz_oiio_read_fn>(dlsym(handle, "luz_oiio_read"));
            if (m.write && m.read) return;  // kept loaded for the life of the process
            tried += "; " + path.string() + " lacks the luz_oiio_* functions";
        }
        failure = "cannot load the image module " + std::string(kModuleName) + " (" + tried + ")";
    });
    if (!m.write) throw InternalError(failure);
    return m;
}

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

void check_output_path(const std::string& path) {
    if (path == "/dev/null") return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw UserError(path, 0, "is a directory, not an image file");
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
        throw UserError(path, 0, "cannot write: the folder " + parent.string() +
                                     (!ec || ec == std::errc::no_such_file_or_directory ? std::string(" does not exist")
                                                                                        : ": " + ec.message()));
}

void write_image(const std::string& path, const Image& image, bool linear_png) {
    if (path == "/dev/null") return;
    check_output_path(path);
    const std::string ext = lower_extension(path);
    const bool floating = ext == ".exr" || ext == ".hdr" || ext == ".pfm";
    char error[512] = "";
    int rc;
    if (floating) {
        rc = module().write(path.c_str(), image.width, image.height, 1, image.rgb.data(), error, sizeof error);
    } else {
        std::vector<std::uint8_t> bytes(image.rgb.size());
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            const float c = std::clamp(image.rgb[i], 0.0f, 1.0f);  // NaN clamps to 0 on no platform: films hold none
            const float v = linear_png ? c : srgb_encode(c);
            bytes[i] = static_cast<std::uint8_t>(std::lround(255.0f * v));
        }
        rc = module().write(path.c_str(), image.width, image.height, 0, bytes.data(), error, sizeof error);
    }
    if (rc != 0) throw UserError(path, 0, error);
}

Image read_image(const std::string& path, bool linear) {
    int w = 0, h = 0, is_8bit = 0;
    float* pixels = nullptr;
    char error[512] = "";
    if (module().read(path.c_str(), 1LL << 28, &w, &h, &is_8bit, &pixels, error, sizeof error) != 0)
        throw UserError(path, 0, error);
    std::unique_ptr<float, decltype(&std::free)> owned(pixels, &std::free);
    Image image(w, h);
    const bool decode = !linear && is_8bit;
    for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = decode ? srgb_decode(pixels[i]) : pixels[i];
    return image;
}

}  // namespace luz
