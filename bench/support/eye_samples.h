// The eye samples of a camera (scene.h "Camera"): the image-plane points, in pixel units, that
// both engines trace, with the address of each sample (the pixel; the corner for SPD corners).
#pragma once

#include "image/image.h"
#include "scene/scene.h"
#include "shared/types.h"

#include <vector>

namespace luz::bench {

struct SampleGrid {
    int width = 0, height = 0;  // samples per row and rows: (W+1)×(H+1) corners, W×H otherwise
    int per_sample = 1;         // rays per sample position: N×N for Stratified, else 1
};

SampleGrid sample_grid(const Camera& camera);

// (sx, sy, px, py) per eye ray, sample position by sample position in row order, the N×N rays
// of a stratified pixel next to each other. What luz_stage_generate takes.
std::vector<float4> eye_points(const Camera& camera);

// The image from one colour per eye ray in eye_points() order (averaging stratified samples,
// and the four corners of each pixel for SPD corners).
Image resolve_samples(const Camera& camera, const std::vector<float4>& colours);

}  // namespace luz::bench
