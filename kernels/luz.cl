// Entry points. The per-pixel render kernel runs the whole seed algorithm for its samples; the
// thin stage kernels run one stage over ray/hit buffers built from the same functions, for the
// cross-check tests and the benchmarks. The host lists them once (host/render/kernels.h). Their
// parameters come from lists the host expands too: the scene's (LUZ_SCENE_ARGS,
// shared/scene_arrays.h) and each kernel's own (LUZ_KERNEL_PARAMS, shared/kernel_args.h);
// docs/architecture.md.
#ifdef LUZ_DEVICE_HAS_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#endif

#include "shared/kernel_args.h"
#include "stages/generate.h"
#include "stages/trace.h"
#if LUZ_PACKETS
#include "stages/packet_trace.h"
#endif

LUZ_INLINE void add_counts(__global uint* out, const RayCounters* c, uint bad) {
    if (c->eye) atomic_add(&out[LUZ_COUNT_EYE], c->eye);
    if (c->eye_hit) atomic_add(&out[LUZ_COUNT_EYE_HIT], c->eye_hit);
    if (c->shadow) atomic_add(&out[LUZ_COUNT_SHADOW], c->shadow);
    if (c->reflected) atomic_add(&out[LUZ_COUNT_REFLECTED], c->reflected);
    if (c->refracted) atomic_add(&out[LUZ_COUNT_REFRACTED], c->refracted);
    if (bad) atomic_add(&out[LUZ_COUNT_BAD_SAMPLES], bad);
}

// A NaN or Inf colour never reaches the film: it is written as black and counted.
LUZ_INLINE real3 finite_or_black(real3 c, uint* bad) {
    if (is_finite3(c)) return c;
    ++*bad;
    return make_real3_s(0.0f);
}

// Per-sample ray counts of a tile, structure of arrays: counts[kind·samples + sample]. Plain
// stores, summed by the host: atomics on shared counters cost 13 % of a render on PoCL (a locked
// instruction per counter per work-item), and more where work-items contend.
LUZ_INLINE void store_counts(__global uint* counts, int samples, int i, const RayCounters* c, uint bad) {
    counts[LUZ_COUNT_EYE * samples + i] = c->eye;
    counts[LUZ_COUNT_EYE_HIT * samples + i] = c->eye_hit;
    counts[LUZ_COUNT_SHADOW * samples + i] = c->shadow;
    counts[LUZ_COUNT_REFLECTED * samples + i] = c->reflected;
    counts[LUZ_COUNT_REFRACTED * samples + i] = c->refracted;
    counts[LUZ_COUNT_BAD_SAMPLES * samples + i] = bad;
}

// The film's 4th channel: the fraction of a sample position's n×n eye rays that hit a surface
// (luz render --alpha; 0 where only the background was seen). The RGB and the ray counts do not
// depend on it, and the host reads it out only when asked, so it is written always: one lane of
// the store that wrote 0 before, no build option, no second program to build. A correctly
// rounded float division, which the reference's double quotient rounded to float equals.
LUZ_INLINE float coverage(uint eye_hits, int n) { return (float)eye_hits / (float)(n * n); }

// The pixel sampling mode: the build option's, a constant the compiler folds, except in the
// universal kernel (LUZ_SAMPLING_ANY), which serves every scene and reads the scene's.
LUZ_INLINE bool sampling_is(const LuzGlobals* g, int mode) {
    return LUZ_SAMPLING == LUZ_SAMPLING_ANY ? g->sampling == mode : LUZ_SAMPLING == mode;
}

// The film is written once here and read only by the host: a non-temporal store does not read
// each cache line in before writing it (measured: 2.5–4 % of the kernel time of a 1400² tetra_s6
// render, whose eye rays mostly miss). Compilers without the builtin store plainly.
#if defined(__has_builtin)
#if __has_builtin(__builtin_nontemporal_store)
#define LUZ_FILM_STORE(at, v) __builtin_nontemporal_store((v), (at))
#endif
#endif
#ifndef LUZ_FILM_STORE
#define LUZ_FILM_STORE(at, v) (*(at) = (v))
#endif

#if !LUZ_PACKETS
// One work-item per sample position of the tile [x0, x_end) × [y0, y_end): a pixel (Centre,
// Stratified: its N×N samples averaged here) or a pixel corner (SpdCorners: the film then holds
// (width+1)×(height+1) corners, averaged by luz_resolve_corners). Each sample's ray counts go to
// the tile's block of `counts` starting at counts_offset (store_counts).
__kernel void luz_render(LUZ_SCENE_ARGS LUZ_KERNEL_PARAMS(LUZ_RENDER_ARGS)) {
    (void)per_sample_counts;  // a work-item is one sample here: its record is the sample's
    const int x = x0 + (int)get_global_id(0);
    const int y = y0 + (int)get_global_id(1);
    if (x >= x_end || y >= y_end) return;
    LUZ_SCENE_INIT(s);
    RayCounters c = {0, 0, 0, 0, 0};
    uint bad = 0;
    // Stratified: n×n samples at ((i + ½)/n, (j + ½)/n), averaged; centre: one at (½, ½); SPD
    // corners: one at (0, 0). One call site of the tracer: the universal kernel, which cannot fold
    // the mode away, would otherwise inline it three times and take five times as long to compile.
    const bool stratified = sampling_is(&s.g, LUZ_SAMPLING_STRATIFIED);
    const int n = stratified ? s.g.samples_per_axis : 1;
    const real inv = 1.0f / (real)n;
    const real at = sampling_is(&s.g, LUZ_SAMPLING_CORNERS) ? 0.0f : 0.5f;
    real3 colour = make_real3_s(0.0f);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const Ray r = camera_ray(&s.g, (real)x + ((real)i + at) * inv, (real)y + ((real)j + at) * inv, x, y);
            const real3 sample = finite_or_black(trace_eye_ray(&s, &r, &c), &bad);
            colour = stratified ? colour + sample : sample;
        }
    }
    if (stratified) colour *= inv * inv;
    LUZ_FILM_STORE(&film[y * film_width + x], (float4)(F3(colour), coverage(c.eye_hit, n)));
    store_counts(counts + counts_offset, (x_end - x0) * (y_end - y0), (y - y0) * (x_end - x0) + (x - x0), &c, bad);
}

#else   // LUZ_PACKETS

// The lanes of the 4×4 block at (bx, by) inside the tile's [x0, x_end) × [y0, y_end), as bits.
LUZ_INLINE int block_lanes(int bx, int by, int x_end, int y_end) {
    int lanes = 0;
    for (int l = 0; l < LUZ_LANES; ++l)
        if (bx + (l & 3) < x_end && by + (l >> 2) < y_end) lanes |= 1 << l;
    return lanes;
}

// The block's n×n samples per pixel at sub-pixel offsets ((i + at)/n, (j + at)/n), traced as
// packets: colour[l] their sum (stratified) or the one sample, NaN and Inf samples black and
// counted in bad[l].
LUZ_INLINE void trace_block(const SceneData* s, int bx, int by, int lanes, int n, real at, bool stratified,
                            real3* colour, RayCounters* c, uint* bad) {
    const real inv = 1.0f / (real)n;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            Ray eyes[LUZ_LANES];
            camera_packet(&s->g, bx, by, ((real)i + at) * inv, ((real)j + at) * inv, eyes);
            real3 sample[LUZ_LANES];
            trace_eye_packet(s, eyes, lanes, sample, c);
            for (int l = 0; l < LUZ_LANES; ++l) {
                if (!(lanes & (1 << l))) continue;
                const real3 v = finite_or_black(sample[l], &bad[l]);
                colour[l] = stratified ? colour[l] + v : v;
            }
        }
    }
}

// Adds lane counts c (and bad) to the work-item's record.
LUZ_INLINE void add_lane_counts(RayCounters* item, uint* item_bad, const RayCounters* c, uint bad) {
    item->eye += c->eye;
    item->eye_hit += c->eye_hit;
    item->shadow += c->shadow;
    item->reflected += c->reflected;
    item->refracted += c->refracted;
    *item_bad += bad;
}

// One work-item per 4×4 block of sample positions of the tile [x0, x_end) × [y0, y_end) (CPU
// devices, KernelConfig::packets): its 16 samples are traced together (stages/packet_trace.h),
// sample i of each pixel at a time, and averaged as luz_render above averages them, so that the
// film and each sample's ray counts are the per-pixel kernel's bit for bit. The counts go out
// per sample when per_sample_counts is set (the tests' sample regions), else as one record per
// work-item.
__kernel void luz_render(LUZ_SCENE_ARGS LUZ_KERNEL_PARAMS(LUZ_RENDER_ARGS)) {
    const int bx = x0 + 4 * (int)get_global_id(0);
    const int by = y0 + 4 * (int)get_global_id(1);
    if (bx >= x_end || by >= y_end) return;
    LUZ_SCENE_INIT(s);
    const int lanes = block_lanes(bx, by, x_end, y_end);
    RayCounters c[LUZ_LANES];
    uint bad[LUZ_LANES];
    real3 colour[LUZ_LANES];
    for (int l = 0; l < LUZ_LANES; ++l) {
        c[l].eye = c[l].eye_hit = c[l].shadow = c[l].reflected = c[l].refracted = 0;
        bad[l] = 0;
        colour[l] = make_real3_s(0.0f);
    }
    const bool stratified = sampling_is(&s.g, LUZ_SAMPLING_STRATIFIED);
    const int n = stratified ? s.g.samples_per_axis : 1;
    const real inv = 1.0f / (real)n;
    trace_block(&s, bx, by, lanes, n, sampling_is(&s.g, LUZ_SAMPLING_CORNERS) ? 0.0f : 0.5f, stratified, colour, c,
                bad);
    const int tile_width = x_end - x0, tile_samples = tile_width * (y_end - y0);
    RayCounters item = {0, 0, 0, 0, 0};
    uint item_bad = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        const int x = bx + (l & 3), y = by + (l >> 2);
        const real3 v = stratified ? colour[l] * (inv * inv) : colour[l];
        LUZ_FILM_STORE(&film[y * film_width + x], (float4)(F3(v), coverage(c[l].eye_hit, n)));
        if (per_sample_counts)
            store_counts(counts + counts_offset, tile_samples, (y - y0) * tile_width + (x - x0), &c[l], bad[l]);
        else
            add_lane_counts(&item, &item_bad, &c[l], bad[l]);
    }
    // One record per work-item (its 16 samples summed) unless the caller wants each sample's:
    // the renderer only sums them, and 96 scattered stores an item cost 9 % of a primary-ray
    // render.
    if (!per_sample_counts) {
        const int items_x = (tile_width + 3) / 4, items = items_x * ((y_end - y0 + 3) / 4);
        store_counts(counts + counts_offset, items, (int)get_global_id(1) * items_x + (int)get_global_id(0), &item,
                     item_bad);
    }
}
#endif  // LUZ_PACKETS

// SpdCorners: pixel (x, y) is the mean of corners (x, y), (x+1, y), (x, y+1), (x+1, y+1).
__kernel void luz_resolve_corners(__global const float4* corners, int width, int height, __global float4* film) {
    const int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= width || y >= height) return;
    const int cw = width + 1;
    const float4 sum =
        corners[y * cw + x] + corners[y * cw + x + 1] + corners[(y + 1) * cw + x] + corners[(y + 1) * cw + x + 1];
    film[y * width + x] = sum * 0.25f;
}

// ---- Stage kernels -------------------------------------------------------------------------
// Compiled out of the programs that only render (`luz render`, `luz verify`): the stages and the
// layout probe would triple the program PoCL compiles on a cold cache and parses on a warm one.
#if !LUZ_RENDER_ONLY

// Camera rays through the image-plane points `points` (pixel units; z, w = pixel address).
__kernel void luz_stage_generate(__constant LuzGlobals* globals LUZ_KERNEL_PARAMS(LUZ_GENERATE_ARGS)) {
    const int i = (int)get_global_id(0);
    if (i >= count) return;
    const LuzGlobals g = *globals;
    const real4 p = R4(points[i]);
    const Ray r = camera_ray(&g, p.x, p.y, (int)p.z, (int)p.w);
    rays[i].origin = (float4)(F3(r.o), (float)r.tmin);
    rays[i].direction = (float4)(F3(r.d), (float)r.tmax);
}

LUZ_INLINE Ray ray_from_record(__global const LuzRay* rec, int px, int py) {
    Ray r;
    r.o = R3(rec->origin.xyz);
    r.d = R3(rec->direction.xyz);
    r.tmin = rec->origin.w;
    r.tmax = rec->direction.w;
    r.px = px;
    r.py = py;
    ray_leaves_nothing(&r);
    return r;
}

// Closest hit of each ray (the mask pattern uses pixel (0, 0) unless `pixels` is given).
__kernel void luz_stage_closest(LUZ_SCENE_ARGS LUZ_KERNEL_PARAMS(LUZ_CLOSEST_ARGS)) {
    const int i = (int)get_global_id(0);
    if (i >= count) return;
    LUZ_SCENE_INIT(s);
    const int2 px = pixels ? pixels[i] : (int2)(0, 0);
    const Ray r = ray_from_record(&rays[i], px.x, px.y);
    Hit h;
    intersect_closest(&s, &r, LUZ_HAS_MASK, &h);
    hits[i].t = (float)h.t;
    hits[i].u = (float)h.u;
    hits[i].v = (float)h.v;
    hits[i].prim = h.prim;
}

// Whether anything blocks each ray (1) or not (0).
__kernel void luz_stage_any(LUZ_SCENE_ARGS LUZ_KERNEL_PARAMS(LUZ_ANY_ARGS)) {
    const int i = (int)get_global_id(0);
    if (i >= count) return;
    LUZ_SCENE_INIT(s);
    const int2 px = pixels ? pixels[i] : (int2)(0, 0);
    const Ray r = ray_from_record(&rays[i], px.x, px.y);
    Hit h;
    occluded[i] = intersect_any(&s, &r, LUZ_HAS_MASK, &h) ? 1 : 0;
}

// Local shading (ambient + lights with their shadow rays, no secondary rays) of given hits.
__kernel void luz_stage_shade(LUZ_SCENE_ARGS LUZ_KERNEL_PARAMS(LUZ_SHADE_ARGS)) {
    const int i = (int)get_global_id(0);
    if (i >= count) return;
    LUZ_SCENE_INIT(s);
    const int2 px = pixels ? pixels[i] : (int2)(0, 0);
    const Ray r = ray_from_record(&rays[i], px.x, px.y);
    Hit h;
    h.t = hits[i].t;
    h.u = hits[i].u;
    h.v = hits[i].v;
    h.prim = hits[i].prim;
    set_hit_instance(&h, -1);  // LuzHit carries no instance: the stage kernels shade world geometry
    if (h.prim == LUZ_NO_HIT) {
        colours[i] = (float4)(s.g.background.xyz, 0.0f);
        return;
    }
    const Surface sf = surface_at(&s, &r, &h);
    RayCounters counts = {0, 0, 0, 0, 0};
    colours[i] = (float4)(F3(shade_local(&s, &sf, &r, &counts.shadow)), 0.0f);
    add_counts(counters, &counts, 0);
}

// The device's view of the shared layouts, in the order of LUZ_LAYOUTS (kernels/shared/types.h):
// EngineDevice.DeviceSeesTheHostLayouts compares it with the host's numbers.
#define LUZ_PROBE_SIZE(type, bytes) out[k++] = (int)sizeof(type);
#define LUZ_PROBE_FIELD(type, field, bytes) out[k++] = (int)(size_t) & (((type*)0)->field);
__kernel void luz_layout_probe(__global int* out) {
    if (get_global_id(0) != 0) return;
    int k = 0;
    LUZ_LAYOUTS(LUZ_PROBE_SIZE, LUZ_PROBE_FIELD)
    out[k++] = -1;  // end marker
}

#endif  // !LUZ_RENDER_ONLY
