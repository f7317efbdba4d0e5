// The kernels built for one scene: its feature analysis turned into build options, the source
// assembled, the program built through the binary cache, and every entry point created.
#pragma once

#include "cl/program.h"
#include "render/build_options.h"
#include "render/kernels.h"

#include <array>
#include <string>

namespace luz {

struct DeviceProgram {
    Defines defines;
    std::string options;  // what clBuildProgram got
    std::string source;   // the assembled source (--dump-kernel writes it)
    BuildResult build;
    std::array<Kernel, static_cast<std::size_t>(KernelId::Count)> kernels;

    cl_kernel get(KernelId id) const { return kernels[static_cast<std::size_t>(id)].get(); }
};

DeviceProgram build_device_program(const Context& ctx, const SceneFeatures& features, int ray_stack, int bvh_stack,
                                   const KernelConfig& config, const CacheOptions& cache);

}  // namespace luz
