// A DeviceScene uploaded: one buffer per array, and the one function that binds them as the
// leading arguments of every scene kernel (LUZ_SCENE_ARGS in kernels/stages/scene_data.h).
#pragma once

#include "cl/buffer.h"
#include "render/device_scene.h"

namespace luz {

struct SceneBuffers {
    DeviceBuffer<LuzGlobals> globals;
#define LUZ_SCENE_ARRAY(type, name, what) DeviceBuffer<type> name;
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
};

// Checks the total against the device's global memory (a UserError saying what does not fit).
SceneBuffers upload_scene(const Context& ctx, const DeviceScene& scene);

// The leading arguments of a scene kernel (LUZ_SCENE_ARGS: globals, then the scene arrays);
// returns the index of the next argument.
unsigned set_scene_args(cl_kernel kernel, const SceneBuffers& b);

}  // namespace luz
