// The tiles of one image, handed out one at a time to whoever asks first (a fast device takes
// more), and taken back when the device holding them fails, to go to the next one that asks.
//   luz::TilePool pool(tiles.size(), &cancel_flag);
//   while (auto t = pool.take(/*wait=*/true)) { render(*t); pool.done({*t, ...}); }
// Thread-safe. Tiles go out in raster order, returned ones first, so that one device renders
// the tiles in the order a single-device render always has (what Ctrl-C's partial image shows).
#pragma once

#include "render/tile_source.h"

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <vector>

namespace luz {

class TilePool : public TileSource {
public:
    // cancel: once set, nothing more is handed out (it is a signal handler's flag, so waiters
    // look at it every few milliseconds rather than being woken).
    explicit TilePool(std::size_t tiles, const std::atomic<bool>* cancel = nullptr);

    // The next tile to render. None left waiting: with wait, blocks while tiles are out with
    // others (one of them may fail and give them back); returns nothing once every tile is done
    // or the render is cancelled or stopped. Without wait, returns nothing at once.
    std::optional<std::size_t> take(bool wait) override;
    void done(const TileResult& result) override;
    // A failed device's tiles, not done: they go out again before any new one.
    void give_back(const std::vector<std::size_t>& tiles) override;
    // Nothing more is handed out, and waiters return (an error that ends the whole render).
    void stop();

    // Nothing will be handed out any more: every tile done, or the render cancelled or stopped.
    // (Tiles may still be out: they are done or lost, never handed out again.)
    bool settled() const;

    std::size_t total() const { return total_; }
    std::size_t done_count() const;
    bool cancelled() const { return cancel_ && cancel_->load(); }

private:
    const std::size_t total_;
    const std::atomic<bool>* cancel_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::size_t> returned_;
    std::size_t next_ = 0;  // tiles [next_, total_) have never gone out
    std::size_t out_ = 0;   // handed out, not yet done nor given back
    std::size_t done_ = 0;
    bool stopped_ = false;
};

}  // namespace luz
