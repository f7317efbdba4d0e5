// The kernels' build options, made in one place from the feature analysis: "compile and run
// only what the scene needs". A general build (every feature on) exists to measure what the
// specialisation buys; the sizes (ray stack, BVH stack) are the scene's in both.
#pragma once

#include "scene/features.h"

#include <string>
#include <utility>
#include <vector>

namespace luz {

// Packet tracing (kernels/stages/packet.h): a work-item traces the 16 rays of a 4×4 block of
// samples together. Auto: on CPU devices (SIMD across rays), off on GPUs (one ray per
// work-item fills them better) and for the double-precision kernels. Same image either way.
enum class PacketMode { Auto, Off, On };

struct KernelConfig {
    bool specialise = true;         // false: every feature compiled in (the general kernel)
    bool fast_math = false;         // -cl-fast-relaxed-math (a named speed/error trade, off by default)
    bool fp64 = false;              // the device has cl_khr_fp64: exact-zero edge fallback in double
    double fixed_offset = 0;        // > 0: spawned rays offset by this fixed distance instead of the
                                    // robust method (only to measure what the robust method buys)
    bool double_precision = false;  // the kernels compute in double (devices with cl_khr_fp64):
                                    // to measure what float precision costs against the reference
    bool brute_force = false;       // every primitive for every ray, no BVH: to measure what the BVH buys
    bool render_only = false;       // only the render kernels (KernelId::Render, ResolveCorners), no stage
                                    // kernels: a smaller program to build cold and to load warm
    bool universal = false;         // the universal kernel (below) instead of one made for the scene
    PacketMode packet_mode = PacketMode::Auto;
    bool primary_only = false;  // eye rays only, no shading: to measure traversal against other
                                // tracers' primary-ray modes (luz render --primary-only)
    bool packets = false;       // resolved from packet_mode for the device (build_device_program)
};

// Whether a configuration traces packets on a device of this type ("cpu", "gpu", ...).
bool packets_for(const KernelConfig& config, const std::string& device_type);

// The universal kernel: every feature, the sampling mode read at run time, and stacks deep enough
// for any ray tree Luz accepts (limits::kMaxDepth) and any BVH up to kUniversalBvhDepth levels.
// Its build options depend on the device alone, so one cached binary serves every scene: it
// renders a new feature set at once while that set's own (faster) kernels build.
inline constexpr int kUniversalBvhDepth = 32;
// Whether the universal kernel can render a scene whose stacks need these sizes.
bool universal_kernel_fits(int ray_stack, int bvh_stack);
// Whether a configuration computes what the universal kernel computes (no precision or speed
// experiment: fast math, double, brute force, a fixed offset), so that it may stand in.
bool universal_kernel_can_replace(const KernelConfig& config);

using Defines = std::vector<std::pair<std::string, std::string>>;

// With config.universal the features and sizes are ignored (only the device's fp64 counts).
Defines kernel_defines(const SceneFeatures& features, int ray_stack, int bvh_stack, const KernelConfig& config);

// "-D NAME=VALUE ..." plus the math flags.
std::string build_options(const Defines& defines, const KernelConfig& config);

}  // namespace luz
