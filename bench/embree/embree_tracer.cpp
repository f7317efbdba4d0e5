#include "embree/embree_tracer.h"

#include "embree/embree_render.h"
#include "embree/embree_scene.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace luz::bench {

namespace {

int thread_count(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Runs fn(job, counts) for job in [0, jobs) on `threads` threads, each with its own counters.
template <class Fn>
void parallel_jobs(std::size_t jobs, int threads, RayCounts* total, Fn&& fn) {
    const int n = std::max(1, std::min<int>(thread_count(threads), static_cast<int>(std::max<std::size_t>(jobs, 1))));
    std::vector<RayCounts> per(static_cast<std::size_t>(n));
    std::atomic<std::size_t> next{0};
    auto work = [&](RayCounts* mine) {
        for (std::size_t j = next++; j < jobs; j = next++) fn(j, *mine);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work, &per[static_cast<std::size_t>(t)]);
    work(&per[0]);
    for (std::thread& t : pool) t.join();
    if (total) {
        *total = RayCounts{};
        for (const RayCounts& c : per) {
            total->eye += c.eye;
            total->eye_hit += c.eye_hit;
            total->shadow += c.shadow;
            total->reflected += c.reflected;
            total->refracted += c.refracted;
        }
    }
}

// Tiles of 16×16 sample positions: many per core (load balance), each a few packets wide.
constexpr int kTile = 16;
// Ray lists are cut into chunks of this many rays per job.
constexpr std::size_t kChunk = 4096;

SceneHit to_scene_hit(const embree::THit& h) {
    SceneHit s;
    if (h.kind < 0) return s;
    s.kind = h.kind;  // geomID = LUZ_KIND_*; primIDs are scene order
    s.index = h.index;
    s.t = h.t;
    return s;
}

}  // namespace

EmbreeTracer::EmbreeTracer(const Scene& scene, bool robust, bool high_quality) : camera_(scene.camera) {
    embree::BuiltWorld built = embree::build_world(scene, robust, high_quality);
    world_ = std::move(built.world);
    memory_ = std::move(built.memory);
    build_seconds_ = built.build_seconds;
    memory_bytes_ = static_cast<std::size_t>(std::max<long long>(0, memory_->load()));
}

EmbreeTracer::~EmbreeTracer() {
    if (world_) embree::release_world(*world_);
}

std::size_t EmbreeTracer::primitives() const {
    return world_->spheres.size() + world_->triangles.size() + world_->cones.size() + world_->planes.size();
}

Image EmbreeTracer::render(TraceMode mode, int packet, int threads, RayCounts* counts) {
    embree::Film film;
    film.camera = &camera_;
    film.grid = sample_grid(camera_);
    const std::size_t rays = static_cast<std::size_t>(film.grid.width) * film.grid.height * film.grid.per_sample;
    std::vector<float4> colours;
    if (mode == TraceMode::Primary) {
        hits_.resize(rays);
        film.hits = hits_.data();
    } else {
        colours.assign(rays, make_float4(0, 0, 0, 0));
        film.colours = colours.data();
    }
    const int tiles_x = (film.grid.width + kTile - 1) / kTile, tiles_y = (film.grid.height + kTile - 1) / kTile;
    parallel_jobs(static_cast<std::size_t>(tiles_x) * tiles_y, threads, counts, [&](std::size_t j, RayCounts& c) {
        const int tx = static_cast<int>(j % static_cast<std::size_t>(tiles_x)),
                  ty = static_cast<int>(j / static_cast<std::size_t>(tiles_x));
        const embree::Tile tile{tx * kTile, ty * kTile, std::min((tx + 1) * kTile, film.grid.width),
                                std::min((ty + 1) * kTile, film.grid.height)};
        if (packet <= 1)
            embree::trace_tile_single(*world_, mode, film, tile, c);
        else
            embree::trace_tile_packets(*world_, mode, packet, film, tile, c);
    });
    if (mode == TraceMode::Primary) return Image(camera_.width, camera_.height);
    return resolve_samples(camera_, colours);
}

void EmbreeTracer::closest(const std::vector<LuzRay>& rays, int packet, int threads) {
    hits_.resize(rays.size());
    parallel_jobs((rays.size() + kChunk - 1) / kChunk, threads, nullptr, [&](std::size_t j, RayCounts&) {
        const std::size_t first = j * kChunk, n = std::min(kChunk, rays.size() - first);
        if (packet <= 1)
            embree::closest_single(*world_, rays.data() + first, n, hits_.data() + first);
        else
            embree::closest_packets(*world_, packet, rays.data() + first, n, hits_.data() + first);
    });
}

std::vector<SceneHit> EmbreeTracer::last_hits() const {
    std::vector<SceneHit> out(hits_.size());
    for (std::size_t i = 0; i < hits_.size(); ++i) out[i] = to_scene_hit(hits_[i]);
    return out;
}

void EmbreeTracer::occluded(const std::vector<LuzRay>& rays, int packet, int threads) {
    occluded_.resize(rays.size());
    parallel_jobs((rays.size() + kChunk - 1) / kChunk, threads, nullptr, [&](std::size_t j, RayCounts&) {
        const std::size_t first = j * kChunk, n = std::min(kChunk, rays.size() - first);
        if (packet <= 1)
            embree::occluded_single(*world_, rays.data() + first, n, occluded_.data() + first);
        else
            embree::occluded_packets(*world_, packet, rays.data() + first, n, occluded_.data() + first);
    });
}

}  // namespace luz::bench
