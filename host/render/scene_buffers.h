// A DeviceScene uploaded: one buffer per array, and the one function that binds them as the
// leading arguments of every scene kernel (LUZ_SCENE_ARGS in kernels/stages/scene_data.h).
#pragma once

#include "cl/buffer.h"
#include "render/device_scene.h"

namespace luz {

struct SceneBuffers {
    DeviceBuffer<LuzGlobals> globals;
    DeviceBuffer<LuzBvhNode> nodes;
    DeviceBuffer<LuzSphere4> sphere_blocks;
    DeviceBuffer<int> sphere_material;
    DeviceBuffer<LuzTriangle4> triangle_blocks;
    DeviceBuffer<LuzTriangleShading> triangle_shading;
    DeviceBuffer<float4> normals;
    DeviceBuffer<float2> uvs;
    DeviceBuffer<LuzCone> cones;
    DeviceBuffer<int> cone_material;
    DeviceBuffer<LuzPlane> planes;
    DeviceBuffer<LuzMaterial> materials;
    DeviceBuffer<LuzLight> lights;
    DeviceBuffer<LuzTexture> textures;
    DeviceBuffer<float4> texels;
};

// Checks the total against the device's global memory (a UserError saying what does not fit).
SceneBuffers upload_scene(const Context& ctx, const DeviceScene& scene);

// Arguments 0..14 of a scene kernel; returns the index of the next argument.
unsigned set_scene_args(cl_kernel kernel, const SceneBuffers& b);

}  // namespace luz
