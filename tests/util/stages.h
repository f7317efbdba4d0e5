// The kernels' stage entry points (kernels/luz.cl) run over host arrays: what the cross-checks
// feed them and read back. One StageRunner per KernelRenderer; each call uploads its inputs,
// launches once and reads the results (blocking).
#pragma once

#include "render/renderer.h"
#include "shared/types.h"

#include <cstdint>
#include <vector>

namespace luz::test {

// The primitive a kernel hit names, in scene order (the reference's numbering): kernels keep
// spheres, triangles and cones in BVH leaf order, planes in scene order.
struct ScenePrim {
    int kind = -1;   // LUZ_KIND_*, -1 for a miss
    int index = -1;  // scene index (triangles: over Scene::meshes, flattened)
    bool operator==(const ScenePrim&) const = default;
};

struct ShadeResult {
    std::vector<float4> colours;
    std::uint32_t counters[LUZ_STAGE_COUNTERS] = {};  // summed over the launch
};

// What the full tracer (luz_render) gives for a rectangle of samples [x0, x1) × [y0, y1):
// each sample's colour and ray counts (kernels/luz.cl, store_counts).
struct SampleRegion {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    std::vector<float4> colours;        // row-major over the region
    std::vector<std::uint32_t> counts;  // counts[kind·samples + i], LUZ_COUNT_* kinds
    std::size_t samples() const { return static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0); }
    std::uint32_t count(int kind, int x, int y) const {
        return counts[static_cast<std::size_t>(kind) * samples() +
                      static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(x1 - x0) +
                      static_cast<std::size_t>(x - x0)];
    }
};

class StageRunner {
public:
    explicit StageRunner(const KernelRenderer& r) : r_(r) {}

    // Camera rays through image-plane points (sx, sy, px, py).
    std::vector<LuzRay> generate(const std::vector<float4>& points) const;
    // Closest hits; pixels (optional, else (0, 0)) address the mask pattern.
    std::vector<LuzHit> closest(const std::vector<LuzRay>& rays, const std::vector<int2>* pixels = nullptr) const;
    // 1 where anything blocks the ray within (tmin, tmax).
    std::vector<int> any(const std::vector<LuzRay>& rays, const std::vector<int2>* pixels = nullptr) const;
    // Local shading of given hits, with the shadow rays counted.
    ShadeResult shade(const std::vector<LuzRay>& rays, const std::vector<LuzHit>& hits,
                      const std::vector<int2>* pixels = nullptr) const;

    // luz_render over a rectangle of the sample grid (pixels, or corners for SpdCorners), in one
    // launch: the colour and the ray counts of every sample, to find where two engines differ.
    SampleRegion render_samples(int x0, int y0, int x1, int y1) const;
    int sample_width() const;  // the sample grid: width (+1 for SpdCorners)
    int sample_height() const;

    ScenePrim scene_prim(const LuzHit& h) const;
    // The kernel's prim id for a scene primitive (the inverse of scene_prim).
    int device_prim(int kind, int scene_index) const;

private:
    const KernelRenderer& r_;
    mutable std::vector<std::vector<int>> inverse_;  // scene index -> leaf index, per kind
};

}  // namespace luz::test
