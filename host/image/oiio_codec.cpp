#include "image/oiio_codec.h"

#include "image/file_error.h"
#include "image/oiio_module.h"
#include "util/error.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

namespace luz {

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

}  // namespace

void oiio_write(const std::string& path, int width, int height, bool floating, const void* samples) {
    char error[512] = "";
    if (module().write(path.c_str(), width, height, floating ? 1 : 0, samples, error, sizeof error) != 0)
        throw ImageFileError(error);
}

OiioContents oiio_read(const std::string& path, long long max_pixels) {
    int w = 0, h = 0, is_8bit = 0;
    float* pixels = nullptr;
    char error[512] = "";
    if (module().read(path.c_str(), max_pixels, &w, &h, &is_8bit, &pixels, error, sizeof error) != 0)
        throw ImageFileError(error);
    std::unique_ptr<float, decltype(&std::free)> owned(pixels, &std::free);
    OiioContents out;
    out.image = Image(w, h);
    out.image.rgb.assign(pixels, pixels + out.image.rgb.size());
    out.is_8bit = is_8bit != 0;
    return out;
}

}  // namespace luz
