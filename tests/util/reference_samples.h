// The double reference rendered work-item by work-item, as luz_render's grid is laid out (a
// pixel, or a corner under SpdCorners): the image that ref::Renderer::render() makes, and each
// work-item's ray counts, so that the kernels' per-sample counts can be compared one by one.
#pragma once

#include "reference/reference.h"

#include <cstdint>
#include <vector>

namespace luz::test {

struct SampleCounts {
    std::uint32_t eye = 0, eye_hit = 0, shadow = 0, reflected = 0, refracted = 0, invalid = 0;
    bool operator==(const SampleCounts&) const = default;
};

struct ReferenceSamples {
    int width = 0, height = 0;         // of the work-item grid
    std::vector<SampleCounts> counts;  // row-major over the grid
    Image image;                       // what render() returns
    ref::RayCounts totals;
    const SampleCounts& at(int x, int y) const {
        return counts[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    }
};

// threads = 0: one per core.
ReferenceSamples render_reference_samples(const ref::Renderer<double>& r, int threads = 0);

}  // namespace luz::test
