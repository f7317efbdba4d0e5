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

TileLoopOutcome run_tile_loop(const KernelRenderer& device, const DeviceBuffer<float4>& film, TileSource& source,
                              const TileLoopJob& job) {
    using Clock = std::chrono::steady_clock;
    TileLoopOutcome out;
    const Context& ctx = device.context();
    const std::vector<Tile>& tiles = *job.tiles;
    const int edge = largest_edge(tiles);

    // Each slot of the ring holds one tile's ray counts, a record per work-item (kernels/luz.cl,
    // store_counts: a sample's, or a packet item's 16 samples summed) and, with a host film,
    // its samples: read back behind its kernel on the in-order queue, so the loop needs memory
    // for the tiles in flight only.
    const bool packets = device.program().packets;
    const std::size_t block = render_block(packets);  // a work-item covers block×block samples
    const std::size_t group = render_group(packets);
    const auto items = [block](int samples) { return (static_cast<std::size_t>(samples) + block - 1) / block; };
    const auto records = [&items](const Tile& t) { return items(t.x1 - t.x0) * items(t.y1 - t.y0); };
    const std::size_t slot_size = static_cast<std::size_t>(LUZ_COUNTED_KINDS) * items(edge) * items(edge);
    const std::size_t slot_samples = static_cast<std::size_t>(edge) * edge;
    DeviceBuffer<cl_uint> counts = create_buffer<cl_uint>(ctx, "ray counts", CL_MEM_READ_WRITE, kInFlight * slot_size);
    std::vector<std::vector<cl_uint>> staging(kInFlight, std::vector<cl_uint>(slot_size));
    const bool read_samples = job.host_film || job.read_samples;
    std::vector<std::vector<float4>> samples(read_samples ? kInFlight : 0, std::vector<float4>(slot_samples));

    std::array<Queue, kQueues> queues;
    for (Queue& q : queues) {
        cl_int err = CL_SUCCESS;
        q = Queue(clCreateCommandQueue(ctx.context(), ctx.device(), 0, &err));
        check(err, "clCreateCommandQueue", "tile queue");
    }
    // However the loop ends, nothing of it is still running when it returns: the film may be
    // host memory that goes with it (create_written_buffer).
    struct FinishOnExit {
        const std::array<Queue, kQueues>& queues;
        ~FinishOnExit() {
            for (const Queue& q : queues) clFinish(q.get());
        }
    } finish_on_exit{queues};
    // What the context's queue holds (the scene's uploads) comes before any tile.
    ctx.finish();

    cl_kernel k = device.kernel(KernelId::Render);
    const unsigned first_tile_arg = set_scene_args(k, device.buffers());
    struct InFlight {
        Event read;
        std::size_t slot, tile;
    };
    std::deque<InFlight> in_flight;
    std::size_t launched = 0;
    try {
        for (;;) {
            if (in_flight.size() < kInFlight) {
                // Wait for a tile only with nothing of our own to finish meanwhile.
                if (const std::optional<std::size_t> next = source.take(in_flight.empty())) {
                    in_flight.push_back(InFlight{Event(), launched++ % kInFlight, *next});
                    const Tile& t = tiles[*next];
                    const std::size_t slot = in_flight.back().slot;
                    if (device.settings().before_tile) device.settings().before_tile(ctx, *next);
                    set_render_args(k, first_tile_arg,
                                    RenderArgs{.x0 = t.x0, .y0 = t.y0, .x_end = t.x1, .y_end = t.y1,
                                               .film_width = job.film_width, .film = film, .counts = counts,
                                               .counts_offset = static_cast<int>(slot * slot_size),
                                               .per_sample_counts = 0});
                    const std::size_t global[2] = {round_up(items(t.x1 - t.x0), group), round_up(items(t.y1 - t.y0), group)};
                    const std::size_t local[2] = {group, group};
                    cl_command_queue queue = queues[(launched - 1) % kQueues].get();
                    launch(queue, k, "luz_render", 2, global, local, nullptr);
                    if (read_samples) {
                        const std::size_t origin[3] = {static_cast<std::size_t>(t.x0) * sizeof(float4), static_cast<std::size_t>(t.y0), 0};
                        const std::size_t region[3] = {static_cast<std::size_t>(t.x1 - t.x0) * sizeof(float4),
                                                       static_cast<std::size_t>(t.y1 - t.y0), 1};
                        const std::size_t host_origin[3] = {0, 0, 0};
                        LUZ_CL_CHECK(clEnqueueReadBufferRect(queue, film.get(), CL_FALSE, origin, host_origin, region, job.film_width * sizeof(float4), 0, region[0], 0,
                                                             samples[slot].data(), 0, nullptr, nullptr));
                    }
                    cl_event read = nullptr;
                    LUZ_CL_CHECK(clEnqueueReadBuffer(queue, counts.get(), CL_FALSE, slot * slot_size * sizeof(cl_uint),
                                                     LUZ_COUNTED_KINDS * records(t) * sizeof(cl_uint), staging[slot].data(), 0,
                                                     nullptr, &read));
                    in_flight.back().read = Event(read);
                    continue;
                }
                if (in_flight.empty()) break;  // nothing left, or cancelled with nothing running
            }
            // The oldest tile's counts' read is the last command of that tile on its queue.
            const cl_event e = in_flight.front().read.get();
            LUZ_CL_CHECK(clWaitForEvents(1, &e));
            const InFlight done = std::move(in_flight.front());
            in_flight.pop_front();
            const Tile& t = tiles[done.tile];
            const std::size_t n = records(t);
            std::array<std::uint64_t, LUZ_COUNTED_KINDS> tile_counts{};
            const cl_uint* c = staging[done.slot].data();
            for (int kind = 0; kind < LUZ_COUNTED_KINDS; ++kind)
                for (std::size_t i = 0; i < n; ++i) tile_counts[kind] += c[static_cast<std::size_t>(kind) * n + i];
            const float4* tile_samples = nullptr;
            if (read_samples) tile_samples = samples[done.slot].data();
            if (job.host_film) {
                const std::size_t w = static_cast<std::size_t>(t.x1 - t.x0);
                for (int y = t.y0; y < t.y1; ++y)
                    std::memcpy(job.host_film + static_cast<std::size_t>(y) * job.film_width + t.x0,
                                tile_samples + static_cast<std::size_t>(y - t.y0) * w, w * sizeof(float4));
            }
            for (int kind = 0; kind < LUZ_COUNTED_KINDS; ++kind) out.counts[kind] += tile_counts[kind];
            ++out.tiles;
            out.seconds = std::chrono::duration<double>(Clock::now() - job.start).count();
            const TileResult result{done.tile, tile_samples, tile_counts.data()};
            source.done(result);
            if (job.finished) job.finished(result);
        }
    } catch (const ClError&) {
        out.failure = std::current_exception();
        // The device may still be writing into this loop's staging: let it stop first (its own
        // errors no longer matter), then its unfinished tiles go to the others.
        for (const Queue& q : queues) clFinish(q.get());
        std::vector<std::size_t> unfinished;
        for (const InFlight& f : in_flight) unfinished.push_back(f.tile);
        source.give_back(unfinished);
    }
    return out;
}

}  // namespace luz
