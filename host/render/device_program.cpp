#include "render/device_program.h"

#include "cl/kernel_source.h"
#include "util/error.h"

namespace luz {

const char* program_kind_name(ProgramKind kind) {
    switch (kind) {
        case ProgramKind::Specialised:
            return "specialised";
        case ProgramKind::General:
            return "general";
        case ProgramKind::Universal:
            return "universal";
    }
    return "?";
}

namespace {

ProgramKind kind_of(const KernelConfig& c) {
    return c.universal ? ProgramKind::Universal : c.specialise ? ProgramKind::Specialised : ProgramKind::General;
}

// What one configuration's program is (options, source), before any build.
DeviceProgram unbuilt_program(const std::string& source, const SceneFeatures& features, int ray_stack, int bvh_stack,
                              const KernelConfig& cfg) {
    DeviceProgram p;
    p.kind = kind_of(cfg);
    p.packets = cfg.packets;
    p.defines = kernel_defines(features, ray_stack, bvh_stack, cfg);
    p.options = build_options(p.defines, cfg);
    p.source = source;
    return p;
}

// The options and the build (or the cache lookup alone) for one configuration; no kernels yet.
DeviceProgram program_for(const Context& ctx, const std::string& source, const SceneFeatures& features, int ray_stack,
                          int bvh_stack, const KernelConfig& cfg, const CacheOptions& cache, const OnCacheMiss& miss) {
    DeviceProgram p = unbuilt_program(source, features, ray_stack, bvh_stack, cfg);
    p.build = build_program(ctx, source, p.options, cache, miss);
    return p;
}

// The configuration a device gets for a scene: its fp64 and its packet mode.
KernelConfig config_for(const KernelConfig& config, const DeviceInfo& device, const SceneFeatures& /*features*/) {
    KernelConfig cfg = config;
    cfg.fp64 = device.fp64;
    // Scenes with instances too: the packet walks the world's BVH, each lane the instances
    // (kernels/stages/instances.h, docs/packets.md).
    cfg.packets = packets_for(cfg, device.type);
    return cfg;
}

DeviceProgram with_kernels(DeviceProgram p, const KernelConfig& cfg) {
    for (std::size_t i = 0; i < p.kernels.size(); ++i)
        if (!cfg.render_only || renders(static_cast<KernelId>(i)))
            p.kernels[i] = create_kernel(p.build.program, kKernelNames[i]);
    return p;
}

}  // namespace

namespace {

// What float and double cannot hold (scene/features.h), said with the object's name: never
// silently wrong.
std::vector<std::string> precision_warnings(const SceneFeatures& f, const KernelConfig& cfg,
                                            const std::string& device) {
    std::vector<std::string> w;
    if (cfg.double_precision) return w;
    auto say = [&](bool needed, bool beyond, const std::string& object) {
        if (!needed) return;
        if (!cfg.fp64)
            w.push_back(
                object + " needs more precision than float holds, and " + device +
                " lacks cl_khr_fp64: its surface, shadows and contacts may be misplaced (docs/error-bounds.md)");
        else if (beyond)
            w.push_back(object + " needs more precision than even double holds: its surface may be misplaced");
    };
    say(f.sphere_fp64, f.beyond_double, f.precision_object);
    say(f.triangle_fp64, f.triangle_beyond_double, f.triangle_precision_object);
    return w;
}

DeviceProgram build_program_for_scene(const Context& ctx, const SceneFeatures& features, int ray_stack, int bvh_stack,
                                      const KernelConfig& config, const CacheOptions& cache, const ColdStart& cold);

}  // namespace

DeviceProgram describe_device_program(const DeviceInfo& device, const SceneFeatures& features, int ray_stack,
                                      int bvh_stack, const KernelConfig& config) {
    return unbuilt_program(assemble_kernel_source(kKernelEntryFile), features, ray_stack, bvh_stack,
                           config_for(config, device, features));
}

DeviceProgram build_device_program(const Context& ctx, const SceneFeatures& features, int ray_stack, int bvh_stack,
                                   const KernelConfig& config, const CacheOptions& cache, const ColdStart& cold) {
    DeviceProgram p = build_program_for_scene(ctx, features, ray_stack, bvh_stack, config, cache, cold);
    KernelConfig cfg = config;
    cfg.fp64 = ctx.device_info().fp64;
    for (std::string& w : precision_warnings(features, cfg, ctx.device_info().name))
        p.build.warnings.push_back(std::move(w));
    return p;
}

namespace {

DeviceProgram build_program_for_scene(const Context& ctx, const SceneFeatures& features, int ray_stack, int bvh_stack,
                                      const KernelConfig& config, const CacheOptions& cache, const ColdStart& cold) {
    const KernelConfig cfg = config_for(config, ctx.device_info(), features);
    if (cfg.brute_force && features.instances > 0)
        throw UserError(
            "--brute-force tests the world's primitives without a BVH and cannot walk instances; "
            "render this scene with the BVH, or with \"instancing\": false in the scene");
    if (cfg.double_precision && !cfg.fp64)
        throw UserError("the double-precision kernels need cl_khr_fp64, which " + ctx.device_info().name + " lacks");
    // The defines travel as build options (one source for every scene: the cache key still
    // changes with them).
    const std::string source = assemble_kernel_source(kKernelEntryFile);
    const OnCacheMiss build{true, cold.before_build};

    const bool may_stand_in =
        cold.universal_fallback && cache.enabled && cfg.specialise && !cfg.universal &&
        universal_kernel_can_replace(cfg) && universal_kernel_fits(ray_stack, bvh_stack) &&
        !((features.sphere_fp64 || features.triangle_fp64) && cfg.fp64);  // the universal kernel is float
    if (!may_stand_in)
        return with_kernels(program_for(ctx, source, features, ray_stack, bvh_stack, cfg, cache, build), cfg);

    const OnCacheMiss lookup_only{false, {}};
    DeviceProgram own = program_for(ctx, source, features, ray_stack, bvh_stack, cfg, cache, lookup_only);
    if (own.build.program) return with_kernels(std::move(own), cfg);
    if (own.build.cache_file.empty())  // no cache folder after all: nothing to defer to
        return with_kernels(program_for(ctx, source, features, ray_stack, bvh_stack, cfg, cache, build), cfg);

    KernelConfig universal = cfg;
    universal.universal = true;
    universal.packets = packets_for(universal, ctx.device_info().type);
    DeviceProgram stand_in = program_for(ctx, source, features, ray_stack, bvh_stack, universal, cache, lookup_only);
    std::vector<std::string> warnings = std::move(own.build.warnings);  // e.g. a corrupt entry deleted
    DeviceProgram p;
    if (stand_in.build.program) {
        p = std::move(stand_in);
        p.deferred_entry = own.build.cache_file;
    } else {
        warnings.insert(warnings.end(), stand_in.build.warnings.begin(), stand_in.build.warnings.end());
        p = program_for(ctx, source, features, ray_stack, bvh_stack, cfg, cache, build);
        p.universal_entry_missing = stand_in.build.cache_file;
    }
    warnings.insert(warnings.end(), p.build.warnings.begin(), p.build.warnings.end());
    p.build.warnings = std::move(warnings);
    const KernelConfig made = p.kind == ProgramKind::Universal ? universal : cfg;
    return with_kernels(std::move(p), made);
}

}  // namespace

cl_kernel DeviceProgram::get(KernelId id) const {
    const cl_kernel k = kernels[static_cast<std::size_t>(id)].get();
    if (!k)
        throw InternalError(std::string("kernel ") + kernel_name(id) + " is not in this program (built render-only)");
    return k;
}

}  // namespace luz
