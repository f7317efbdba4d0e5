// The stage kernels of kernels/luz.cl on buffers that stay on the device, so that a benchmark
// times one launch (closest hit, any hit, shade) and nothing else. Built on a KernelRenderer,
// which holds the scene's buffers and the program.
//   LuzStages st(renderer);
//   st.generate(eye_points(scene.camera));  // eye rays, on the device
//   st.closest();                           // hits of the eye rays
//   st.shade(&counts);                      // local shading of those hits, with shadow rays
#pragma once

#include "render/renderer.h"

#include <vector>

namespace luz::bench {

class LuzStages {
public:
    explicit LuzStages(const KernelRenderer& renderer);

    // Eye rays through the points (sx, sy, px, py) (eye_points()); the pixel addresses are kept
    // for the mask pattern.
    void generate(const std::vector<float4>& points);
    std::size_t eye_count() const { return eye_count_; }
    std::vector<LuzRay> eye_rays() const;

    void closest();  // hits of the eye rays; waits for the launch
    std::vector<LuzHit> hits() const;

    // Local shading of the eye rays' hits (ambient + lights with their shadow rays); waits.
    void shade(RayCounts* counts = nullptr);
    std::vector<float4> colours() const;

    // Any-hit on given rays (with their eye-sample addresses).
    void set_shadow_rays(const std::vector<LuzRay>& rays, const std::vector<int2>& pixels);
    std::size_t shadow_count() const { return shadow_count_; }
    void any();  // waits
    std::vector<int> occluded() const;

private:
    const KernelRenderer& r_;
    std::size_t eye_count_ = 0, shadow_count_ = 0;
    DeviceBuffer<LuzRay> eye_rays_, shadow_rays_;
    DeviceBuffer<int2> eye_pixels_, shadow_pixels_;
    DeviceBuffer<LuzHit> hits_;
    DeviceBuffer<float4> colours_;
    DeviceBuffer<cl_uint> counters_;
    DeviceBuffer<cl_int> occluded_;
};

// Work-group size of the stage launches: a probe on PoCL (before this repository kept its
// measurements in docs/bench.md) found sizes 8×8 to 64×1 within 7 % of each other and leaving it
// to PoCL 4–15 % slower.
inline constexpr std::size_t kStageGroup = 64;

}  // namespace luz::bench
