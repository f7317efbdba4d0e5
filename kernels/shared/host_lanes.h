// C++ stand-ins for OpenCL C's 16-wide vectors (float16, int16) and the built-ins the packet
// stages use on them (stages/packet.h, stages/packet_trace.h), so that those stages compile as
// host code and the host tests can hold each packet lane to the single-ray stages. Every
// operation is OpenCL C's, lane by lane: IEEE arithmetic per lane (FP contraction is off on the
// host too), comparisons give -1 or 0, select(a, b, c) takes b where c's sign bit is set, a
// scalar converts to every lane ((float16)(x) splats, as in OpenCL C). Plain loops: what they are
// for is exactness, not host speed.
//
// Host only (compat.h's C++ branch includes it), never embedded in the kernels.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

template <typename T>
struct Lanes16 {
    union {
        T v[16];
        T s0;  // lane 0, as OpenCL C's .s0 (GCC and Clang define reading a union member so)
    };

    Lanes16() {}  // uninitialised, as an OpenCL C private vector
    Lanes16(T s) {
        for (T& x : v) x = s;
    }

    static T wrap(T a, T b, int sign) {
        if constexpr (std::is_integral_v<T>) {
            const auto ua = static_cast<std::make_unsigned_t<T>>(a), ub = static_cast<std::make_unsigned_t<T>>(b);
            return static_cast<T>(sign > 0 ? ua + ub : ua - ub);
        } else {
            return sign > 0 ? a + b : a - b;
        }
    }

    template <typename F>
    static Lanes16 map(F f) {
        Lanes16 r;
        for (int l = 0; l < 16; ++l) r.v[l] = f(l);
        return r;
    }

    // Hidden friends, so that a scalar operand converts (LUZ_GAMMA(8) * v) as in OpenCL C. One
    // operator a line, read down as a table (clang-format would break each into three lines).
    // Integer lanes add and subtract modulo 2^32, as the device's do (a float's bits stepped by
    // one), where C++'s signed overflow would be undefined.
    // clang-format off
    friend Lanes16 operator+(const Lanes16& a, const Lanes16& b) { return map([&](int l) { return wrap(a.v[l], b.v[l], 1); }); }
    friend Lanes16 operator-(const Lanes16& a, const Lanes16& b) { return map([&](int l) { return wrap(a.v[l], b.v[l], -1); }); }
    friend Lanes16 operator*(const Lanes16& a, const Lanes16& b) { return map([&](int l) { return a.v[l] * b.v[l]; }); }
    friend Lanes16 operator/(const Lanes16& a, const Lanes16& b) { return map([&](int l) { return a.v[l] / b.v[l]; }); }
    friend Lanes16 operator-(const Lanes16& a) { return map([&](int l) { return -a.v[l]; }); }
    // Integer lanes only (masks).
    friend Lanes16 operator&(const Lanes16& a, const Lanes16& b) { return map([&](int l) { return a.v[l] & b.v[l]; }); }
    friend Lanes16 operator|(const Lanes16& a, const Lanes16& b) { return map([&](int l) { return a.v[l] | b.v[l]; }); }
    friend Lanes16 operator~(const Lanes16& a) { return map([&](int l) { return ~a.v[l]; }); }
    // Shifts of integer lanes (exponent bits), each lane by the same count as OpenCL C's v << n.
    friend Lanes16 operator<<(const Lanes16& a, int n) { return map([&](int l) { return a.v[l] << n; }); }
    friend Lanes16 operator>>(const Lanes16& a, int n) { return map([&](int l) { return a.v[l] >> n; }); }
    // clang-format on
    Lanes16& operator+=(const Lanes16& b) { return *this = *this + b; }
    Lanes16& operator-=(const Lanes16& b) { return *this = *this - b; }
    Lanes16& operator*=(const Lanes16& b) { return *this = *this * b; }
    Lanes16& operator&=(const Lanes16& b) { return *this = *this & b; }
    Lanes16& operator|=(const Lanes16& b) { return *this = *this | b; }

    template <typename F>
    static Lanes16<int> compare(const Lanes16& a, const Lanes16& b, F f) {
        return Lanes16<int>::map([&](int l) { return f(a.v[l], b.v[l]) ? -1 : 0; });
    }
    // clang-format off
    friend Lanes16<int> operator<(const Lanes16& a, const Lanes16& b) { return compare(a, b, [](T x, T y) { return x < y; }); }
    friend Lanes16<int> operator>(const Lanes16& a, const Lanes16& b) { return compare(a, b, [](T x, T y) { return x > y; }); }
    friend Lanes16<int> operator<=(const Lanes16& a, const Lanes16& b) { return compare(a, b, [](T x, T y) { return x <= y; }); }
    friend Lanes16<int> operator>=(const Lanes16& a, const Lanes16& b) { return compare(a, b, [](T x, T y) { return x >= y; }); }
    friend Lanes16<int> operator==(const Lanes16& a, const Lanes16& b) { return compare(a, b, [](T x, T y) { return x == y; }); }
    friend Lanes16<int> operator!=(const Lanes16& a, const Lanes16& b) { return compare(a, b, [](T x, T y) { return x != y; }); }
    // clang-format on
};

typedef Lanes16<float> float16;
typedef Lanes16<int> int16;

template <typename T>
inline Lanes16<T> select(const Lanes16<T>& a, const Lanes16<T>& b, const int16& c) {
    return Lanes16<T>::map([&](int l) { return c.v[l] < 0 ? b.v[l] : a.v[l]; });
}

// One function a line, as the operators above.
// clang-format off
inline float16 fmin(const float16& a, const float16& b) { return float16::map([&](int l) { return std::fmin(a.v[l], b.v[l]); }); }
inline float16 fmax(const float16& a, const float16& b) { return float16::map([&](int l) { return std::fmax(a.v[l], b.v[l]); }); }
inline float16 fabs(const float16& a) { return float16::map([&](int l) { return std::fabs(a.v[l]); }); }
inline float16 sqrt(const float16& a) { return float16::map([&](int l) { return std::sqrt(a.v[l]); }); }
// clang-format on
inline float16 copysign(const float16& a, const float16& b) {
    return float16::map([&](int l) { return std::copysign(a.v[l], b.v[l]); });
}

// clang-format off
// The lanes' bits reinterpreted (as_int16, as_float16) and converted (convert_int16 rounds
// toward zero, as a C cast; convert_float16 rounds to nearest), as OpenCL C's built-ins.
inline int16 as_int16(const float16& a) { return int16::map([&](int l) { return as_int(a.v[l]); }); }
inline float16 as_float16(const int16& a) { return float16::map([&](int l) { return as_float(a.v[l]); }); }
inline int16 convert_int16(const float16& a) { return int16::map([&](int l) { return static_cast<int>(a.v[l]); }); }
inline float16 convert_float16(const int16& a) { return float16::map([&](int l) { return static_cast<float>(a.v[l]); }); }
inline float16 vload16(std::size_t offset, const float* p) { return float16::map([&](int l) { return p[16 * offset + l]; }); }
inline int16 vload16(std::size_t offset, const int* p) { return int16::map([&](int l) { return p[16 * offset + l]; }); }
// clang-format on
inline void vstore16(const float16& v, std::size_t offset, float* p) {
    for (int l = 0; l < 16; ++l) p[16 * offset + l] = v.v[l];
}

// (float16)(a, b, ...) and (int16)(a, b, ...) of OpenCL C, which C++ would read as a comma
// expression: compat.h spells them make_float16 / make_int16 on both sides.
template <typename... A>
inline float16 make_float16(A... a) {
    static_assert(sizeof...(A) == 16, "sixteen lanes");
    const float lanes[] = {static_cast<float>(a)...};
    return float16::map([&](int l) { return lanes[l]; });
}
template <typename... A>
inline int16 make_int16(A... a) {
    static_assert(sizeof...(A) == 16, "sixteen lanes");
    const int lanes[] = {static_cast<int>(a)...};
    return int16::map([&](int l) { return lanes[l]; });
}

// The reductions packet.h writes with .lo/.hi halves in OpenCL C, in the same pairwise order.
// The lanes of a mask (each -1 or 0) as 16 bits.
inline int lane_mask_bits(const int16& m) {
    int bits = 0;
    for (int l = 0; l < 16; ++l) bits |= (m.v[l] & (1 << l));
    return bits;
}
inline float lane_min_tree(const float16& v) {
    float m[16];
    for (int l = 0; l < 16; ++l) m[l] = v.v[l];
    for (int half = 8; half >= 1; half /= 2)
        for (int l = 0; l < half; ++l) m[l] = std::fmin(m[l], m[l + half]);
    return m[0];
}

// OpenCL C's popcount for the packets' lane bits.
inline int popcount(int x) { return __builtin_popcount(static_cast<unsigned>(x)); }
