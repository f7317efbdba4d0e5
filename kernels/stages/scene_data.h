// The device's view of a scene: the kernel arguments gathered in one private struct that the
// stage functions take, so each stage's signature stays short.
#pragma once

#include "shared/types.h"

typedef struct SceneData {
    LuzGlobals g;  // a private copy: read in every stage, so it lives in registers/stack
    LUZ_GLOBAL const LuzBvhNode* nodes;
    LUZ_GLOBAL const LuzSphere4* spheres;      // a block per leaf
    LUZ_GLOBAL const int* sphere_material;     // per slot (block·4 + lane)
    LUZ_GLOBAL const LuzTriangle4* triangles;  // a block per leaf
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
        __global const LuzSphere4 *spheres, __global const int *sphere_material,                 \
        __global const LuzTriangle4 *triangles, __global const LuzTriangleShading *triangle_shading, \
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

// One lane of a block's float4 field.
#define LUZ_LANE(field, lane) (((__global const float*)&(field))[lane])

// The sphere in a slot (block·4 + lane): xyz centre, w radius.
LUZ_INLINE real4 sphere_at(const SceneData* s, int slot) {
    __global const LuzSphere4* b = &s->spheres[slot >> 2];
    const int l = slot & 3;
    return make_real4(LUZ_LANE(b->x, l), LUZ_LANE(b->y, l), LUZ_LANE(b->z, l), LUZ_LANE(b->r, l));
}

// The vertices of the triangle in a slot.
LUZ_INLINE void triangle_at(const SceneData* s, int slot, real3* p0, real3* p1, real3* p2) {
    __global const LuzTriangle4* b = &s->triangles[slot >> 2];
    const int l = slot & 3;
    *p0 = make_real3(LUZ_LANE(b->p0[0], l), LUZ_LANE(b->p0[1], l), LUZ_LANE(b->p0[2], l));
    *p1 = make_real3(LUZ_LANE(b->p1[0], l), LUZ_LANE(b->p1[1], l), LUZ_LANE(b->p1[2], l));
    *p2 = make_real3(LUZ_LANE(b->p2[0], l), LUZ_LANE(b->p2[1], l), LUZ_LANE(b->p2[2], l));
}
