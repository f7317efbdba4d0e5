#include "render/scene_buffers.h"

#include "cl/launch.h"
#include "util/error.h"

namespace luz {

SceneBuffers upload_scene(const Context& ctx, const DeviceScene& s) {
    const auto& info = ctx.device_info();
    if (info.global_memory > 0 && s.device_bytes() > info.global_memory) {
        throw UserError("the scene needs " + std::to_string(s.device_bytes() >> 20) + " MiB on the device but " +
                        info.name + " has " + std::to_string(info.global_memory >> 20) + " MiB of global memory");
    }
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
