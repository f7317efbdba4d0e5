// A worker rank's side (render.h): its devices' loops take their tiles from rank 0, one request
// at a time, and send each finished tile back.
#include "cl/error.h"
#include "mpi/protocol.h"
#include "mpi/render.h"
#include "render/tile_loop.h"

#include <mpi.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

namespace luz::mpi {

namespace {

// Rank 0 as a TileSource. The device threads take turns at MPI (serialized): no call waits for
// anything but rank 0's immediate answer, so none holds the others up for longer than that.
class RemoteSource : public TileSource {
public:
    RemoteSource(const std::vector<Tile>& tiles, int die_after) : tiles_(tiles), die_after_(die_after) {}

    // The first exchange, before the loops start: the tile edge, and maybe a first tile.
    int hello() {
        const int edge = ask();
        return edge;
    }

    std::optional<std::size_t> take(bool wait) override {
        for (;;) {
            {
                std::lock_guard lock(mutex_);
                if (!first_.empty()) {
                    const std::size_t t = first_.front();
                    first_.pop_front();
                    return t;
                }
                if (stopped_) return std::nullopt;
            }
            {
                std::lock_guard lock(mutex_);
                ask_locked();
                if (!first_.empty()) continue;
                if (stopped_ || !wait) return std::nullopt;
            }
            // Rank 0 has none now but may get some back (a failed device): ask again soon.
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }

    void done(const TileResult& r) override {
        const Tile& t = tiles_[r.tile];
        ResultHeader h{};
        h.tile = r.tile;
        std::memcpy(h.counts, r.counts, sizeof h.counts);
        std::vector<char> bytes(sizeof h + t.samples() * sizeof(float4));
        std::memcpy(bytes.data(), &h, sizeof h);
        std::memcpy(bytes.data() + sizeof h, r.samples, t.samples() * sizeof(float4));
        std::lock_guard lock(mutex_);
        timed([&] { MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD); });
        if (++sent_ == die_after_) std::raise(SIGKILL);
    }

    void give_back(const std::vector<std::size_t>& tiles) override {
        std::vector<int> ints(tiles.begin(), tiles.end());
        std::lock_guard lock(mutex_);
        MPI_Send(ints.data(), static_cast<int>(ints.size()), MPI_INT, 0, kGiveBack, MPI_COMM_WORLD);
    }

    // Seconds the calling thread has spent in MPI calls (docs/scale-out.md: the per-tile cost).
    double mpi_seconds() {
        std::lock_guard lock(mutex_);
        return mpi_seconds_[std::this_thread::get_id()];
    }

private:
    const std::vector<Tile>& tiles_;
    const int die_after_;
    std::map<std::thread::id, double> mpi_seconds_;  // under mutex_

    // Runs an MPI call (mutex_ held) and counts its time to the calling thread.
    template <typename F>
    void timed(F&& call) {
        const auto t = std::chrono::steady_clock::now();
        call();
        mpi_seconds_[std::this_thread::get_id()] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }
    int sent_ = 0;
    std::mutex mutex_;
    std::deque<std::size_t> first_;  // a tile received but not yet handed to a device
    bool stopped_ = false;

    int ask() {
        std::lock_guard lock(mutex_);
        return ask_locked();
    }
    int ask_locked() {
        int request = 0;
        int answer[2] = {0, 0};
        timed([&] {
            MPI_Send(&request, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
            MPI_Recv(answer, 2, MPI_INT, 0, kTile, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        });
        if (answer[0] >= 0)
            first_.push_back(static_cast<std::size_t>(answer[0]));
        else if (answer[0] == kStop)
            stopped_ = true;
        return answer[1];
    }
};

std::string shares_json(const std::vector<DeviceTally>& shares) {
    nlohmann::json list = nlohmann::json::array();
    for (const DeviceTally& d : shares)
        list.push_back({{"index", d.index},
                        {"name", d.name},
                        {"host", d.host},
                        {"tiles", d.tiles},
                        {"eye", d.rays.eye},
                        {"eye_hit", d.rays.eye_hit},
                        {"shadow", d.rays.shadow},
                        {"reflected", d.rays.reflected},
                        {"refracted", d.rays.refracted},
                        {"seconds", d.seconds},
                        {"mpi_seconds", d.mpi_seconds},
                        {"failed", d.failed}});
    return list.dump();
}

// LUZ_TEST_MPI_KILL="R:N": rank R dies by SIGKILL once it has sent N tiles: how the tests kill a
// rank mid-render (nothing else reads it).
int tiles_before_death(int rank) {
    const char* v = std::getenv("LUZ_TEST_MPI_KILL");
    int r = -1, n = -1;
    if (!v || std::sscanf(v, "%d:%d", &r, &n) != 2 || r != rank) return -1;
    return n;
}

std::string what(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const std::exception& x) {
        return x.what();
    }
}

}  // namespace

void render_worker(const Session& session, const DeviceSet& set, const RenderSettings&) {
    const Camera& cam = set.prepared().scene.camera;
    const bool corners = cam.sampling == PixelSampling::SpdCorners;
    const int sw = corners ? cam.width + 1 : cam.width;
    const int sh = corners ? cam.height + 1 : cam.height;
    std::vector<Tile> tiles;
    RemoteSource source(tiles, tiles_before_death(session.rank()));
    TileLoopJob job;
    job.start = std::chrono::steady_clock::now();
    job.tile_edge = source.hello();
    tiles = cut_tiles(sw, sh, job.tile_edge);  // before any device reads it
    job.tiles = &tiles;
    job.film_width = sw;
    job.read_samples = true;

    const std::vector<const KernelRenderer*> devices = set.devices();
    std::vector<DeviceBuffer<float4>> films;
    for (const KernelRenderer* d : devices)
        films.push_back(create_buffer<float4>(d->context(), "film", CL_MEM_READ_WRITE, static_cast<std::size_t>(sw) * sh));
    std::vector<TileLoopOutcome> outcomes(devices.size());
    std::vector<std::exception_ptr> fatal(devices.size());
    std::vector<double> mpi_seconds(devices.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < devices.size(); ++i)
        threads.emplace_back([&, i] {
            try {
                outcomes[i] = run_tile_loop(*devices[i], films[i], source, job);
                mpi_seconds[i] = source.mpi_seconds();
            } catch (...) {
                fatal[i] = std::current_exception();
            }
        });
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& e : fatal)
        if (e) session.fail(what(e));
    std::vector<DeviceTally> shares;
    bool any_left = false;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        DeviceTally t;
        t.index = devices[i]->context().device_info().index;
        t.name = devices[i]->context().device_info().name;
        t.host = session.host();
        t.tiles = outcomes[i].tiles;
        t.rays = ray_counts(outcomes[i].counts);
        t.seconds = outcomes[i].seconds;
        t.mpi_seconds = mpi_seconds[i];
        t.failed = outcomes[i].failure != nullptr;
        any_left = any_left || !t.failed;
        shares.push_back(t);
    }
    if (!any_left) session.fail("every device failed; the last: " + what(outcomes.back().failure));
    const std::string text = shares_json(shares);
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kFinished, MPI_COMM_WORLD);
}

}  // namespace luz::mpi
