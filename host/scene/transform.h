// Object transforms of the native format, baked into world-space geometry at load time.
#pragma once

#include "scene.h"

#include <glm/glm.hpp>

namespace luz {

// p' = translate + Rz·Ry·Rx·(scale ⊙ p): scale first, then rotations about the world X, Y and Z
// axes in that order (angles in degrees, right-handed: counter-clockwise when the axis points
// at the viewer), then the translation.
class Transform {
public:
    Transform() = default;
    Transform(const dvec3& translate, const dvec3& rotate_deg, const dvec3& scale);

    bool is_identity() const { return identity_; }
    // |sx| = |sy| = |sz| (spheres and cones allow only these).
    bool is_uniform() const;
    // A negative determinant: the transform mirrors, so triangle windings must be swapped to keep
    // their geometric normals on the same side of the surface as the transformed normals.
    bool mirrors() const { return scale_.x * scale_.y * scale_.z < 0.0; }

    dvec3 point(const dvec3& p) const { return translate_ + rotation_ * (scale_ * p); }
    dvec3 vector(const dvec3& v) const { return rotation_ * (scale_ * v); }  // edges, directions
    dvec3 normal(const dvec3& n) const;  // by the inverse transpose, normalised
    double length_factor() const;        // |s| of a uniform transform

private:
    dvec3 translate_{0.0};
    dvec3 scale_{1.0};
    glm::dmat3 rotation_{1.0};
    bool identity_ = true;
};

}  // namespace luz
