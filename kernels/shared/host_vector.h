// A C++ stand-in for the OpenCL C vector types and built-ins that the shared kernel headers use,
// so GoogleTest can compile kernels/geom and kernels/shade as host code (Cycles' kernel tests do
// the same). Only what the kernels use is here; it follows OpenCL C's layout rules: float3 and
// int3 are 16 bytes, float4/int4 are 16-byte aligned.
//
// Compiled by host C++ only (never by the OpenCL compiler).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

typedef unsigned int uint;

struct alignas(8) float2 {
    float x, y;
};
struct alignas(16) float3 {
    float x, y, z, w_;  // OpenCL's float3 occupies 16 bytes
};
struct alignas(16) float4 {
    float x, y, z, w;
};
struct alignas(16) int4 {
    int x, y, z, w;
};
struct alignas(16) uint4 {
    uint x, y, z, w;
};
struct alignas(8) int2 {
    int x, y;
};

static_assert(sizeof(float3) == 16 && sizeof(float4) == 16 && sizeof(int4) == 16);

inline float2 make_float2(float x, float y) { return {x, y}; }
inline float3 make_float3(float x, float y, float z) { return {x, y, z, 0.0f}; }
inline float3 make_float3_s(float s) { return {s, s, s, 0.0f}; }
inline float4 make_float4(float x, float y, float z, float w) { return {x, y, z, w}; }
inline int4 make_int4(int x, int y, int z, int w) { return {x, y, z, w}; }

// float3 arithmetic
inline float3 operator+(float3 a, float3 b) { return make_float3(a.x + b.x, a.y + b.y, a.z + b.z); }
inline float3 operator-(float3 a, float3 b) { return make_float3(a.x - b.x, a.y - b.y, a.z - b.z); }
inline float3 operator*(float3 a, float3 b) { return make_float3(a.x * b.x, a.y * b.y, a.z * b.z); }
inline float3 operator/(float3 a, float3 b) { return make_float3(a.x / b.x, a.y / b.y, a.z / b.z); }
inline float3 operator*(float3 a, float s) { return make_float3(a.x * s, a.y * s, a.z * s); }
inline float3 operator*(float s, float3 a) { return a * s; }
inline float3 operator/(float3 a, float s) { return make_float3(a.x / s, a.y / s, a.z / s); }
inline float3 operator-(float3 a) { return make_float3(-a.x, -a.y, -a.z); }
inline float3& operator+=(float3& a, float3 b) { return a = a + b; }
inline float3& operator-=(float3& a, float3 b) { return a = a - b; }
inline float3& operator*=(float3& a, float3 b) { return a = a * b; }
inline float3& operator*=(float3& a, float s) { return a = a * s; }

// float2 arithmetic (texture coordinates)
inline float2 operator+(float2 a, float2 b) { return {a.x + b.x, a.y + b.y}; }
inline float2 operator*(float2 a, float s) { return {a.x * s, a.y * s}; }

// float4 arithmetic
inline float4 operator+(float4 a, float4 b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline float4 operator-(float4 a, float4 b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
inline float4 operator*(float4 a, float4 b) { return {a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w}; }
inline float4 operator*(float4 a, float s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }

// Geometric functions (plain formulas; OpenCL implementations may round differently)
inline float dot(float3 a, float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float3 cross(float3 a, float3 b) {
    return make_float3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
inline float length(float3 a) { return std::sqrt(dot(a, a)); }
inline float3 normalize(float3 a) {
    float l = length(a);
    return l > 0.0f ? a / l : a;
}

// Math built-ins
using std::asin;
using std::atan2;
using std::copysign;
using std::cos;
using std::fabs;
using std::floor;
using std::fma;
using std::isfinite;
using std::isinf;
using std::isnan;
using std::pow;
using std::sin;
using std::sqrt;
using std::tan;
inline float fmin(float a, float b) { return std::fmin(a, b); }
inline float fmax(float a, float b) { return std::fmax(a, b); }
inline float rsqrt(float a) { return 1.0f / std::sqrt(a); }
inline float clamp(float v, float lo, float hi) { return std::fmin(std::fmax(v, lo), hi); }
inline float mix(float a, float b, float t) { return a + (b - a) * t; }
inline int min(int a, int b) { return a < b ? a : b; }
inline int max(int a, int b) { return a > b ? a : b; }
inline float3 fmin(float3 a, float3 b) { return make_float3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z)); }
inline float3 fmax(float3 a, float3 b) { return make_float3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z)); }
inline float3 fabs(float3 a) { return make_float3(std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)); }
inline float3 mix(float3 a, float3 b, float t) { return a + (b - a) * t; }

// Leading zero bits, 32 for 0 (OpenCL's clz; the traversal's lowest_bit).
inline int clz(int x) { return x == 0 ? 32 : __builtin_clz(static_cast<unsigned>(x)); }

inline int as_int(float f) {
    int i;
    std::memcpy(&i, &f, sizeof i);
    return i;
}
inline uint as_uint(float f) {
    uint i;
    std::memcpy(&i, &f, sizeof i);
    return i;
}
inline float as_float(int i) {
    float f;
    std::memcpy(&f, &i, sizeof f);
    return f;
}
inline float as_float(uint i) {
    float f;
    std::memcpy(&f, &i, sizeof f);
    return f;
}

// ---- 4-wide operations used by the SIMD leaf tests (geom/sphere4.h, geom/triangle4.h) ----------
// Comparisons give -1 (true) or 0 per lane, as OpenCL C's vector comparisons do.
inline int4 operator<(float4 a, float4 b) {
    return {a.x < b.x ? -1 : 0, a.y < b.y ? -1 : 0, a.z < b.z ? -1 : 0, a.w < b.w ? -1 : 0};
}
inline int4 operator>(float4 a, float4 b) { return b < a; }
inline int4 operator<=(float4 a, float4 b) {
    return {a.x <= b.x ? -1 : 0, a.y <= b.y ? -1 : 0, a.z <= b.z ? -1 : 0, a.w <= b.w ? -1 : 0};
}
inline int4 operator>=(float4 a, float4 b) { return b <= a; }
inline int4 operator==(float4 a, float4 b) {
    return {a.x == b.x ? -1 : 0, a.y == b.y ? -1 : 0, a.z == b.z ? -1 : 0, a.w == b.w ? -1 : 0};
}
inline int4 operator!=(float4 a, float4 b) {
    return {a.x != b.x ? -1 : 0, a.y != b.y ? -1 : 0, a.z != b.z ? -1 : 0, a.w != b.w ? -1 : 0};
}
inline int4 operator&(int4 a, int4 b) { return {a.x & b.x, a.y & b.y, a.z & b.z, a.w & b.w}; }
inline int4 operator|(int4 a, int4 b) { return {a.x | b.x, a.y | b.y, a.z | b.z, a.w | b.w}; }
inline int4 operator~(int4 a) { return {~a.x, ~a.y, ~a.z, ~a.w}; }
inline float4 operator/(float4 a, float4 b) { return {a.x / b.x, a.y / b.y, a.z / b.z, a.w / b.w}; }
inline float4 operator-(float4 a) { return {-a.x, -a.y, -a.z, -a.w}; }
inline float4 operator*(float s, float4 a) { return a * s; }
inline float4 operator-(float4 a, float s) { return {a.x - s, a.y - s, a.z - s, a.w - s}; }
inline float4 operator-(float s, float4 a) { return {s - a.x, s - a.y, s - a.z, s - a.w}; }
inline float4 make_float4_s(float s) { return {s, s, s, s}; }
inline float4 min(float4 a, float4 b) {
    return {std::fmin(a.x, b.x), std::fmin(a.y, b.y), std::fmin(a.z, b.z), std::fmin(a.w, b.w)};
}
inline float4 max(float4 a, float4 b) {
    return {std::fmax(a.x, b.x), std::fmax(a.y, b.y), std::fmax(a.z, b.z), std::fmax(a.w, b.w)};
}
inline float4 sqrt(float4 a) { return {std::sqrt(a.x), std::sqrt(a.y), std::sqrt(a.z), std::sqrt(a.w)}; }
inline float4 copysign(float4 a, float4 b) {
    return {std::copysign(a.x, b.x), std::copysign(a.y, b.y), std::copysign(a.z, b.z), std::copysign(a.w, b.w)};
}
// OpenCL's select(a, b, c): b where the most significant bit of c is set, else a.
inline float4 select(float4 a, float4 b, int4 c) {
    return {c.x < 0 ? b.x : a.x, c.y < 0 ? b.y : a.y, c.z < 0 ? b.z : a.z, c.w < 0 ? b.w : a.w};
}
inline int4 operator<(int4 a, int4 b) {
    return {a.x < b.x ? -1 : 0, a.y < b.y ? -1 : 0, a.z < b.z ? -1 : 0, a.w < b.w ? -1 : 0};
}
inline float4 fabs(float4 a) { return {std::fabs(a.x), std::fabs(a.y), std::fabs(a.z), std::fabs(a.w)}; }
