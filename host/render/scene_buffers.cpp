#include "render/scene_buffers.h"

#include "cl/device.h"
#include "cl/launch.h"
#include "util/error.h"

#include <string>
#include <utility>

namespace luz {

namespace {

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB"; }

// Before anything is uploaded: a scene the device cannot hold says so with the sizes, the
// whole and its largest arrays, instead of failing in the middle of the upload.
void check_fits(const DeviceInfo& info, const DeviceScene& s) {
    auto bytes = [](const auto& v) { return std::uint64_t(v.size()) * sizeof(v[0]); };
    const std::pair<const char*, std::uint64_t> arrays[] = {
#define LUZ_SCENE_ARRAY(type, name, what) {what, bytes(s.name)},
        LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    };
    std::string parts;
    for (const auto& [name, n] : arrays)
        if (n >= (1u << 20)) parts += std::string(parts.empty() ? "" : ", ") + name + " " + mib(n);
    const std::string sizes = parts.empty() ? "" : " (" + parts + ")";
    if (info.global_memory > 0 && s.device_bytes() > info.global_memory) {
        throw UserError("the scene needs " + mib(s.device_bytes()) + " on the device" + sizes + " but " + info.name +
                        " has " + mib(info.global_memory) + " of global memory");
    }
    for (const auto& [name, n] : arrays)
        if (info.max_allocation > 0 && n > info.max_allocation)
            throw UserError(std::string("the scene's ") + name + " need " + mib(n) + " in one buffer but " + info.name +
                            " allocates at most " + mib(info.max_allocation) +
                            " at once (the whole scene: " + mib(s.device_bytes()) + sizes + ")");
}

}  // namespace

SceneBuffers upload_scene(const Context& ctx, const DeviceScene& s) {
    check_fits(ctx.device_info(), s);
    const cl_mem_flags ro = CL_MEM_READ_ONLY;
    SceneBuffers b;
    b.globals = create_buffer<LuzGlobals>(ctx, "globals", ro, std::span<const LuzGlobals>(&s.globals, 1));
#define LUZ_SCENE_ARRAY(type, name, what) b.name = create_buffer(ctx, what, ro, s.name);
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    return b;
}

unsigned set_scene_args(cl_kernel k, const SceneBuffers& b) {
    unsigned index = 0;
    set_arg(k, index++, b.globals);
#define LUZ_SCENE_ARRAY(type, name, what) set_arg(k, index++, b.name);
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    return index;
}

}  // namespace luz
