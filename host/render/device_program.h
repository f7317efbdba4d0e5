// The kernels built for one scene: its feature analysis turned into build options, the source
// assembled, the program built through the binary cache, and every entry point created. When
// asked, the cached universal kernel stands in for a scene whose own kernels are not cached yet.
#pragma once

#include "cl/program.h"
#include "render/build_options.h"
#include "render/kernels.h"

#include <array>
#include <functional>
#include <string>

namespace luz {

// What a first render of a feature set does (none of it when the cache is off).
struct ColdStart {
    // The scene's own kernels not in the cache: render with the cached universal kernel instead,
    // when it can stand in (build_options.h), and leave the own kernels to be built for next time
    // (DeviceProgram::deferred_entry).
    bool universal_fallback = false;
    // Called just before kernels are compiled from source: the wait a user should be told about.
    std::function<void()> before_build;
};

enum class ProgramKind { Specialised, General, Universal };
const char* program_kind_name(ProgramKind kind);  // "specialised", "general", "universal"

struct DeviceProgram {
    ProgramKind kind = ProgramKind::Specialised;
    bool packets = false;  // luz_render traces 4×4 blocks of samples (KernelConfig::packets)
    Defines defines;
    std::string options;  // what clBuildProgram got
    std::string source;   // the assembled source (--dump-kernel writes it)
    BuildResult build;
    std::array<Kernel, static_cast<std::size_t>(KernelId::Count)> kernels;
    // The universal kernel stood in: the cache entry the scene's own kernels will have, not built.
    std::string deferred_entry;
    // The universal kernel was looked for and is not cached either: the entry it will have.
    std::string universal_entry_missing;

    // An InternalError for a kernel the program does not have (a stage of a render-only program).
    cl_kernel get(KernelId id) const;
};

DeviceProgram build_device_program(const Context& ctx, const SceneFeatures& features, int ray_stack, int bvh_stack,
                                   const KernelConfig& config, const CacheOptions& cache, const ColdStart& cold = {});

// The scene's own program as build_device_program builds it for this device (its kind, packet
// mode, defines, options and source), without building it: for analyses of what a program holds.
DeviceProgram describe_device_program(const DeviceInfo& device, const SceneFeatures& features, int ray_stack,
                                      int bvh_stack, const KernelConfig& config);

}  // namespace luz
