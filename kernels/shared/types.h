// Every struct that crosses the host/device boundary, defined once, compiled by both the host
// (C++, with static_asserts on size and offsets below) and the kernels (OpenCL C; the device's
// view of the same layout is checked at run time by the layout-probe kernel in the tests).
//
// Rules: no float3 in a buffer (float4 with a documented .w); integers never share a float4
// with arithmetic (the .w lanes below hold floats only); 16-byte alignment for float4/int4.
#pragma once

#include "compat.h"

// Primitive kinds, in the low 2 bits of a primitive id: id = index * 4 + kind. The index is the
// primitive's slot in BVH leaf order: for spheres and triangles block·4 + lane (the leaf's block,
// the primitive's lane in it), for cones the position in the cone array, for planes the scene
// order. -1 is "no hit".
#define LUZ_KIND_SPHERE 0
#define LUZ_KIND_TRIANGLE 1
#define LUZ_KIND_CONE 2
#define LUZ_KIND_PLANE 3
#define LUZ_NO_HIT (-1)

// BVH leaf payload in a node's child slot: child = ~((first << 4) | (kind << 2) | (count - 1)),
// always negative, 1 <= count <= 4; first is the leaf's block (spheres, triangles: four slots
// each, tested together) or its first cone (cones are tested one by one). An inner child is
// the node's index (> 0). An empty slot has an inverted box (lo = +inf, hi = -inf) that no ray
// hits, and child 0.
#define LUZ_LEAF_MAX 4

// A 4-wide BVH node: the four child boxes in structure-of-arrays form, so one float4 slab test
// checks all four (a win measured on PoCL when the layout was chosen).
typedef struct LuzBvhNode {
    float4 lo_x, lo_y, lo_z;  // lower corners of the four child boxes, a lane each
    float4 hi_x, hi_y, hi_z;  // upper corners
    int child[4];
} LuzBvhNode;

typedef struct LuzTriangle {
    float4 p0, p1, p2;  // vertices, counter-clockwise from the front; .w = 0
} LuzTriangle;

// One BVH leaf of up to four spheres or triangles in structure-of-arrays form, so that the leaf
// is tested with 4-wide arithmetic (geom/sphere4.h, geom/triangle4.h). Lanes past the leaf's
// count repeat its last primitive and are masked off.
typedef struct LuzSphere4 {
    float4 x, y, z;  // centres, a lane each
    float4 r;        // radii
} LuzSphere4;

typedef struct LuzTriangle4 {
    float4 p0[3];  // p0[k]: coordinate k (x, y, z) of vertex 0 of the four triangles
    float4 p1[3];
    float4 p2[3];
} LuzTriangle4;

// Per-triangle shading data, by slot (block·4 + lane).
typedef struct LuzTriangleShading {
    int normal[3];  // indices into the vertex-normal array, or -1 (flat)
    int material;
    int uv[3];   // indices into the uv array, or -1
    int source;  // index of the triangle in the scene (meshes flattened in order)
} LuzTriangleShading;

// An instance of a mesh stored once (scene.h: Prototype, Instance): its bottom-level BVH is a
// subtree of the node array whose leaves hold its triangles in object space; the top-level BVH
// (LuzGlobals::instance_root) holds instances in its leaves (the cone kind's payload: first
// instance, count). A ray enters an instance in object space (o' = to_object·[o, 1],
// d' = to_object·[d, 0], the same t along both); its hit goes back by to_world.
typedef struct LuzInstance {
    float4 to_object[3];  // rows of the world -> object matrix: xyz its 3x3 part, w the translation
    float4 to_world[3];   // rows of object -> world
    int root;             // the bottom-level BVH's root node
    int mirrors;          // 1: to_world has a negative determinant (the flattened copy's winding
                          // is swapped, so its face normal is the object's turned round)
    int pad[2];
} LuzInstance;

typedef struct LuzCone {
    float4 base;  // xyz base centre, w base radius
    float4 apex;  // xyz apex centre, w apex radius
} LuzCone;

typedef struct LuzPlane {
    float4 normal;  // xyz unit normal, w = dot(normal, point)
    float4 u_axis;  // xyz, w = -dot(u_axis, point): u = dot(P, u_axis) + w
    float4 v_axis;  // xyz, w = -dot(v_axis, point)
    int material;
    int pad[3];
} LuzPlane;

// Material, with the combination weights of scene.h already resolved by the host:
//   I = w_local·local + w_mirror·I_mirror + w_trans·I_trans
// and on total internal reflection the mirror ray's weight is w_mirror + w_trans.
#define LUZ_SPEC_PHONG 0
#define LUZ_SPEC_BLINN 1
#define LUZ_TRANS_NONE 0
#define LUZ_TRANS_STRAIGHT 1
#define LUZ_TRANS_REFRACT 2
#define LUZ_SHADE_FLAT 0
#define LUZ_SHADE_GOURAUD 1
#define LUZ_SHADE_PHONG 2
typedef struct LuzMaterial {
    float4 ka;            // rgb, w: ns (specular exponent)
    float4 kd;            // rgb, w: kt (mask: fraction of pixels that drop the surface)
    float4 ks;            // rgb, w: ior / ior_outside (relative index of the inside)
    float4 w_local;       // rgb, w: 0
    float4 w_mirror;      // rgb, w: 0
    float4 w_trans;       // rgb, w: 0
    float4 shadow_trans;  // rgb light an occluder lets through (0: opaque), w: 0
    int specular;         // LUZ_SPEC_*
    int transmission;     // LUZ_TRANS_*
    int shading;          // LUZ_SHADE_*
    int texture;          // index into the texture array, or -1
    int mask;             // 1: screen-door surface
    int pad[3];
} LuzMaterial;

#define LUZ_TEX_IMAGE 0
#define LUZ_TEX_CHECKER 1
typedef struct LuzTexture {
    float4 colour_a;  // checker: rgb, w: squares per uv unit
    float4 colour_b;  // checker: rgb, w: 0
    int kind;         // LUZ_TEX_*
    int width, height;
    int offset;  // image: first texel in the texel array (float4 rgb, w = 0)
} LuzTexture;

#define LUZ_LIGHT_POINT 0
#define LUZ_LIGHT_DIRECTIONAL 1
#define LUZ_LIGHT_RECTANGLE 2
#define LUZ_LIGHT_SPHERE 3
typedef struct LuzLight {
    float4 position;     // xyz point / rectangle corner / sphere centre; w: sphere radius
    float4 intensity;    // rgb per sample point (the emitter's Il / samples), w: 0
    float4 edge_u;       // rectangle edge; directional: xyz the unit direction towards the light
    float4 edge_v;       // rectangle edge
    float4 attenuation;  // a0, a1, a2, w: 0
    int kind;            // LUZ_LIGHT_*
    int samples;         // sample points (1 for point and directional)
    int pad[2];
} LuzLight;

#define LUZ_SAMPLING_CENTRE 0
#define LUZ_SAMPLING_CORNERS 1
#define LUZ_SAMPLING_STRATIFIED 2
#define LUZ_SAMPLING_ANY 3  // a build option only: the universal kernel reads LuzGlobals::sampling
// Scene-wide values, one per render, in constant memory.
typedef struct LuzGlobals {
    float4 eye;      // xyz, w: 0
    float4 forward;  // unit view direction
    float4 right;    // unit right · aspect · tan(fov/2)
    float4 up;       // unit up · tan(fov/2)
    // What rounding the four above to float left over (value − float(value)), so that the
    // double-precision build sees the camera to ~48 bits; the float build ignores them.
    float4 eye_lo, forward_lo, right_lo, up_lo;
    float4 background;  // rgb
    float4 ambient;     // rgb (Ia)
    int width, height;  // image size in pixels
    int sampling;       // LUZ_SAMPLING_*
    int samples_per_axis;
    int light_count;
    int plane_count;
    int max_depth;      // eye ray = 1
    float cutoff;       // 0: off
    int root;           // BVH root node, -1 when the BVH is empty
    int node_count;     // BVH nodes (the brute-force build visits every leaf of every node)
    int instance_root;  // the top-level BVH over instances, -1 when there are none
    int pad;
} LuzGlobals;

// Ray counters by kind, summed per launch.
#define LUZ_COUNT_EYE 0
#define LUZ_COUNT_EYE_HIT 1
#define LUZ_COUNT_SHADOW 2
#define LUZ_COUNT_REFLECTED 3
#define LUZ_COUNT_REFRACTED 4
#define LUZ_COUNT_BAD_SAMPLES 5  // samples whose colour was NaN or Inf (written as black)
#define LUZ_COUNTED_KINDS 6      // the render kernel's per-sample counts: the kinds above
#define LUZ_STAGE_COUNTERS \
    8  // the size of the stage kernels' counter block, indexed by the
       // same kinds (room to grow)

// Stage-kernel records (the cross-checks and benchmarks).
typedef struct LuzRay {
    float4 origin;     // xyz, w: tmin
    float4 direction;  // xyz (not necessarily unit), w: tmax
} LuzRay;

typedef struct LuzHit {
    float t;
    float u, v;  // barycentrics of p1 and p2 (triangles), or the shape's parameters
    int prim;    // primitive id (see above), LUZ_NO_HIT on a miss
} LuzHit;

// The layouts above, listed once: each struct's size and the offsets that pin it (a member after
// a change of type or of padding). Expanded into the host's static_asserts (below), the device's
// probe (luz_layout_probe, kernels/luz.cl) and the test that compares the two
// (EngineDevice.DeviceSeesTheHostLayouts), so a change on either side fails loudly.
// One struct a line (clang-format would run the list together to the column limit).
// clang-format off
#define LUZ_LAYOUTS(SIZE, FIELD)                                                                     \
    SIZE(LuzBvhNode, 112) FIELD(LuzBvhNode, hi_x, 48) FIELD(LuzBvhNode, child, 96)                   \
    SIZE(LuzTriangle, 48)                                                                            \
    SIZE(LuzSphere4, 64)                                                                             \
    SIZE(LuzTriangle4, 144) FIELD(LuzTriangle4, p2, 96)                                              \
    SIZE(LuzTriangleShading, 32) FIELD(LuzTriangleShading, uv, 16)                                   \
    SIZE(LuzInstance, 112) FIELD(LuzInstance, to_world, 48) FIELD(LuzInstance, root, 96)          \
    SIZE(LuzCone, 32)                                                                                \
    SIZE(LuzPlane, 64) FIELD(LuzPlane, material, 48)                                                 \
    SIZE(LuzMaterial, 144) FIELD(LuzMaterial, specular, 112) FIELD(LuzMaterial, mask, 128)           \
    SIZE(LuzTexture, 48) FIELD(LuzTexture, kind, 32)                                                 \
    SIZE(LuzLight, 96) FIELD(LuzLight, kind, 80)                                                     \
    SIZE(LuzGlobals, 208) FIELD(LuzGlobals, width, 160) FIELD(LuzGlobals, cutoff, 188)               \
        FIELD(LuzGlobals, root, 192) FIELD(LuzGlobals, instance_root, 200)                           \
    SIZE(LuzRay, 32)                                                                                 \
    SIZE(LuzHit, 16)
// clang-format on

#ifndef __OPENCL_VERSION__
#include <cstddef>
// The host's view of the layouts.
#define LUZ_ASSERT_SIZE(type, bytes) static_assert(sizeof(type) == (bytes), #type " changed size");
#define LUZ_ASSERT_FIELD(type, field, bytes) \
    static_assert(offsetof(type, field) == (bytes), #type "::" #field " moved");
LUZ_LAYOUTS(LUZ_ASSERT_SIZE, LUZ_ASSERT_FIELD)
#undef LUZ_ASSERT_SIZE
#undef LUZ_ASSERT_FIELD
static_assert(alignof(LuzBvhNode) == 16);
#endif
