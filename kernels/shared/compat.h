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
// Sixteen lanes written out (stages/packet.h): a literal that C++ would read as a comma expression.
#define make_float16(...) ((float16)(__VA_ARGS__))
#define make_int16(...) ((int16)(__VA_ARGS__))
#define f4_xyz(v) ((v).xyz)

// The arithmetic type of the kernels: float, or double where the host asks for the double
// build (LUZ_REAL_IS_DOUBLE, on devices with cl_khr_fp64) to measure what float precision costs.
// Buffers always hold floats; R2/R3/R4 convert what is read from them, F3/F4 what is written.
#ifdef LUZ_REAL_IS_DOUBLE
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
typedef double real;
typedef double2 real2;
typedef double3 real3;
typedef double4 real4;
typedef long real_bits;    // the integer of the same width (as_real_bits)
typedef long4 real_mask4;  // what comparing two real4 gives
#define R2(v) convert_double2(v)
#define R3(v) convert_double3(v)
#define R4(v) convert_double4(v)
#define F3(v) convert_float3(v)
#define F4(v) convert_float4(v)
#define as_real_bits(x) as_long(x)
#define as_real(i) as_double(i)
#define LUZ_PI M_PI
#define LUZ_UNIT_ROUNDOFF 0x1p-53
#else
typedef float real;
typedef float2 real2;
typedef float3 real3;
typedef float4 real4;
typedef int real_bits;
typedef int4 real_mask4;
#define R2(v) (v)
#define R3(v) (v)
#define R4(v) (v)
#define F3(v) (v)
#define F4(v) (v)
#define as_real_bits(x) as_int(x)
#define as_real(i) as_float(i)
#define LUZ_PI M_PI_F
#define LUZ_UNIT_ROUNDOFF 0x1p-24f
#endif
#define make_real2(x, y) ((real2)((x), (y)))
#define make_real3(x, y, z) ((real3)((x), (y), (z)))
#define make_real3_s(s) ((real3)(s))
#define make_real4(x, y, z, w) ((real4)((x), (y), (z), (w)))
#define make_real4_s(s) ((real4)(s))
#define r4_xyz(v) ((v).xyz)
#else
#include "host_vector.h"
// After host_vector.h, whose as_int/as_float its lanes' bit casts use (a block of its own, so
// that clang-format's include sorting keeps the order).
#include "host_lanes.h"  // float16, int16: the packet stages on the host
#define LUZ_GLOBAL
#define LUZ_CONSTANT
#define LUZ_PRIVATE
#define LUZ_INLINE inline
inline float3 f4_xyz(float4 v) { return make_float3(v.x, v.y, v.z); }
// The host compiles the kernels' pure functions in float (see above).
typedef float real;
typedef float2 real2;
typedef float3 real3;
typedef float4 real4;
typedef int real_bits;
#define R2(v) (v)
#define R3(v) (v)
#define R4(v) (v)
#define F3(v) (v)
#define F4(v) (v)
#define as_real_bits(x) as_int(x)
#define as_real(i) as_float(i)
#define LUZ_PI 3.14159265358979f
#define LUZ_UNIT_ROUNDOFF 0x1p-24f
#define make_real2 make_float2
#define make_real3 make_float3
#define make_real3_s make_float3_s
#define make_real4 make_float4
#define make_real4_s make_float4_s
typedef int4 real_mask4;
#define r4_xyz f4_xyz
#endif

// Higham's γ(n) = n·u/(1 − n·u): the relative error bound of n roundings.
#define LUZ_GAMMA(n) (((real)(n)*LUZ_UNIT_ROUNDOFF) / (1 - (real)(n)*LUZ_UNIT_ROUNDOFF))

// The mask of lanes 0 .. n-1 (a leaf holds n <= 4 primitives).
#if defined(__OPENCL_VERSION__) && defined(LUZ_REAL_IS_DOUBLE)
#define lanes_below(n) ((long4)(0, 1, 2, 3) < (long4)(n))
#else
#define lanes_below(n) (make_int4(0, 1, 2, 3) < make_int4((n), (n), (n), (n)))
#endif
// The lanes of a 4-wide comparison (each -1 or 0) as four bits.
#define lane_bits(m) ((int)(((m).x & 1) | ((m).y & 2) | ((m).z & 4) | ((m).w & 8)))
