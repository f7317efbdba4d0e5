// The validations a benchmark passes before it is timed ("a wrong kernel fails the benchmark
// instead of reporting a speed"). They are sanity gates, not the cross-check suite: loose
// enough for float against double on silhouettes, tight enough that a broken traversal, a wrong
// primitive order, a lost shadow ray or a missing ray kind fails.
#pragma once

#include "image/image.h"
#include "render/renderer.h"
#include "support/shadow_rays.h"

#include <optional>
#include <string>
#include <vector>

namespace luz::bench {

struct Check {
    bool ok = true;
    std::string what;  // one line: what was compared and what came out
};

// A closest hit in scene order: kind (LUZ_KIND_*, -1 for a miss), index in its kind's scene
// array (triangles over Scene::meshes flattened), distance.
struct SceneHit {
    int kind = -1;
    int index = -1;
    float t = 0.0f;
};

SceneHit from_luz(const LuzHit& h, const DeviceScene& ds);
SceneHit from_reference(const std::optional<ref::Hit<double>>& h);

// Stated bounds: hit/miss and primitive disagree on at most 0.1 % of the rays each, and at least
// 99.9 % of the hits that agree have |t − t_ref| <= 1e-3·t_ref.
Check check_hits(const std::vector<SceneHit>& got, const std::vector<SceneHit>& reference);

// Occlusion answers: at most 0.1 % disagree.
Check check_occlusion(const std::vector<int>& got, const std::vector<int>& reference);

// Ray counts of two engines on the same rays: each kind within 0.2 % (+8 rays of slack for tiny
// test images), and the same kinds present. `label` names the comparison.
Check check_counts(const RayCounts& got, const RayCounts& expected, const std::string& label);

// Local colours (shade stage) against the reference's on the hits both agree on: at least 99.5 %
// within 1e-3 (largest channel; shadow rays that flip at terminators make the rest).
Check check_colours(const std::vector<float4>& got, const std::vector<float4>& reference,
                    const std::vector<char>& comparable);

// Images: PSNR >= min_psnr and no non-finite pixel.
Check check_image(const Image& got, const Image& reference, double min_psnr, const std::string& label);

RayCounts to_counts(const ref::RayCounts& c);
std::string describe(const RayCounts& c);

}  // namespace luz::bench
