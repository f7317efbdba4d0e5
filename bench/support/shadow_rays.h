// Ray sets the stage benchmarks share with the reference: the Luz eye rays in double, their
// reference hits, and the shadow rays of those hits (one per light point with <N,L> > 0, built by
// the reference's own offset rule), so that the any-hit stage of both engines runs on rays that
// the double reference has answered.
#pragma once

#include "reference.h"
#include "shared/types.h"

#include <optional>
#include <vector>

namespace luz::bench {

// A float ray record as the reference's ray (direction normalised in double).
ref::Ray<double> to_reference_ray(const LuzRay& r);

// The reference's closest hit for every eye ray; points give the eye-sample addresses.
std::vector<std::optional<ref::Hit<double>>> reference_hits(const ref::Renderer<double>& ref,
                                                            const std::vector<LuzRay>& rays,
                                                            const std::vector<float4>& points);

struct ShadowRaySet {
    std::vector<LuzRay> rays;  // float, as the device and Embree get them
    std::vector<int2> pixels;  // eye-sample addresses (mask pattern)
};

// The shadow rays of the reference hits: origins offset off the surface to the light's side by
// the float rule of float_offset.h (as Luz and the Embree tracer offset theirs), ending just
// short of the light (at infinity for directional lights). Gouraud triangles are
// shaded at the hit here (this is a workload, not an image).
ShadowRaySet shadow_rays(const ref::Renderer<double>& ref, const std::vector<LuzRay>& eye_rays,
                         const std::vector<std::optional<ref::Hit<double>>>& hits, const std::vector<float4>& points);

}  // namespace luz::bench
