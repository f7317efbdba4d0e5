#include "util/reference_samples.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace luz::test {

namespace {

bool finite(const Color& c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

// One eye sample as render.cpp's trace_eye does it: counted, and black when not finite.
Color eye_sample(const ref::Renderer<double>& r, double sx, double sy, int px, int py, ref::RayCounts& c) {
    ++c.eye;
    Color colour = r.trace(r.camera_ray(sx, sy), 1, Color(1.0), px, py, &c);
    if (!finite(colour)) {
        ++c.invalid;
        colour = Color(0.0);
    }
    return colour;
}

SampleCounts narrow(const ref::RayCounts& c) {
    return {static_cast<std::uint32_t>(c.eye),       static_cast<std::uint32_t>(c.eye_hit),
            static_cast<std::uint32_t>(c.shadow),    static_cast<std::uint32_t>(c.reflected),
            static_cast<std::uint32_t>(c.refracted), static_cast<std::uint32_t>(c.invalid)};
}

}  // namespace

ReferenceSamples render_reference_samples(const ref::Renderer<double>& r, int threads) {
    const Camera& cam = r.scene().camera;
    const bool corners = cam.sampling == PixelSampling::SpdCorners;
    ReferenceSamples out;
    out.width = corners ? cam.width + 1 : cam.width;
    out.height = corners ? cam.height + 1 : cam.height;
    out.counts.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    std::vector<Color> colours(out.counts.size());
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<ref::RayCounts> per_thread(static_cast<std::size_t>(threads));
    std::atomic<int> next{0};
    auto work = [&](ref::RayCounts* mine) {
        for (int y = next++; y < out.height; y = next++)
            for (int x = 0; x < out.width; ++x) {
                ref::RayCounts c;
                Color colour(0.0);
                if (cam.sampling == PixelSampling::Stratified) {
                    const int n = std::max(1, cam.samples_per_axis);
                    for (int j = 0; j < n; ++j)
                        for (int i = 0; i < n; ++i)
                            colour += eye_sample(r, x + (i + 0.5) / n, y + (j + 0.5) / n, x, y, c);
                    colour /= double(n * n);
                } else if (corners) {
                    colour = eye_sample(r, x, y, x, y, c);
                } else {
                    colour = eye_sample(r, x + 0.5, y + 0.5, x, y, c);
                }
                const std::size_t i =
                    static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x);
                colours[i] = colour;
                out.counts[i] = narrow(c);
                *mine += c;
            }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, &per_thread[static_cast<std::size_t>(t)]);
    work(&per_thread[0]);
    for (std::thread& t : pool) t.join();
    for (const ref::RayCounts& c : per_thread) out.totals += c;

    out.image = Image(cam.width, cam.height);
    for (int y = 0; y < cam.height; ++y)
        for (int x = 0; x < cam.width; ++x) {
            Color c;
            if (corners) {
                auto at = [&](int i, int j) {
                    return colours[static_cast<std::size_t>(j) * static_cast<std::size_t>(out.width) +
                                   static_cast<std::size_t>(i)];
                };
                c = (at(x, y) + at(x + 1, y) + at(x, y + 1) + at(x + 1, y + 1)) * 0.25;  // render.cpp's corner_mean
            } else {
                c = colours[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) +
                            static_cast<std::size_t>(x)];
            }
            float* p = out.image.pixel(x, y);
            p[0] = float(c.r);
            p[1] = float(c.g);
            p[2] = float(c.b);
        }
    return out;
}

}  // namespace luz::test
