// Which samples may legitimately differ between the float kernels and the double reference
// (used by `luz verify` and the cross-check tests).
//
// A sample is *fragile* when some decision in its reference ray tree lies within the float
// kernels' error of its boundary: a ray within that distance of a silhouette or an edge (the
// hit changes), of a checker edge, a shadow boundary, a terminator (<N,L> = 0), the total
// internal reflection boundary or the cut-off. Float rounding may then take the other branch,
// and the kernels' colour and ray counts differ for a reason that is precision, not a bug.
// Every cross-check that tolerates a difference asks this probe, and tolerates it only there.
//
// The error model (docs/crosscheck.md, "The error band", derives it): the kernels' ray k of a
// sample deviates from the reference's by at most ε_k in position and α_k in direction, where
//   eye ray:    ε = u·max|eye|, α = γ(12)               (the camera formula in float)
//   a decision: ε + γ(16)·t + γ(2)·|p|                  (the intersection's own rounding across
//                                                       the ray, the scene rounded to float)
//   at a hit:   ε_p = (ε + α·t)/|cos θ| + γ(16)·t + γ(2)·|p|   (the ray's error projected on
//                                                       the surface, plus the above)
//               α_n = κ·ε_p + γ(8)·M/size               (curvature κ turns a point error into a
//                                                       normal error; the normal's own rounding)
//   mirror:     α' = α + 2α_n      refracted: α' from the derivative of Snell's law
//   spawned:    ε' = ε_p + the kernels' origin offset (4 ulps of the magnitude surface_at gives,
//                                                       kernels/geom/offset.h)
// with u = 2⁻²⁴, γ(n) = nu/(1 − nu), M the magnitude of the coordinates involved; the γ bounds
// take every rounding the worst way, which covers the neglected second-order terms. A decision is
// fragile when the reference's answer changes for a ray moved by that much (four perturbed rays,
// ±√2·bound along two axes across the ray: any boundary within the bound is crossed by one),
// or when its scalar (<N,L>, the TIR radicand, the weight against the cut-off) is within its
// propagated error of zero.
#pragma once

#include "reference/reference.h"
#include "scene/scene.h"

#include <memory>
#include <string>

namespace luz {

enum class Cause {
    None,
    Edge,            // the ray's hit changes within the band: silhouette, edge, depth tie
    Texture,         // a checker edge within the band
    Terminator,      // |<N,L>| within its error: a shadow ray cast or not
    ShadowEdge,      // a shadow ray's answer changes within the band
    ShadowEnd,       // an occluder between the kernels' shadow-ray end (d·(1 − 1e-4)) and the reference's
    Tir,             // the total internal reflection radicand within its error of 0
    Cutoff,          // an accumulated weight within its error of the cut-off
    IllConditioned,  // no decision flips, but the intersection's own float error (a cone's
                     // nearly equal roots near its apex) moves the colour visibly
};
const char* cause_name(Cause c);

struct Verdict {
    Cause cause = Cause::None;
    int depth = 0;       // of the ray where it was found (eye ray = 1)
    std::string detail;  // one line for a failure message
    bool fragile() const { return cause != Cause::None; }
};

struct ProbeOptions {
    // The kernels' spawned rays start up to their offset off the surface (their error bound per
    // kind, kernels/geom/offset.h), the reference's a few ulps: by default a ray whose answer changes
    // for an origin lifted that far is fragile. The self-intersection tests turn this off: then
    // only the lift that float precision forces is excused — the bound on the hit point's own
    // rounding, γ(8) of its magnitude, what pbrt-v4 offsets by — and what the kernels' larger
    // offset changes beyond it counts as acne or a leak.
    bool explain_kernel_offset = true;
    // The kernels compute spheres and triangles in double where the scene's features ask for it
    // (LUZ_SPHERE_FP64, LUZ_TRIANGLE_FP64: a device with cl_khr_fp64, such as PoCL's CPU device);
    // false: the float kernels' bounds, as on a device without fp64.
    bool kernel_sphere_fp64 = true;
};

class FragilityProbe {
public:
    explicit FragilityProbe(const Scene& scene, ProbeOptions options = {});
    ~FragilityProbe();

    // One eye sample through image-plane point (sx, sy), addressed (px, py) for the mask pattern;
    // max_depth 1 looks at the eye ray's own decisions only (hit and local shading).
    Verdict sample(double sx, double sy, int px, int py, int max_depth = 1 << 30) const;
    // Every eye sample of one work-item of luz_render: a pixel (Centre: its centre; Stratified:
    // its N×N samples) or a corner (SpdCorners: corner (x, y)).
    Verdict work_item(int x, int y) const;
    // Every eye sample that contributes to pixel (x, y) (SpdCorners: its four corners).
    Verdict pixel(int x, int y) const;

    const ref::Renderer<double>& reference() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace luz
