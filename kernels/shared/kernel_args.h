// The arguments of the entry points of kernels/luz.cl that follow their leading ones (the scene's,
// LUZ_SCENE_ARGS in stages/scene_data.h; luz_stage_generate's LuzGlobals), one list a kernel,
// in the kernel's order. Each list is expanded twice: into the kernel's parameters (kernels/luz.cl,
// LUZ_KERNEL_PARAMS) and into the host's typed arguments and the function that sets them
// (host/render/launch_args.h), so the order is written once.
//   IN(T, name):    a buffer of T the kernel reads (__global const T*)
//   OUT(T, name):   a buffer of T the kernel writes (__global T*)
//   VALUE(T, name): a T passed by value
#pragma once

// luz_render: the tile [x0, x_end) × [y0, y_end) of a film_width-wide sample grid; the ray
// counts in counts from counts_offset (kernels/luz.cl, store_counts), a record per work-item, or
// per sample when per_sample_counts is set (the tests' sample regions).
// The lists are laid out by hand, a group of arguments a line (clang-format would wrap them
// wherever the column limit falls).
// clang-format off
#define LUZ_RENDER_ARGS(IN, OUT, VALUE)                                                      \
    VALUE(int, x0) VALUE(int, y0) VALUE(int, x_end) VALUE(int, y_end) VALUE(int, film_width) \
    OUT(float4, film) OUT(unsigned int, counts) VALUE(int, counts_offset) VALUE(int, per_sample_counts)

// luz_stage_generate (after LuzGlobals): camera rays through count image-plane points.
#define LUZ_GENERATE_ARGS(IN, OUT, VALUE) IN(float4, points) VALUE(int, count) OUT(LuzRay, rays)

// luz_stage_closest and luz_stage_any: count rays; pixels (optional) address the mask pattern.
#define LUZ_CLOSEST_ARGS(IN, OUT, VALUE) IN(LuzRay, rays) IN(int2, pixels) VALUE(int, count) OUT(LuzHit, hits)
#define LUZ_ANY_ARGS(IN, OUT, VALUE) IN(LuzRay, rays) IN(int2, pixels) VALUE(int, count) OUT(int, occluded)

// luz_stage_shade: local shading of count hits; counters (LUZ_STAGE_COUNTERS) summed atomically.
#define LUZ_SHADE_ARGS(IN, OUT, VALUE)                                           \
    IN(LuzRay, rays) IN(LuzHit, hits) IN(int2, pixels) VALUE(int, count)         \
    OUT(float4, colours) OUT(unsigned int, counters)
// clang-format on

#ifdef __OPENCL_VERSION__
// A list as kernel parameters, each with its leading comma (they follow the leading ones).
#define LUZ_PARAM_IN(T, name) , __global const T* name
#define LUZ_PARAM_OUT(T, name) , __global T* name
#define LUZ_PARAM_VALUE(T, name) , T name
#define LUZ_KERNEL_PARAMS(list) list(LUZ_PARAM_IN, LUZ_PARAM_OUT, LUZ_PARAM_VALUE)
#endif
