// The typed arguments of each entry point of kernels/luz.cl and the one function a kernel that
// sets them. The structs and the order come from the lists the kernels declare their parameters
// with (kernels/shared/kernel_args.h, kernels/shared/scene_arrays.h), so host and kernel cannot
// disagree on an argument's place; the renderer, the stage tests (tests/util/stages.cpp) and the
// benchmarks (bench/support/luz_stages.cpp) set kernel arguments only through these.
//   set_closest_args(k, renderer.buffers(), ClosestArgs{.rays = rays, .pixels = nullptr, .count = n, .hits = hits});
#pragma once

#include "cl/buffer.h"
#include "render/scene_buffers.h"
#include "shared/kernel_args.h"
#include "shared/types.h"

#include <cstddef>

namespace luz {

// A buffer argument: a DeviceBuffer of the element type the kernel declares, or none (nullptr:
// the stage kernels' optional pixels). No default: a designated initialiser must name it.
template <typename T>
class BufferArg {
public:
    BufferArg(const DeviceBuffer<T>& buffer) : mem_(buffer.get()) {}
    BufferArg(std::nullptr_t) {}
    cl_mem get() const { return mem_; }

private:
    cl_mem mem_ = nullptr;
};

#define LUZ_ARG_BUFFER(T, name) BufferArg<T> name;
#define LUZ_ARG_VALUE(T, name) T name;
struct RenderArgs {
    LUZ_RENDER_ARGS(LUZ_ARG_BUFFER, LUZ_ARG_BUFFER, LUZ_ARG_VALUE)
};
struct GenerateArgs {
    LUZ_GENERATE_ARGS(LUZ_ARG_BUFFER, LUZ_ARG_BUFFER, LUZ_ARG_VALUE)
};
struct ClosestArgs {
    LUZ_CLOSEST_ARGS(LUZ_ARG_BUFFER, LUZ_ARG_BUFFER, LUZ_ARG_VALUE)
};
struct AnyArgs {
    LUZ_ANY_ARGS(LUZ_ARG_BUFFER, LUZ_ARG_BUFFER, LUZ_ARG_VALUE)
};
struct ShadeArgs {
    LUZ_SHADE_ARGS(LUZ_ARG_BUFFER, LUZ_ARG_BUFFER, LUZ_ARG_VALUE)
};
#undef LUZ_ARG_BUFFER
#undef LUZ_ARG_VALUE

// luz_render, all of it; or, for the renderer's tile loop, which sets the scene's arguments once
// (set_scene_args returns `first`), only the tile's.
void set_render_args(cl_kernel k, const SceneBuffers& scene, const RenderArgs& args);
void set_render_args(cl_kernel k, unsigned first, const RenderArgs& args);
// luz_stage_generate: LuzGlobals, then its list.
void set_generate_args(cl_kernel k, const SceneBuffers& scene, const GenerateArgs& args);
void set_closest_args(cl_kernel k, const SceneBuffers& scene, const ClosestArgs& args);
void set_any_args(cl_kernel k, const SceneBuffers& scene, const AnyArgs& args);
void set_shade_args(cl_kernel k, const SceneBuffers& scene, const ShadeArgs& args);
// The two kernels without a leading argument to hang a list on: luz_resolve_corners(corners,
// width, height, film) and luz_layout_probe(out).
void set_resolve_corners_args(cl_kernel k, const DeviceBuffer<float4>& corners, int width, int height,
                              const DeviceBuffer<float4>& film);
void set_layout_probe_args(cl_kernel k, const DeviceBuffer<int>& out);

}  // namespace luz
