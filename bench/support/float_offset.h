// Spawned-ray origins in float: Wächter and Binder's integer-ULP rule ("A Fast and Robust Method
// for Avoiding Self-Intersection", Ray Tracing Gems ch. 6) on the magnitude a hit point was
// computed from, with the constants kernels/geom/offset.h states (16 ULPs; a fixed 1/65536 below
// 1/32). Written again here so that the benchmarks' rays (the shadow-ray set, the Embree
// tracer's spawned rays) do not compile the kernels' code.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace luz::bench {

inline float offset_component(float p, float n, float mag) {
    const float m = std::fmax(std::fabs(p), mag);
    if (m < 1.0f / 32.0f) return p + (1.0f / 65536.0f) * n;
    std::int32_t bits;
    std::memcpy(&bits, &m, sizeof bits);
    ++bits;
    float next;
    std::memcpy(&next, &bits, sizeof next);
    return p + n * (16.0f * (next - m));
}

inline glm::vec3 offset_origin(glm::vec3 p, glm::vec3 n, glm::vec3 mag) {
    return glm::vec3(offset_component(p.x, n.x, mag.x), offset_component(p.y, n.y, mag.y), offset_component(p.z, n.z, mag.z));
}

// Shadow rays stop this fraction short of the light (Luz's LUZ_SHADOW_END).
inline constexpr float kShadowEnd = 1.0f - 1e-4f;

}  // namespace luz::bench
