#include "support/luz_stages.h"

#include "cl/error.h"
#include "cl/launch.h"
#include "render/kernels.h"
#include "render/launch_args.h"

namespace luz::bench {

namespace {

std::size_t rounded(std::size_t n) { return (n + kStageGroup - 1) / kStageGroup * kStageGroup; }

void launch_1d(const Context& ctx, cl_kernel k, const char* name, std::size_t count) {
    if (count == 0) return;
    const std::size_t global = rounded(count), local = kStageGroup;
    launch(ctx, k, name, 1, &global, &local, nullptr);
    ctx.finish();
}

}  // namespace

LuzStages::LuzStages(const KernelRenderer& renderer) : r_(renderer) {
    counters_ = create_buffer<cl_uint>(r_.context(), "stage counters", CL_MEM_READ_WRITE, LUZ_STAGE_COUNTERS);
}

void LuzStages::generate(const std::vector<float4>& points) {
    const Context& ctx = r_.context();
    eye_count_ = points.size();
    auto pts = create_buffer(ctx, "eye points", CL_MEM_READ_ONLY, points);
    eye_rays_ = create_buffer<LuzRay>(ctx, "eye rays", CL_MEM_READ_WRITE, eye_count_);
    hits_ = create_buffer<LuzHit>(ctx, "eye hits", CL_MEM_READ_WRITE, eye_count_);
    colours_ = create_buffer<float4>(ctx, "local colours", CL_MEM_READ_WRITE, eye_count_);
    std::vector<int2> pixels(eye_count_);
    for (std::size_t i = 0; i < eye_count_; ++i)
        pixels[i] = int2{static_cast<int>(points[i].z), static_cast<int>(points[i].w)};
    eye_pixels_ = create_buffer(ctx, "eye pixels", CL_MEM_READ_ONLY, pixels);

    cl_kernel k = r_.kernel(KernelId::Generate);
    set_generate_args(k, r_.buffers(),
                      GenerateArgs{.points = pts, .count = static_cast<cl_int>(eye_count_), .rays = eye_rays_});
    launch_1d(ctx, k, "luz_stage_generate", eye_count_);
}

std::vector<LuzRay> LuzStages::eye_rays() const { return read_buffer(r_.context(), eye_rays_); }

void LuzStages::closest() {
    cl_kernel k = r_.kernel(KernelId::Closest);
    set_closest_args(
        k, r_.buffers(),
        ClosestArgs{.rays = eye_rays_, .pixels = eye_pixels_, .count = static_cast<cl_int>(eye_count_), .hits = hits_});
    launch_1d(r_.context(), k, "luz_stage_closest", eye_count_);
}

std::vector<LuzHit> LuzStages::hits() const { return read_buffer(r_.context(), hits_); }

void LuzStages::shade(RayCounts* counts) {
    const Context& ctx = r_.context();
    const cl_uint zero = 0;
    LUZ_CL_CHECK(clEnqueueFillBuffer(ctx.queue(), counters_.get(), &zero, sizeof zero, 0, counters_.bytes(), 0, nullptr,
                                     nullptr));
    cl_kernel k = r_.kernel(KernelId::Shade);
    set_shade_args(k, r_.buffers(),
                   ShadeArgs{.rays = eye_rays_,
                             .hits = hits_,
                             .pixels = eye_pixels_,
                             .count = static_cast<cl_int>(eye_count_),
                             .colours = colours_,
                             .counters = counters_});
    launch_1d(ctx, k, "luz_stage_shade", eye_count_);
    if (counts) {
        const std::vector<cl_uint> c = read_buffer(ctx, counters_);
        *counts = RayCounts{};
        counts->shadow = c[LUZ_COUNT_SHADOW];
    }
}

std::vector<float4> LuzStages::colours() const { return read_buffer(r_.context(), colours_); }

void LuzStages::set_shadow_rays(const std::vector<LuzRay>& rays, const std::vector<int2>& pixels) {
    const Context& ctx = r_.context();
    shadow_count_ = rays.size();
    shadow_rays_ = create_buffer(ctx, "shadow rays", CL_MEM_READ_ONLY, rays);
    shadow_pixels_ = create_buffer(ctx, "shadow pixels", CL_MEM_READ_ONLY, pixels);
    occluded_ = create_buffer<cl_int>(ctx, "occluded", CL_MEM_READ_WRITE, shadow_count_);
}

void LuzStages::any() {
    cl_kernel k = r_.kernel(KernelId::Any);
    set_any_args(k, r_.buffers(),
                 AnyArgs{.rays = shadow_rays_,
                         .pixels = shadow_pixels_,
                         .count = static_cast<cl_int>(shadow_count_),
                         .occluded = occluded_});
    launch_1d(r_.context(), k, "luz_stage_any", shadow_count_);
}

std::vector<int> LuzStages::occluded() const {
    const std::vector<cl_int> o = read_buffer(r_.context(), occluded_);
    return std::vector<int>(o.begin(), o.end());
}

}  // namespace luz::bench
