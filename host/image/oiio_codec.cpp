#include "image/oiio_codec.h"

#include "image/file_error.h"
#include "image/oiio_module.h"
#include "util/error.h"

#include <dlfcn.h>

#include <algorithm>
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

// Where the module is looked for, in order (never the working directory):
//  1. beside the binary that holds this code: a luz copied with its module, build/luz and
//     build/libluz.so (the build puts the module beside them);
//  2. by name, which the dynamic loader resolves through the caller's run path: the installed
//     bin/luz and lib/libluz.so ($ORIGIN/../lib/luz, $ORIGIN/luz: cmake/Install.cmake), and the
//     tests and benchmarks of the build tree (the build folder).
std::vector<std::string> module_candidates() {
    std::vector<std::string> out;
    auto beside = [&out](const std::filesystem::path& binary) {
        const std::string path = (binary.parent_path() / kModuleName).string();
        if (std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
    };
    // The library this code is linked into (libluz.so); for the executable itself dladdr may
    // give argv[0], a relative name, so only absolute paths count and /proc/self/exe names it.
    Dl_info info{};
    static const int here = 0;
    if (dladdr(&here, &info) != 0 && info.dli_fname && info.dli_fname[0] == '/') beside(info.dli_fname);
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) beside(exe);
    out.emplace_back(kModuleName);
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
            // The _v2 names carry the channel count and the alpha plane: a module of an older
            // luz, with the first signatures, is refused here instead of called wrongly.
            m.write = reinterpret_cast<luz_oiio_write_fn>(dlsym(handle, "luz_oiio_write_v2"));
            m.read = reinterpret_cast<luz_oiio_read_fn>(dlsym(handle, "luz_oiio_read_v2"));
            if (m.write && m.read) return;  // kept loaded for the life of the process
            tried += "; " + path + " lacks the luz_oiio_*_v2 functions (a module of another luz version?)";
        }
        failure = "cannot load the image module " + std::string(kModuleName) + " (" + tried + ")";
    });
    if (!m.write) throw InternalError(failure);
    return m;
}

}  // namespace

void oiio_write(const std::string& path, int width, int height, int channels, bool floating, const void* samples) {
    char error[512] = "";
    if (module().write(path.c_str(), width, height, channels, floating ? 1 : 0, samples, error, sizeof error) != 0)
        throw ImageFileError(error);
}

OiioContents oiio_read(const std::string& path, long long max_pixels) {
    int w = 0, h = 0, is_8bit = 0;
    float* pixels = nullptr;
    float* alpha = nullptr;
    char error[512] = "";
    if (module().read(path.c_str(), max_pixels, &w, &h, &is_8bit, &pixels, &alpha, error, sizeof error) != 0)
        throw ImageFileError(error);
    std::unique_ptr<float, decltype(&std::free)> owned(pixels, &std::free), owned_alpha(alpha, &std::free);
    OiioContents out;
    out.image = Image(w, h);
    out.image.rgb.assign(pixels, pixels + out.image.rgb.size());
    if (alpha) out.image.alpha.assign(alpha, alpha + static_cast<std::size_t>(w) * h);
    out.is_8bit = is_8bit != 0;
    return out;
}

}  // namespace luz
