#include "util/stages.h"

#include "cl/error.h"
#include "cl/launch.h"
#include "render/kernels.h"
#include "render/launch_args.h"
#include "render/launch_geometry.h"

#include <algorithm>
#include <stdexcept>

namespace luz::test {

namespace {

// Launches are waited for: every result is read right after anyway, and a timing or an error
// then belongs to the launch that caused it.
void wait_for(const Event& e) {
    const cl_event raw = e.get();
    LUZ_CL_CHECK(clWaitForEvents(1, &raw));
}

std::size_t rounded(std::size_t n) { return (n + 63) / 64 * 64; }

int count_of(std::size_t n) {
    if (n > static_cast<std::size_t>(1) << 30) throw std::length_error("stage launch too large");
    return static_cast<int>(n);
}

// One work-item per input, waited for.
void run_1d(const Context& ctx, cl_kernel k, const char* name, std::size_t count) {
    const std::size_t global = rounded(count);
    wait_for(launch(ctx, k, name, 1, &global, nullptr, nullptr));
}

// A stage kernel's rays and their optional pixels, uploaded.
struct RayInput {
    DeviceBuffer<LuzRay> rays;
    DeviceBuffer<int2> pixels;
    bool has_pixels = false;
    int count = 0;

    RayInput(const Context& ctx, const std::vector<LuzRay>& r, const std::vector<int2>* px)
        : rays(create_buffer<LuzRay>(ctx, "rays", CL_MEM_READ_ONLY, r)),
          has_pixels(px != nullptr),
          count(count_of(r.size())) {
        if (px) pixels = create_buffer<int2>(ctx, "pixels", CL_MEM_READ_ONLY, *px);
    }
    // None: the kernel then uses pixel (0, 0).
    BufferArg<int2> pixel_arg() const { return has_pixels ? BufferArg<int2>(pixels) : BufferArg<int2>(nullptr); }
};

}  // namespace

std::vector<LuzRay> StageRunner::generate(const std::vector<float4>& points) const {
    if (points.empty()) return {};
    const Context& ctx = r_.context();
    auto in = create_buffer<float4>(ctx, "points", CL_MEM_READ_ONLY, points);
    auto out = create_buffer<LuzRay>(ctx, "rays", CL_MEM_WRITE_ONLY, points.size());
    cl_kernel k = r_.kernel(KernelId::Generate);
    set_generate_args(k, r_.buffers(), GenerateArgs{.points = in, .count = count_of(points.size()), .rays = out});
    run_1d(ctx, k, "luz_stage_generate", points.size());
    return read_buffer(ctx, out);
}

std::vector<LuzHit> StageRunner::closest(const std::vector<LuzRay>& rays, const std::vector<int2>* pixels) const {
    if (rays.empty()) return {};
    const Context& ctx = r_.context();
    const RayInput in(ctx, rays, pixels);
    auto out = create_buffer<LuzHit>(ctx, "hits", CL_MEM_WRITE_ONLY, rays.size());
    cl_kernel k = r_.kernel(KernelId::Closest);
    set_closest_args(k, r_.buffers(),
                     ClosestArgs{.rays = in.rays, .pixels = in.pixel_arg(), .count = in.count, .hits = out});
    run_1d(ctx, k, "luz_stage_closest", rays.size());
    return read_buffer(ctx, out);
}

std::vector<int> StageRunner::any(const std::vector<LuzRay>& rays, const std::vector<int2>* pixels) const {
    if (rays.empty()) return {};
    const Context& ctx = r_.context();
    const RayInput in(ctx, rays, pixels);
    auto out = create_buffer<cl_int>(ctx, "occluded", CL_MEM_WRITE_ONLY, rays.size());
    cl_kernel k = r_.kernel(KernelId::Any);
    set_any_args(k, r_.buffers(),
                 AnyArgs{.rays = in.rays, .pixels = in.pixel_arg(), .count = in.count, .occluded = out});
    run_1d(ctx, k, "luz_stage_any", rays.size());
    const std::vector<cl_int> got = read_buffer(ctx, out);
    return std::vector<int>(got.begin(), got.end());
}

ShadeResult StageRunner::shade(const std::vector<LuzRay>& rays, const std::vector<LuzHit>& hits,
                               const std::vector<int2>* pixels) const {
    ShadeResult res;
    if (rays.empty()) return res;
    if (hits.size() != rays.size()) throw std::invalid_argument("shade: one hit per ray");
    const Context& ctx = r_.context();
    const RayInput in(ctx, rays, pixels);
    auto h = create_buffer<LuzHit>(ctx, "hits", CL_MEM_READ_ONLY, hits);
    auto out = create_buffer<float4>(ctx, "colours", CL_MEM_WRITE_ONLY, rays.size());
    const std::vector<cl_uint> zero(LUZ_STAGE_COUNTERS, 0u);
    auto counters = create_buffer<cl_uint>(ctx, "counters", CL_MEM_READ_WRITE, zero);
    cl_kernel k = r_.kernel(KernelId::Shade);
    set_shade_args(k, r_.buffers(),
                   ShadeArgs{.rays = in.rays,
                             .hits = h,
                             .pixels = in.pixel_arg(),
                             .count = in.count,
                             .colours = out,
                             .counters = counters});
    run_1d(ctx, k, "luz_stage_shade", rays.size());
    res.colours = read_buffer(ctx, out);
    const std::vector<cl_uint> c = read_buffer(ctx, counters);
    for (int i = 0; i < LUZ_STAGE_COUNTERS; ++i) res.counters[i] = c[static_cast<std::size_t>(i)];
    return res;
}

int StageRunner::sample_width() const {
    const LuzGlobals& g = r_.device_scene().globals;
    return g.sampling == LUZ_SAMPLING_CORNERS ? g.width + 1 : g.width;
}
int StageRunner::sample_height() const {
    const LuzGlobals& g = r_.device_scene().globals;
    return g.sampling == LUZ_SAMPLING_CORNERS ? g.height + 1 : g.height;
}

SampleRegion StageRunner::render_samples(int x0, int y0, int x1, int y1) const {
    SampleRegion out;
    out.x0 = x0;
    out.y0 = y0;
    out.x1 = x1;
    out.y1 = y1;
    if (x1 <= x0 || y1 <= y0) return out;
    const Context& ctx = r_.context();
    const int sw = sample_width(), sh = sample_height();
    auto film = create_buffer<float4>(ctx, "film", CL_MEM_READ_WRITE,
                                      static_cast<std::size_t>(sw) * static_cast<std::size_t>(sh));
    auto counts = create_buffer<cl_uint>(ctx, "counts", CL_MEM_READ_WRITE, out.samples() * LUZ_COUNTED_KINDS);
    cl_kernel k = r_.kernel(KernelId::Render);
    set_render_args(k, r_.buffers(),
                    RenderArgs{.x0 = x0,
                               .y0 = y0,
                               .x_end = x1,
                               .y_end = y1,
                               .film_width = sw,
                               .film = film,
                               .counts = counts,
                               .counts_offset = 0,
                               .per_sample_counts = 1});  // each sample's counts
    // The work-groups KernelRenderer launches (PoCL compiles each new size anew): 8×8 pixels, or
    // 4×4 packet work-items of 4×4 samples each.
    const std::size_t block = render_block(r_.program().packets), group = render_group(r_.program().packets);
    const auto global_size = [&](int samples) {
        const std::size_t items = (static_cast<std::size_t>(samples) + block - 1) / block;
        return (items + group - 1) / group * group;
    };
    const std::size_t global[2] = {global_size(x1 - x0), global_size(y1 - y0)};
    const std::size_t local[2] = {group, group};
    wait_for(launch(ctx, k, "luz_render (samples)", 2, global, local, nullptr));
    const std::vector<cl_uint> c = read_buffer(ctx, counts);
    out.counts.assign(c.begin(), c.end());
    const std::vector<float4> f = read_buffer(ctx, film);
    out.colours.reserve(out.samples());
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            out.colours.push_back(
                f[static_cast<std::size_t>(y) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(x)]);
    return out;
}

ScenePrim StageRunner::scene_prim(const LuzHit& h) const {
    if (h.prim < 0) return {};
    const int kind = h.prim & 3, index = h.prim >> 2;
    if (kind == LUZ_KIND_PLANE) return {kind, index};
    const std::vector<int>& order = r_.device_scene().order[static_cast<std::size_t>(kind)];
    if (index < 0 || static_cast<std::size_t>(index) >= order.size()) return {kind, -2};  // a corrupt id
    return {kind, order[static_cast<std::size_t>(index)]};
}

int StageRunner::device_prim(int kind, int scene_index) const {
    if (kind == LUZ_KIND_PLANE) return scene_index * 4 + kind;
    if (inverse_.empty()) {
        inverse_.resize(3);
        for (std::size_t k = 0; k < 3; ++k) {
            const std::vector<int>& order = r_.device_scene().order[k];
            inverse_[k].assign(order.size(), -1);
            for (std::size_t slot = 0; slot < order.size(); ++slot)  // -1: an empty lane of a leaf block
                if (order[slot] >= 0) inverse_[k][static_cast<std::size_t>(order[slot])] = static_cast<int>(slot);
        }
    }
    return inverse_[static_cast<std::size_t>(kind)][static_cast<std::size_t>(scene_index)] * 4 + kind;
}

}  // namespace luz::test
