#include "render/build_options.h"

#include "render/device_scene.h"
#include "scene/limits.h"
#include "shared/types.h"

#include <algorithm>
#include <cstdio>

namespace luz {

namespace {

// The stack sizes of the universal kernel (a 4-wide BVH needs 3 entries a level, plus the root).
constexpr int kUniversalRayStack = limits::kMaxDepth;
constexpr int kUniversalBvhStack = 3 * kUniversalBvhDepth + 1;

}  // namespace

bool universal_kernel_fits(int ray_stack, int bvh_stack) {
    return ray_stack <= kUniversalRayStack && bvh_stack <= kUniversalBvhStack;
}

bool universal_kernel_can_replace(const KernelConfig& c) {
    return !c.fast_math && !c.double_precision && !c.brute_force && c.fixed_offset <= 0 && !c.primary_only;
}

bool packets_for(const KernelConfig& c, const std::string& device_type) {
    if (c.double_precision || c.universal) return false;  // packets are float16 lanes; the
    // universal kernel keeps its single code path (its compile time is what it is for)
    return c.packet_mode == PacketMode::On || (c.packet_mode == PacketMode::Auto && device_type == "cpu");
}

Defines kernel_defines(const SceneFeatures& f, int ray_stack, int bvh_stack, const KernelConfig& config) {
    Defines d;
    const bool all = !config.specialise || config.universal;
    auto flag = [&](const char* name, bool on) {
        if (all || on) d.emplace_back(name, "1");
    };
    flag("LUZ_HAS_SPHERES", f.spheres > 0);
    flag("LUZ_HAS_TRIANGLES", f.triangles > 0);
    flag("LUZ_HAS_CONES", f.cones > 0);
    flag("LUZ_HAS_PLANES", f.planes > 0);
    flag("LUZ_HAS_INSTANCES", f.instances > 0);
    flag("LUZ_HAS_DIRECTIONAL_LIGHTS", f.directional_lights > 0);
    flag("LUZ_HAS_RECTANGLE_LIGHTS", f.rectangle_lights > 0);
    flag("LUZ_HAS_AREA_LIGHTS", f.rectangle_lights > 0 || f.sphere_lights > 0);
    flag("LUZ_HAS_ATTENUATION", f.attenuation);
    flag("LUZ_HAS_PHONG", f.phong);
    flag("LUZ_HAS_BLINN", f.blinn);
    flag("LUZ_HAS_REFLECTION", f.reflection);
    flag("LUZ_HAS_REFRACTION", f.refraction);
    flag("LUZ_HAS_STRAIGHT_TRANSMISSION", f.straight_transmission());
    flag("LUZ_HAS_MASK", f.mask);
    flag("LUZ_HAS_TRANSPARENT_SHADOWS", f.transparent_shadows);
    flag("LUZ_HAS_CUTOFF", f.cutoff);
    flag("LUZ_HAS_GOURAUD", f.gouraud);
    flag("LUZ_HAS_SMOOTH_NORMALS", f.smooth);
    flag("LUZ_HAS_TEXTURES", f.image_textures || f.checker_textures);
    if (!all) d.emplace_back("LUZ_LIGHT_COUNT", std::to_string(f.lights()));
    const int sampling = config.universal ? LUZ_SAMPLING_ANY : device_sampling(f.sampling);
    d.emplace_back("LUZ_SAMPLING", std::to_string(sampling));
    if (config.universal) {
        d.emplace_back("LUZ_RAY_STACK", std::to_string(kUniversalRayStack));
        d.emplace_back("LUZ_BVH_STACK", std::to_string(kUniversalBvhStack));
    } else {
        // The general kernel still needs a stack deep enough for any material mix at this depth.
        const int general_stack = 1 + std::max(0, f.max_depth - 1);
        d.emplace_back("LUZ_RAY_STACK", std::to_string(all ? std::max(ray_stack, general_stack) : ray_stack));
        d.emplace_back("LUZ_BVH_STACK", std::to_string(std::max(1, bvh_stack)));
    }
    // Two different things: LUZ_DEVICE_HAS_FP64, the device *can* compute in double (the
    // triangle test's exact fallback uses it in the float kernels); LUZ_REAL_IS_DOUBLE, the
    // kernels *do* (real = double, kernels/shared/compat.h).
    if (config.fp64) d.emplace_back("LUZ_DEVICE_HAS_FP64", "1");
    // Spheres and triangles in double where float cannot place them (features.h); the double
    // kernels already are.
    if (!config.universal && f.sphere_fp64 && config.fp64 && !config.double_precision)
        d.emplace_back("LUZ_SPHERE_FP64", "1");
    if (!config.universal && f.triangle_fp64 && config.fp64 && !config.double_precision)
        d.emplace_back("LUZ_TRIANGLE_FP64", "1");
    if (config.double_precision) d.emplace_back("LUZ_REAL_IS_DOUBLE", "1");
    if (config.brute_force) d.emplace_back("LUZ_BRUTE_FORCE", "1");
    if (config.render_only) d.emplace_back("LUZ_RENDER_ONLY", "1");
    if (config.packets) d.emplace_back("LUZ_PACKETS", "1");
    if (config.primary_only) d.emplace_back("LUZ_PRIMARY_ONLY", "1");
    if (config.fixed_offset > 0) {
        char value[32];
        std::snprintf(value, sizeof value, "%.9gf", config.fixed_offset);
        d.emplace_back("LUZ_FIXED_OFFSET", value);
    }
    return d;
}

std::string build_options(const Defines& defines, const KernelConfig& config) {
    std::string s;
    for (const auto& [name, value] : defines) {
        if (!s.empty()) s += ' ';
        s += "-D" + name + "=" + value;
    }
    if (config.fast_math) s += " -cl-fast-relaxed-math";
    return s;
}

}  // namespace luz
