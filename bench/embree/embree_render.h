// The two ways the Embree tracer walks a tile of eye samples: one ray at a time
// (rtcIntersect1/rtcOccluded1, the ray tree depth-first on a private stack as Luz's kernel does)
// and in packets (rtcIntersectN/rtcOccludedN, the ray tree breadth-first per tile: every
// generation of rays, then their shadow rays, in packets of N). Internal to bench/.
#pragma once

#include "embree/embree_tracer.h"
#include "embree/embree_world.h"
#include "support/eye_samples.h"

namespace luz::bench::embree {

struct Tile {
    int x0, y0, x1, y1;  // sample positions [x0, x1) × [y0, y1)
};

// What one render writes: per eye ray (eye_points() order) a colour, or for Primary a hit.
struct Film {
    const Camera* camera = nullptr;
    SampleGrid grid;
    float4* colours = nullptr;
    THit* hits = nullptr;
};

// The image-plane point of eye ray k of sample position (x, y), exactly as eye_points() makes it.
inline void sample_point(const Camera& cam, int x, int y, int k, float* sx, float* sy) {
    const float fx = static_cast<float>(x), fy = static_cast<float>(y);
    if (cam.sampling == PixelSampling::SpdCorners) {
        *sx = fx;
        *sy = fy;
    } else if (cam.sampling == PixelSampling::Centre) {
        *sx = fx + 0.5f;
        *sy = fy + 0.5f;
    } else {
        const int n = std::max(1, cam.samples_per_axis);
        *sx = fx + (static_cast<float>(k % n) + 0.5f) / static_cast<float>(n);
        *sy = fy + (static_cast<float>(k / n) + 0.5f) / static_cast<float>(n);
    }
}

inline std::size_t film_index(const SampleGrid& g, int x, int y, int k) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(x)) *
               static_cast<std::size_t>(g.per_sample) +
           static_cast<std::size_t>(k);
}

void trace_tile_single(const World& w, TraceMode mode, const Film& film, const Tile& tile, RayCounts& counts);
void trace_tile_packets(const World& w, TraceMode mode, int packet, const Film& film, const Tile& tile,
                        RayCounts& counts);

void closest_single(const World& w, const LuzRay* rays, std::size_t count, THit* out);
void occluded_single(const World& w, const LuzRay* rays, std::size_t count, int* out);
void closest_packets(const World& w, int packet, const LuzRay* rays, std::size_t count, THit* out);
void occluded_packets(const World& w, int packet, const LuzRay* rays, std::size_t count, int* out);

}  // namespace luz::bench::embree
