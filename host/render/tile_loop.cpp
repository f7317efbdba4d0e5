#include "render/tile_loop.h"

#include "cl/error.h"
#include "cl/launch.h"
#include "render/launch_args.h"
#include "render/launch_geometry.h"

#include <cstring>
#include <deque>

namespace luz {

namespace {

// A few tiles in flight keep the device busy while the host waits on the oldest.
constexpr std::size_t kInFlight = 4;
// Tiles go round-robin to this many in-order queues of the loop's own, so that one tile's
// kernel can start while the previous one finishes. A driver runs one queue's commands one
// after the other: PoCL's CPU device deals a launch's work-groups to its threads in chunks
// (the first half of them to the first thread), and on one queue a thread that finishes its
// chunk early waits idle for the launch's last work-group; with two queues it takes the next
// tile's work-groups meanwhile. Tiles write disjoint parts of the film and of the counts, so
// they may run in any order and at once.
constexpr std::size_t kQueues = 2;

std::size_t round_up(std::size_t v, std::size_t m) { return (v + m - 1) / m * m; }

int largest_edge(const std::vector<Tile>& tiles) {
    int edge = 1;
    for (const Tile& t : tiles) edge = std::max({edge, t.x1 - t.x0, t.y1 - t.y0});
    return edge;
}

}  // namespace

RayCounts ray_counts(const std::array<std::uint64_t, LUZ_COUNTED_KINDS>& c) {
    return RayCounts{c[LUZ_COUNT_EYE], c[LUZ_COUNT_EYE_HIT], c[LUZ_COUNT_SHADOW], c[LUZ_COUNT_REFLECTED],
                     c[LUZ_COUNT_REFRACTED]};
}

namespace {

// The ring of tiles in flight. Each slot holds one tile's ray counts, a record per work-item
// (kernels/luz.cl, store_counts: a sample's, or a packet item's 16 samples summed) and, when
// the samples come back to the host, its samples: read back behind its kernel on its in-order
// queue, so the loop needs memory for the tiles in flight only.
class TileLoop {
public:
    TileLoop(const KernelRenderer& device, const DeviceBuffer<float4>& film, TileSource& source, const TileLoopJob& job)
        : device_(device),
          ctx_(device.context()),
          film_(film),
          source_(source),
          job_(job),
          tiles_(*job.tiles),
          block_(render_block(device.program().packets)),
          group_(render_group(device.program().packets)),
          read_samples_(job.host_film || job.read_samples) {
        const std::size_t edge = static_cast<std::size_t>(largest_edge(tiles_));
        slot_size_ =
            static_cast<std::size_t>(LUZ_COUNTED_KINDS) * items(static_cast<int>(edge)) * items(static_cast<int>(edge));
        counts_ = create_buffer<cl_uint>(ctx_, "ray counts", CL_MEM_READ_WRITE, kInFlight * slot_size_);
        staging_.assign(kInFlight, std::vector<cl_uint>(slot_size_));
        samples_.assign(read_samples_ ? kInFlight : 0, std::vector<float4>(edge * edge));
        for (Queue& q : queues_) {
            cl_int err = CL_SUCCESS;
            q = Queue(clCreateCommandQueue(ctx_.context(), ctx_.device(), 0, &err));
            check(err, "clCreateCommandQueue", "tile queue");
        }
    }
    // However the loop ends, nothing of it is still running when it returns: the film may be
    // host memory that goes with it (create_written_buffer).
    ~TileLoop() { finish_queues(); }
    TileLoop(const TileLoop&) = delete;
    TileLoop& operator=(const TileLoop&) = delete;

    TileLoopOutcome run() {
        // What the context's queue holds (the scene's uploads) comes before any tile.
        ctx_.finish();
        kernel_ = device_.kernel(KernelId::Render);
        first_tile_arg_ = set_scene_args(kernel_, device_.buffers());
        try {
            while (step()) {
            }
        } catch (const ClError&) {
            out_.failure = std::current_exception();
            give_back_unfinished();
        }
        return out_;
    }

private:
    struct InFlight {
        Event read;
        std::size_t slot, tile;
    };

    std::size_t items(int samples) const { return (static_cast<std::size_t>(samples) + block_ - 1) / block_; }
    std::size_t records(const Tile& t) const { return items(t.x1 - t.x0) * items(t.y1 - t.y0); }

    // Launches the next tile while the ring has room, else finishes the oldest; false when
    // nothing is left (or the render was cancelled) and nothing is running.
    bool step() {
        if (in_flight_.size() < kInFlight) {
            // Wait for a tile only with nothing of our own to finish meanwhile.
            if (const std::optional<std::size_t> next = source_.take(in_flight_.empty())) {
                launch_tile(*next);
                return true;
            }
            if (in_flight_.empty()) return false;
        }
        finish_oldest();
        return true;
    }

    void launch_tile(std::size_t index) {
        const std::size_t slot = launched_ % kInFlight;
        cl_command_queue queue = queues_[launched_ % kQueues].get();
        ++launched_;
        in_flight_.push_back(InFlight{Event(), slot, index});
        const Tile& t = tiles_[index];
        if (device_.settings().before_tile) device_.settings().before_tile(ctx_, index);
        set_render_args(kernel_, first_tile_arg_,
                        RenderArgs{.x0 = t.x0,
                                   .y0 = t.y0,
                                   .x_end = t.x1,
                                   .y_end = t.y1,
                                   .film_width = job_.film_width,
                                   .film = film_,
                                   .counts = counts_,
                                   .counts_offset = static_cast<int>(slot * slot_size_),
                                   .per_sample_counts = 0});
        const std::size_t global[2] = {round_up(items(t.x1 - t.x0), group_), round_up(items(t.y1 - t.y0), group_)};
        const std::size_t local[2] = {group_, group_};
        launch(queue, kernel_, "luz_render", 2, global, local, nullptr);
        if (read_samples_) enqueue_read_samples(queue, t, samples_[slot].data());
        cl_event read = nullptr;
        LUZ_CL_CHECK(clEnqueueReadBuffer(queue, counts_.get(), CL_FALSE, slot * slot_size_ * sizeof(cl_uint),
                                         LUZ_COUNTED_KINDS * records(t) * sizeof(cl_uint), staging_[slot].data(), 0,
                                         nullptr, &read));
        in_flight_.back().read = Event(read);
    }

    // The tile's rectangle of the device's film into `dst`, rows packed.
    void enqueue_read_samples(cl_command_queue queue, const Tile& t, float4* dst) const {
        const std::size_t origin[3] = {static_cast<std::size_t>(t.x0) * sizeof(float4), static_cast<std::size_t>(t.y0),
                                       0};
        const std::size_t region[3] = {static_cast<std::size_t>(t.x1 - t.x0) * sizeof(float4),
                                       static_cast<std::size_t>(t.y1 - t.y0), 1};
        const std::size_t host_origin[3] = {0, 0, 0};
        LUZ_CL_CHECK(clEnqueueReadBufferRect(queue, film_.get(), CL_FALSE, origin, host_origin, region,
                                             job_.film_width * sizeof(float4), 0, region[0], 0, dst, 0, nullptr,
                                             nullptr));
    }

    void finish_oldest() {
        // The oldest tile's counts' read is the last command of that tile on its queue.
        const cl_event e = in_flight_.front().read.get();
        LUZ_CL_CHECK(clWaitForEvents(1, &e));
        const InFlight done = std::move(in_flight_.front());
        in_flight_.pop_front();
        const Tile& t = tiles_[done.tile];
        const std::array<std::uint64_t, LUZ_COUNTED_KINDS> tile_counts =
            sum_records(staging_[done.slot].data(), records(t));
        const float4* tile_samples = read_samples_ ? samples_[done.slot].data() : nullptr;
        if (job_.host_film) copy_tile_into_film(job_.host_film, job_.film_width, t, tile_samples);
        for (int kind = 0; kind < LUZ_COUNTED_KINDS; ++kind) out_.counts[kind] += tile_counts[kind];
        ++out_.tiles;
        out_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - job_.start).count();
        const TileResult result{done.tile, tile_samples, tile_counts.data()};
        source_.done(result);
        if (job_.finished) job_.finished(result);
    }

    // The records are kind-major: every work-item's count of one kind, then the next kind.
    static std::array<std::uint64_t, LUZ_COUNTED_KINDS> sum_records(const cl_uint* c, std::size_t n) {
        std::array<std::uint64_t, LUZ_COUNTED_KINDS> sum{};
        for (int kind = 0; kind < LUZ_COUNTED_KINDS; ++kind)
            for (std::size_t i = 0; i < n; ++i) sum[kind] += c[static_cast<std::size_t>(kind) * n + i];
        return sum;
    }

    // The device may still be writing into this loop's staging: let it stop first (its own
    // errors no longer matter), then its unfinished tiles go to the others.
    void give_back_unfinished() {
        finish_queues();
        std::vector<std::size_t> unfinished;
        for (const InFlight& f : in_flight_) unfinished.push_back(f.tile);
        source_.give_back(unfinished);
    }

    void finish_queues() const {
        for (const Queue& q : queues_)
            if (q.get()) clFinish(q.get());
    }

    const KernelRenderer& device_;
    const Context& ctx_;
    const DeviceBuffer<float4>& film_;
    TileSource& source_;
    const TileLoopJob& job_;
    const std::vector<Tile>& tiles_;
    const std::size_t block_;  // a work-item covers block×block samples
    const std::size_t group_;
    const bool read_samples_;
    std::size_t slot_size_ = 0;
    DeviceBuffer<cl_uint> counts_;
    std::vector<std::vector<cl_uint>> staging_;
    std::vector<std::vector<float4>> samples_;
    std::array<Queue, kQueues> queues_;
    cl_kernel kernel_ = nullptr;
    unsigned first_tile_arg_ = 0;
    std::deque<InFlight> in_flight_;
    std::size_t launched_ = 0;
    TileLoopOutcome out_;
};

}  // namespace

void copy_tile_into_film(float4* host_film, int film_width, const Tile& t, const float4* samples) {
    const std::size_t w = static_cast<std::size_t>(t.x1 - t.x0);
    for (int y = t.y0; y < t.y1; ++y)
        std::memcpy(host_film + static_cast<std::size_t>(y) * film_width + t.x0,
                    samples + static_cast<std::size_t>(y - t.y0) * w, w * sizeof(float4));
}

TileLoopOutcome run_tile_loop(const KernelRenderer& device, const DeviceBuffer<float4>& film, TileSource& source,
                              const TileLoopJob& job) {
    return TileLoop(device, film, source, job).run();
}

}  // namespace luz
