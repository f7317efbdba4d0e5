// Object transforms of the native format: baked into world-space geometry at load time, or kept
// as an instance's object-to-world matrix (Scene::instances).
#pragma once

#include "scene.h"

#include <glm/glm.hpp>

namespace luz {

// p' = linear·p + translate. From the parts: p' = translate + Rz·Ry·Rx·(scale ⊙ p): scale
// first, then rotations about the world X, Y and Z axes in that order (angles in degrees,
// right-handed: counter-clockwise when the axis points at the viewer), then the translation.
// Or from a 4x4 matrix (affine, invertible; the loader checks both).
class Transform {
public:
    Transform() = default;
    Transform(const dvec3& translate, const dvec3& rotate_deg, const dvec3& scale);
    explicit Transform(const glm::dmat4& matrix);  // column-major (glm): matrix[3] is the translation

    bool is_identity() const { return identity_; }
    // A similarity: rotation (or mirror) times one scale factor (spheres and cones allow only these).
    bool is_uniform() const;
    // A negative determinant: the transform mirrors, so triangle windings must be swapped to keep
    // their geometric normals on the same side of the surface as the transformed normals.
    bool mirrors() const { return glm::determinant(linear_) < 0.0; }

    // From parts, rotation·(scale ⊙ p) in that order (the rounding every scene had before matrices).
    dvec3 point(const dvec3& p) const { return translate_ + (general_ ? linear_ * p : rotation_ * (scale_ * p)); }
    dvec3 vector(const dvec3& v) const {
        return general_ ? linear_ * v : rotation_ * (scale_ * v);
    }                                    // edges, directions
    dvec3 normal(const dvec3& n) const;  // by the inverse transpose, normalised
    double length_factor() const;        // |s| of a uniform transform
    glm::dmat4 matrix() const;           // object -> world, as a 4x4

private:
    dvec3 translate_{0.0};
    dvec3 scale_{1.0};
    glm::dmat3 rotation_{1.0};
    bool general_ = false;    // from a matrix: linear_ alone
    glm::dmat3 linear_{1.0};  // rotation_·diag(scale_), or the matrix's
    glm::dmat3 normal_{1.0};  // inverse transpose of linear_
    bool identity_ = true;
};

// Bakes a transform into a mesh: positions, normals (inverse transpose) and, for mirroring
// transforms, the winding.
void transform_mesh(Mesh& mesh, const Transform& t);

}  // namespace luz
