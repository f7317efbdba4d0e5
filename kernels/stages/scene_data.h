// The device's view of a scene: the kernel arguments gathered in one private struct that the
// stage functions take, so each stage's signature stays short.
#pragma once

#include "shared/types.h"

typedef struct SceneData {
    LuzGlobals g;  // a private copy: read in every stage, so it lives in registers/stack
    LUZ_GLOBAL const LuzBvhNode* nodes;
    LUZ_GLOBAL const float4* spheres;  // xyz centre, w radius (leaf order)
    LUZ_GLOBAL const int* sphere_material;
    LUZ_GLOBAL const LuzTriangle* triangles;
    LUZ_GLOBAL const LuzTriangleShading* triangle_shading;
    LUZ_GLOBAL const float4* normals;  // vertex normals, xyz
    LUZ_GLOBAL const float2* uvs;
    LUZ_GLOBAL const LuzCone* cones;
    LUZ_GLOBAL const int* cone_material;
    LUZ_GLOBAL const LuzPlane* planes;
    LUZ_GLOBAL const LuzMaterial* materials;
    LUZ_GLOBAL const LuzLight* lights;
    LUZ_GLOBAL const LuzTexture* textures;
    LUZ_GLOBAL const float4* texels;
} SceneData;

// Every kernel that needs the scene takes these arguments first, in this order (the host sets
// them with one function, host/render/device_scene.cpp).
#define LUZ_SCENE_ARGS                                                                            \
    __constant LuzGlobals *globals, __global const LuzBvhNode *nodes,                            \
        __global const float4 *spheres, __global const int *sphere_material,                     \
        __global const LuzTriangle *triangles, __global const LuzTriangleShading *triangle_shading, \
        __global const float4 *normals, __global const float2 *uvs, __global const LuzCone *cones, \
        __global const int *cone_material, __global const LuzPlane *planes,                      \
        __global const LuzMaterial *materials, __global const LuzLight *lights,                  \
        __global const LuzTexture *textures, __global const float4 *texels

#define LUZ_SCENE_INIT(s)                  \
    SceneData s;                           \
    s.g = *globals;                        \
    s.nodes = nodes;                       \
    s.spheres = spheres;                   \
    s.sphere_material = sphere_material;   \
    s.triangles = triangles;               \
    s.triangle_shading = triangle_shading; \
    s.normals = normals;                   \
    s.uvs = uvs;                           \
    s.cones = cones;                       \
    s.cone_material = cone_material;       \
    s.planes = planes;                     \
    s.materials = materials;               \
    s.lights = lights;                     \
    s.textures = textures;                 \
    s.texels = texels
