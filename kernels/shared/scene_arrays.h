// The scene arrays: every buffer a scene kernel reads besides LuzGlobals, listed once, in the
// order of the kernels' arguments (as Cycles lists its kernel data once in kernel/data_arrays.h).
// A use defines what one entry becomes and expands the list with it:
//   #define LUZ_SCENE_ARRAY(type, name, what) std::vector<type> name;
//   LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
//   #undef LUZ_SCENE_ARRAY
// The expansions: the kernel arguments and SceneData (kernels/stages/scene_data.h); DeviceScene's
// arrays and their sizes (host/render/device_scene.*); SceneBuffers, the upload, the check that
// the scene fits and the arguments the host sets (host/render/scene_buffers.*). `what` names the
// array in the host's errors. docs/architecture.md: "Adding a scene array".
#pragma once

// One array a line, its comment in a column: clang-format would move the columns.
// clang-format off
#define LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)                                                         \
    LUZ_SCENE_ARRAY(LuzBvhNode, nodes, "BVH nodes")                                               \
    LUZ_SCENE_ARRAY(LuzSphere4, spheres, "sphere blocks")        /* a block per sphere leaf */    \
    LUZ_SCENE_ARRAY(int, sphere_material, "sphere materials")    /* per slot (block·4 + lane) */  \
    LUZ_SCENE_ARRAY(LuzTriangle4, triangles, "triangle blocks")  /* a block per triangle leaf */  \
    LUZ_SCENE_ARRAY(LuzTriangleShading, triangle_shading, "triangle shading") /* per slot */      \
    LUZ_SCENE_ARRAY(float4, normals, "vertex normals")           /* xyz, w: 0 */                  \
    LUZ_SCENE_ARRAY(float2, uvs, "uvs")                                                           \
    LUZ_SCENE_ARRAY(LuzCone, cones, "cones")                     /* in BVH leaf order */          \
    LUZ_SCENE_ARRAY(int, cone_material, "cone materials")                                         \
    LUZ_SCENE_ARRAY(LuzPlane, planes, "planes")                  /* in scene order */             \
    LUZ_SCENE_ARRAY(LuzMaterial, materials, "materials")                                          \
    LUZ_SCENE_ARRAY(LuzLight, lights, "lights")                                                   \
    LUZ_SCENE_ARRAY(LuzTexture, textures, "textures")                                             \
    LUZ_SCENE_ARRAY(float4, texels, "texels")                    /* every image's, rgb, w: 0 */   \
    LUZ_SCENE_ARRAY(LuzInstance, instances, "instances")         /* in top-level leaf order */
// clang-format on
