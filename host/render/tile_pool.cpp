#include "render/tile_pool.h"

#include <algorithm>
#include <chrono>

namespace luz {

std::vector<Tile> cut_tiles(int x0, int y0, int x1, int y1, int edge) {
    std::vector<Tile> tiles;
    for (int y = y0; y < y1; y += edge)
        for (int x = x0; x < x1; x += edge) tiles.push_back(Tile{x, y, std::min(x + edge, x1), std::min(y + edge, y1)});
    return tiles;
}

std::vector<Tile> frame_tiles(const Camera& camera, const std::optional<PixelRegion>& region, int edge) {
    // A pixel of SpdCorners is the mean of its four corners: the region's pixels need one more
    // row and column of them.
    const int extra = camera.sampling == PixelSampling::SpdCorners ? 1 : 0;
    const PixelRegion r = region.value_or(PixelRegion{0, 0, camera.width, camera.height});
    return cut_tiles(r.x0, r.y0, r.x1 + extra, r.y1 + extra, edge);
}

TilePool::TilePool(std::size_t tiles, const std::atomic<bool>* cancel) : total_(tiles), cancel_(cancel) {}

std::optional<std::size_t> TilePool::take(bool wait) {
    std::unique_lock lock(mutex_);
    for (;;) {
        if (stopped_ || cancelled()) return std::nullopt;
        if (!returned_.empty()) {
            const std::size_t t = returned_.front();
            returned_.pop_front();
            ++out_;
            return t;
        }
        if (next_ < total_) {
            ++out_;
            return next_++;
        }
        if (!wait || out_ == 0) return std::nullopt;
        // 20 ms: Ctrl-C's flag cannot notify; a waiter only idles while the last tiles finish.
        changed_.wait_for(lock, std::chrono::milliseconds(20));
    }
}

void TilePool::done(const TileResult&) {
    {
        std::lock_guard lock(mutex_);
        --out_;
        ++done_;
    }
    changed_.notify_all();
}

void TilePool::give_back(const std::vector<std::size_t>& tiles) {
    {
        std::lock_guard lock(mutex_);
        // In front, in their order: the oldest of them goes out first.
        returned_.insert(returned_.begin(), tiles.begin(), tiles.end());
        out_ -= tiles.size();
    }
    changed_.notify_all();
}

void TilePool::stop() {
    {
        std::lock_guard lock(mutex_);
        stopped_ = true;
    }
    changed_.notify_all();
}

bool TilePool::settled() const {
    std::lock_guard lock(mutex_);
    return stopped_ || cancelled() || done_ == total_;
}

std::size_t TilePool::done_count() const {
    std::lock_guard lock(mutex_);
    return done_;
}

}  // namespace luz
