// The one list of the kernels' entry points (kernels/luz.cl): every launch names its kernel
// from here, so a renamed entry point breaks the build of the host, not a run.
#pragma once

#include <array>
#include <cstddef>

namespace luz {

inline constexpr const char* kKernelEntryFile = "kernels/luz.cl";

enum class KernelId : std::size_t {
    Render,          // per-sample Whitted tracer over a tile
    ResolveCorners,  // SPD corner rays -> pixels
    Generate,        // stage: camera rays
    Closest,         // stage: closest hit
    Any,             // stage: any hit (occlusion)
    Shade,           // stage: local shading with shadow rays
    LayoutProbe,     // the device's sizes and offsets of the shared structs
    Count
};

inline constexpr std::array<const char*, static_cast<std::size_t>(KernelId::Count)> kKernelNames = {
    "luz_render",    "luz_resolve_corners", "luz_stage_generate", "luz_stage_closest",
    "luz_stage_any", "luz_stage_shade",     "luz_layout_probe",
};

inline constexpr const char* kernel_name(KernelId id) { return kKernelNames[static_cast<std::size_t>(id)]; }

// The kernels a render-only program has (KernelConfig::render_only: kernels/luz.cl compiles the
// others out under LUZ_RENDER_ONLY).
inline constexpr bool renders(KernelId id) { return id == KernelId::Render || id == KernelId::ResolveCorners; }

}  // namespace luz
