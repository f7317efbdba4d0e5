// The device's view of a scene: the kernel arguments gathered in one private struct that the
// stage functions take, so each stage's signature stays short.
#pragma once

#include "shared/scene_arrays.h"
#include "shared/types.h"

typedef struct SceneData {
    LuzGlobals g;  // a private copy: read in every stage, so it lives in registers/stack
#define LUZ_SCENE_ARRAY(type, name, what) LUZ_GLOBAL const type* name;
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
} SceneData;

// Every kernel that needs the scene takes these arguments first, in this order: LuzGlobals, then
// the scene arrays (the host sets them with one function, host/render/scene_buffers.cpp).
#define LUZ_SCENE_ARRAY_ARG(type, name, what) , LUZ_GLOBAL const type* name
#define LUZ_SCENE_ARGS LUZ_CONSTANT LuzGlobals* globals LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY_ARG)

// Declares SceneData s from those arguments, in a kernel's body.
#define LUZ_SCENE_ARRAY_INIT(type, name, what) luz_scene_->name = name;
#define LUZ_SCENE_INIT(s)                      \
    SceneData s;                               \
    s.g = *globals;                            \
    {                                          \
        SceneData* const luz_scene_ = &s;      \
        LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY_INIT) \
    }

// One lane of a block's float4 field.
#define LUZ_LANE(field, lane) (((LUZ_GLOBAL const float*)&(field))[lane])

// The sphere in a slot (block·4 + lane): xyz centre, w radius.
LUZ_INLINE real4 sphere_at(const SceneData* s, int slot) {
    LUZ_GLOBAL const LuzSphere4* b = &s->spheres[slot >> 2];
    const int l = slot & 3;
    return make_real4(LUZ_LANE(b->x, l), LUZ_LANE(b->y, l), LUZ_LANE(b->z, l), LUZ_LANE(b->r, l));
}

// The vertices of the triangle in a slot.
LUZ_INLINE void triangle_at(const SceneData* s, int slot, real3* p0, real3* p1, real3* p2) {
    LUZ_GLOBAL const LuzTriangle4* b = &s->triangles[slot >> 2];
    const int l = slot & 3;
    *p0 = make_real3(LUZ_LANE(b->p0[0], l), LUZ_LANE(b->p0[1], l), LUZ_LANE(b->p0[2], l));
    *p1 = make_real3(LUZ_LANE(b->p1[0], l), LUZ_LANE(b->p1[1], l), LUZ_LANE(b->p1[2], l));
    *p2 = make_real3(LUZ_LANE(b->p2[0], l), LUZ_LANE(b->p2[1], l), LUZ_LANE(b->p2[2], l));
}
