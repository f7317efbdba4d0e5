#include "render/launch_args.h"

#include "cl/launch.h"

namespace luz {

// One list's arguments from `index` on, in its order.
#define LUZ_SET_BUFFER(T, name) set_arg(k, index++, args.name.get());
#define LUZ_SET_VALUE(T, name) set_arg(k, index++, args.name);
#define LUZ_SET_LIST(list) list(LUZ_SET_BUFFER, LUZ_SET_BUFFER, LUZ_SET_VALUE)

void set_render_args(cl_kernel k, unsigned index, const RenderArgs& args) { LUZ_SET_LIST(LUZ_RENDER_ARGS) }

void set_render_args(cl_kernel k, const SceneBuffers& scene, const RenderArgs& args) {
    set_render_args(k, set_scene_args(k, scene), args);
}

void set_generate_args(cl_kernel k, const SceneBuffers& scene, const GenerateArgs& args) {
    unsigned index = 0;
    set_arg(k, index++, scene.globals);
    LUZ_SET_LIST(LUZ_GENERATE_ARGS)
}

void set_closest_args(cl_kernel k, const SceneBuffers& scene, const ClosestArgs& args) {
    unsigned index = set_scene_args(k, scene);
    LUZ_SET_LIST(LUZ_CLOSEST_ARGS)
}

void set_any_args(cl_kernel k, const SceneBuffers& scene, const AnyArgs& args) {
    unsigned index = set_scene_args(k, scene);
    LUZ_SET_LIST(LUZ_ANY_ARGS)
}

void set_shade_args(cl_kernel k, const SceneBuffers& scene, const ShadeArgs& args) {
    unsigned index = set_scene_args(k, scene);
    LUZ_SET_LIST(LUZ_SHADE_ARGS)
}

#undef LUZ_SET_BUFFER
#undef LUZ_SET_VALUE
#undef LUZ_SET_LIST

void set_resolve_corners_args(cl_kernel k, const DeviceBuffer<float4>& corners, int width, int height,
                              const DeviceBuffer<float4>& film) {
    set_args(k, corners, width, height, film);
}

void set_layout_probe_args(cl_kernel k, const DeviceBuffer<int>& out) { set_args(k, out); }

}  // namespace luz
