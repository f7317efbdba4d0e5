#include "render/device_program.h"

#include "cl/kernel_source.h"
#include "util/error.h"

namespace luz {

DeviceProgram build_device_program(const Context& ctx, const SceneFeatures& features, int ray_stack, int bvh_stack,
                                   const KernelConfig& config, const CacheOptions& cache) {
    DeviceProgram p;
    KernelConfig cfg = config;
    cfg.fp64 = ctx.device_info().fp64;
    if (cfg.double_precision && !cfg.fp64)
        throw UserError("the double-precision kernels need cl_khr_fp64, which " + ctx.device_info().name + " lacks");
    p.defines = kernel_defines(features, ray_stack, bvh_stack, cfg);
    p.options = build_options(p.defines, cfg);
    // The defines travel as build options (one source for every scene: the cache key still
    // changes with them); the source itself carries no preamble.
    p.source = assemble_kernel_source(kKernelEntryFile, "");
    p.build = build_program(ctx, p.source, p.options, cache);
    for (std::size_t i = 0; i < p.kernels.size(); ++i) p.kernels[i] = create_kernel(p.build.program, kKernelNames[i]);
    return p;
}

}  // namespace luz
