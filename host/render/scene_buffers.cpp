#include "render/scene_buffers.h"

#include "cl/launch.h"
#include "cl/device.h"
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
        {"triangle blocks", bytes(s.triangle_blocks)}, {"triangle shading", bytes(s.triangle_shading)},
        {"BVH nodes", bytes(s.nodes)},                 {"vertex normals", bytes(s.normals)},
        {"sphere blocks", bytes(s.sphere_blocks)},     {"texels", bytes(s.texels)}};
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
                            " allocates at most " + mib(info.max_allocation) + " at once (the whole scene: " +
                            mib(s.device_bytes()) + sizes + ")");
}

}  // namespace

SceneBuffers upload_scene(const Context& ctx, const DeviceScene& s) {
    check_fits(ctx.device_info(), s);
    const cl_mem_flags ro = CL_MEM_READ_ONLY;
    SceneBuffers b;
    b.globals = create_buffer<LuzGlobals>(ctx, "globals", ro, std::span<const LuzGlobals>(&s.globals, 1));
    b.nodes = create_buffer(ctx, "bvh nodes", ro, s.nodes);
    b.sphere_blocks = create_buffer(ctx, "sphere blocks", ro, s.sphere_blocks);
    b.sphere_material = create_buffer(ctx, "sphere materials", ro, s.sphere_material);
    b.triangle_blocks = create_buffer(ctx, "triangle blocks", ro, s.triangle_blocks);
    b.triangle_shading = create_buffer(ctx, "triangle shading", ro, s.triangle_shading);
    b.normals = create_buffer(ctx, "vertex normals", ro, s.normals);
    b.uvs = create_buffer(ctx, "uvs", ro, s.uvs);
    b.cones = create_buffer(ctx, "cones", ro, s.cones);
    b.cone_material = create_buffer(ctx, "cone materials", ro, s.cone_material);
    b.planes = create_buffer(ctx, "planes", ro, s.planes);
    b.materials = create_buffer(ctx, "materials", ro, s.materials);
    b.lights = create_buffer(ctx, "lights", ro, s.lights);
    b.textures = create_buffer(ctx, "textures", ro, s.textures);
    b.texels = create_buffer(ctx, "texels", ro, s.texels);
    return b;
}

unsigned set_scene_args(cl_kernel k, const SceneBuffers& b) {
    set_args(k, b.globals, b.nodes, b.sphere_blocks, b.sphere_material, b.triangle_blocks, b.triangle_shading, b.normals, b.uvs,
             b.cones, b.cone_material, b.planes, b.materials, b.lights, b.textures, b.texels);
    return 15;
}

}  // namespace luz
