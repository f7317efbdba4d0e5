// Pixels (scene.h, "Camera"): one eye ray through the centre, the mean of the four corners
// (SpdCorners), or the mean of N×N stratified rays. render() splits the rows between threads;
// each pixel depends on nothing else, so the image does not depend on the thread count.
#include "world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

namespace luz::ref {

namespace {

// One place for the corner average, so that render() and render_pixel() agree bit for bit.
Color corner_mean(const Color& top_left, const Color& top_right, const Color& bottom_left, const Color& bottom_right) {
    return (top_left + top_right + bottom_left + bottom_right) * 0.25;
}

bool is_finite(const Color& c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

void store(Image& image, int x, int y, const Color& c) {
    float* p = image.pixel(x, y);
    p[0] = float(c.r);
    p[1] = float(c.g);
    p[2] = float(c.b);
}

// Runs row(r, counts) for r in [0, rows) on `threads` threads, each with its own counters, then
// row_done(r) when given. Rows are handed out in order, and every row taken is finished, so the
// rows done always form a prefix [0, returned). `cancel` (optional) stops handing out rows once
// it reads true.
template <class Row>
int for_each_row(int rows, int threads, RayCounts* counts, const std::atomic<bool>* cancel,
                 const std::function<void(int)>& row_done, Row&& row) {
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::max(1, std::min(threads, rows));
    std::vector<RayCounts> per_thread(static_cast<std::size_t>(threads));
    std::atomic<int> next{0};
    auto work = [&](RayCounts* mine) {
        for (;;) {
            if (cancel && cancel->load()) return;
            const int r = next++;
            if (r >= rows) return;
            row(r, mine);
            if (row_done) row_done(r);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, &per_thread[static_cast<std::size_t>(t)]);
    work(&per_thread[0]);
    for (std::thread& t : pool) t.join();
    if (counts)
        for (const RayCounts& c : per_thread) *counts += c;
    return std::min(rows, next.load());
}

}  // namespace

template <class Real>
Color Renderer<Real>::trace_eye(double sx, double sy, int px, int py, RayCounts* counts) const {
    if (counts) ++counts->eye;
    Color c = trace(camera_ray(sx, sy), 1, Color(1.0), px, py, counts);
    if (!is_finite(c)) {  // a NaN or Inf from the scene's data: black in the film, and counted
        if (counts) ++counts->invalid;
        c = Color(0.0);
    }
    return c;
}

template <class Real>
Color Renderer<Real>::render_pixel(int x, int y, RayCounts* counts) const {
    const Camera& cam = world_->scene.camera;
    switch (cam.sampling) {
        case PixelSampling::Centre:
            return trace_eye(x + 0.5, y + 0.5, x, y, counts);
        case PixelSampling::SpdCorners:
            // Each corner is an eye sample of its own, addressed by the corner for the mask pattern.
            return corner_mean(trace_eye(x, y, x, y, counts), trace_eye(x + 1, y, x + 1, y, counts),
                               trace_eye(x, y + 1, x, y + 1, counts), trace_eye(x + 1, y + 1, x + 1, y + 1, counts));
        case PixelSampling::Stratified: {
            const int n = std::max(1, cam.samples_per_axis);
            Color sum(0.0);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) sum += trace_eye(x + (i + 0.5) / n, y + (j + 0.5) / n, x, y, counts);
            return sum / double(n * n);
        }
    }
    return Color(0.0);
}

// A pixel's coverage from the eye rays it cast and those that hit, as the kernels compute it
// (kernels/luz.cl, coverage): the double quotient rounded to float is float's own division.
static float coverage(const RayCounts& before, const RayCounts& after) {
    return float(double(after.eye_hit - before.eye_hit) / double(after.eye - before.eye));
}

template <class Real>
Image Renderer<Real>::render(RayCounts* counts, int threads, const std::atomic<bool>* cancel, bool* cancelled,
                             const std::function<void(int)>& row_done) const {
    const Camera& cam = world_->scene.camera;
    Image image(cam.width, cam.height);
    const bool alpha = world_->options.alpha;
    if (alpha) image.add_alpha();
    if (cancelled) *cancelled = false;
    if (cam.sampling != PixelSampling::SpdCorners) {
        const int done = for_each_row(cam.height, threads, counts, cancel, row_done, [&](int y, RayCounts* mine) {
            for (int x = 0; x < cam.width; ++x) {
                const RayCounts before = *mine;
                store(image, x, y, render_pixel(x, y, mine));
                if (alpha) image.alpha[static_cast<std::size_t>(y) * cam.width + x] = coverage(before, *mine);
            }
        });
        if (cancelled) *cancelled = done < cam.height;
        return image;
    }
    // SpdCorners: the (W+1)·(H+1) corners once each, then four per pixel.
    const int cw = cam.width + 1, ch = cam.height + 1;
    std::vector<Color> corners(static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch));
    std::vector<float> corner_hits(alpha ? corners.size() : 0);  // each corner's coverage, 0 or 1
    auto at = [&](int i, int j) { return static_cast<std::size_t>(j) * cw + static_cast<std::size_t>(i); };
    auto corner = [&](int i, int j) -> Color& { return corners[at(i, j)]; };
    const int done = for_each_row(ch, threads, counts, cancel, row_done, [&](int j, RayCounts* mine) {
        for (int i = 0; i < cw; ++i) {
            const RayCounts before = *mine;
            corner(i, j) = trace_eye(i, j, i, j, mine);
            if (alpha) corner_hits[at(i, j)] = coverage(before, *mine);
        }
    });
    if (cancelled) *cancelled = done < ch;
    // A pixel needs its two corner rows: the pixels below the rows done stay black.
    for (int y = 0; y < std::min(cam.height, done - 1); ++y)
        for (int x = 0; x < cam.width; ++x) {
            store(image, x, y, corner_mean(corner(x, y), corner(x + 1, y), corner(x, y + 1), corner(x + 1, y + 1)));
            if (alpha)  // as luz_resolve_corners averages the film's 4th channel (exact: sixteenths)
                image.alpha[static_cast<std::size_t>(y) * cam.width + x] =
                    (corner_hits[at(x, y)] + corner_hits[at(x + 1, y)] + corner_hits[at(x, y + 1)] +
                     corner_hits[at(x + 1, y + 1)]) *
                    0.25f;
        }
    return image;
}

template Color Renderer<float>::trace_eye(double, double, int, int, RayCounts*) const;
template Color Renderer<double>::trace_eye(double, double, int, int, RayCounts*) const;
template Color Renderer<float>::render_pixel(int, int, RayCounts*) const;
template Color Renderer<double>::render_pixel(int, int, RayCounts*) const;
template Image Renderer<float>::render(RayCounts*, int, const std::atomic<bool>*, bool*,
                                       const std::function<void(int)>&) const;
template Image Renderer<double>::render(RayCounts*, int, const std::atomic<bool>*, bool*,
                                        const std::function<void(int)>&) const;

}  // namespace luz::ref
