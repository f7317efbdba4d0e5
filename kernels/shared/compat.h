// Qualifiers and helpers that let one header compile as OpenCL C (kernels) and as C++ (host
// upload code and GoogleTest). In OpenCL C they are the real address-space qualifiers and
// vector constructors; in C++ they are empty or plain functions over host_vector.h.
#pragma once

#ifdef __OPENCL_VERSION__
// Fused multiply-add contraction would make the edge functions of two triangles that share an
// edge round differently, which breaks the watertight ray/triangle test: keep it off.
#pragma OPENCL FP_CONTRACT OFF
#define LUZ_GLOBAL __global
#define LUZ_CONSTANT __constant
#define LUZ_PRIVATE __private
// Everything inlined into the kernels: PoCL left the traversal and shading functions as calls,
// which cost 10 % and kept constant flags (mask_active = false) from folding away.
#define LUZ_INLINE inline __attribute__((always_inline))
#define make_float2(x, y) ((float2)((x), (y)))
#define make_float3(x, y, z) ((float3)((x), (y), (z)))
#define make_float3_s(s) ((float3)(s))
#define make_float4(x, y, z, w) ((float4)((x), (y), (z), (w)))
#define make_int4(x, y, z, w) ((int4)((x), (y), (z), (w)))
#define f4_xyz(v) ((v).xyz)
#else
#include "host_vector.h"
#define LUZ_GLOBAL
#define LUZ_CONSTANT
#define LUZ_PRIVATE
#define LUZ_INLINE inline
inline float3 f4_xyz(float4 v) { return make_float3(v.x, v.y, v.z); }
#endif
