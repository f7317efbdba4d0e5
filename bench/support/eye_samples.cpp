#include "support/eye_samples.h"

#include <algorithm>

namespace luz::bench {

SampleGrid sample_grid(const Camera& camera) {
    SampleGrid g;
    const bool corners = camera.sampling == PixelSampling::SpdCorners;
    g.width = corners ? camera.width + 1 : camera.width;
    g.height = corners ? camera.height + 1 : camera.height;
    const int n = camera.sampling == PixelSampling::Stratified ? std::max(1, camera.samples_per_axis) : 1;
    g.per_sample = n * n;
    return g;
}

std::vector<float4> eye_points(const Camera& camera) {
    const SampleGrid g = sample_grid(camera);
    std::vector<float4> points;
    points.reserve(static_cast<std::size_t>(g.width) * g.height * g.per_sample);
    const int n = camera.sampling == PixelSampling::Stratified ? std::max(1, camera.samples_per_axis) : 1;
    for (int y = 0; y < g.height; ++y) {
        for (int x = 0; x < g.width; ++x) {
            const float fx = static_cast<float>(x), fy = static_cast<float>(y);
            switch (camera.sampling) {
                case PixelSampling::SpdCorners:
                    points.push_back(make_float4(fx, fy, fx, fy));
                    break;
                case PixelSampling::Centre:
                    points.push_back(make_float4(fx + 0.5f, fy + 0.5f, fx, fy));
                    break;
                case PixelSampling::Stratified:
                    for (int j = 0; j < n; ++j)
                        for (int i = 0; i < n; ++i)
                            points.push_back(make_float4(fx + (static_cast<float>(i) + 0.5f) / static_cast<float>(n),
                                                         fy + (static_cast<float>(j) + 0.5f) / static_cast<float>(n),
                                                         fx, fy));
                    break;
            }
        }
    }
    return points;
}

Image resolve_samples(const Camera& camera, const std::vector<float4>& colours) {
    const SampleGrid g = sample_grid(camera);
    Image image(camera.width, camera.height);
    auto sample = [&](int x, int y) {
        float4 sum = make_float4(0, 0, 0, 0);
        const std::size_t first = (static_cast<std::size_t>(y) * g.width + x) * g.per_sample;
        for (int k = 0; k < g.per_sample; ++k) {
            const float4& c = colours[first + k];
            sum.x += c.x;
            sum.y += c.y;
            sum.z += c.z;
        }
        const float inv = 1.0f / static_cast<float>(g.per_sample);
        return make_float4(sum.x * inv, sum.y * inv, sum.z * inv, 0.0f);
    };
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            float4 c;
            if (camera.sampling == PixelSampling::SpdCorners) {
                const float4 a = sample(x, y), b = sample(x + 1, y), d = sample(x, y + 1), e = sample(x + 1, y + 1);
                c = make_float4((a.x + b.x + d.x + e.x) * 0.25f, (a.y + b.y + d.y + e.y) * 0.25f,
                                (a.z + b.z + d.z + e.z) * 0.25f, 0.0f);
            } else {
                c = sample(x, y);
            }
            float* p = image.pixel(x, y);
            p[0] = c.x;
            p[1] = c.y;
            p[2] = c.z;
        }
    }
    return image;
}

}  // namespace luz::bench
