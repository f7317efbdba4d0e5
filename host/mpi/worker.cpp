// A worker rank's side (render.h): its devices' loops take their tiles from rank 0, one request
// at a time, and send each finished tile back.
#include "cl/error.h"
#include "mpi/protocol.h"
#include "mpi/render.h"
#include "render/tile_loop.h"
#include "util/error.h"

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

// A blocking MPI wait spins a core in OpenMPI: with ranks beside each other on a machine, that
// core is a device's. Test and nap instead (rank 0 answers within a fraction of a millisecond,
// while this rank's other tiles are in flight).
void wait_napping(MPI_Request& request) {
    for (int done = 0;;) {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
}

// Rank 0 as a TileSource. A few tiles are kept at hand, asked for before they run out, and
// results go out without waiting for rank 0 to take them: the device threads never wait for a
// round trip to rank 0 while they have work (rank 0's coordinator shares its cores with rank 0's
// devices and may answer late). The device threads take turns at MPI (serialized).
class RemoteSource : public TileSource {
public:
    // want: tiles to keep at hand (a few per device).
    RemoteSource(const std::vector<Tile>& tiles, int die_after, int want)
        : tiles_(tiles), die_after_(die_after), want_(want), reply_(2 + static_cast<std::size_t>(want)) {}

    // The first exchange, before the loops start: the tile edge, and the first tiles. (Not in
    // mpi_seconds: it waits for rank 0 to have prepared its own devices.)
    int hello() {
        std::lock_guard lock(mutex_);
        ask_locked();
        wait_napping(reply_request_);
        asking_ = false;
        mpi_seconds_.clear();
        take_reply_locked();
        return reply_[0];
    }

    std::optional<std::size_t> take(bool wait) override {
        for (;;) {
            {
                std::lock_guard lock(mutex_);
                progress_locked();
                if (!at_hand_.empty()) {
                    const std::size_t t = at_hand_.front();
                    at_hand_.pop_front();
                    ask_if_low_locked();
                    return t;
                }
                if (stopped_) return std::nullopt;
                ask_if_low_locked();
                if (!wait) return std::nullopt;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(50));
        }
    }

    void done(const TileResult& r) override {
        const Tile& t = tiles_[r.tile];
        ResultHeader h{};
        h.tile = r.tile;
        std::memcpy(h.counts, r.counts, sizeof h.counts);
        Sending out;
        out.bytes.resize(sizeof h + t.samples() * sizeof(float4));
        std::memcpy(out.bytes.data(), &h, sizeof h);
        std::memcpy(out.bytes.data() + sizeof h, r.samples, t.samples() * sizeof(float4));
        std::lock_guard lock(mutex_);
        sending_.push_back(std::move(out));
        Sending& s = sending_.back();
        timed([&] {
            MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD,
                      &s.request);
        });
        progress_locked();
        // A bound on what waits to go out (memory: 64 KiB a 64×64 tile).
        while (sending_.size() > kMaxSending) {
            timed([&] { wait_napping(sending_.front().request); });
            sending_.pop_front();
        }
        if (++sent_ == die_after_) {
            timed([&] { wait_napping(sending_.back().request); });
            std::raise(SIGKILL);
        }
    }

    void give_back(const std::vector<std::size_t>& tiles) override {
        std::vector<int> ints(tiles.begin(), tiles.end());
        std::lock_guard lock(mutex_);
        MPI_Send(ints.data(), static_cast<int>(ints.size()), MPI_INT, 0, kGiveBack, MPI_COMM_WORLD);
    }

    // Every result out (before the rank reports it is finished).
    void flush() {
        std::lock_guard lock(mutex_);
        for (Sending& s : sending_) timed([&] { wait_napping(s.request); });
        sending_.clear();
    }

    // Seconds the calling thread has spent in MPI calls (docs/scale-out.md: the per-tile cost).
    double mpi_seconds() {
        std::lock_guard lock(mutex_);
        return mpi_seconds_[std::this_thread::get_id()];
    }

private:
    static constexpr std::size_t kMaxSending = 16;
    struct Sending {
        std::vector<char> bytes;
        MPI_Request request = MPI_REQUEST_NULL;
    };

    const std::vector<Tile>& tiles_;
    const int die_after_;
    const int want_;
    std::mutex mutex_;  // everything below, and every MPI call
    std::deque<std::size_t> at_hand_;
    std::deque<Sending> sending_;
    std::vector<int> reply_;  // rank 0's answer: the edge, then a count (or kStop), then the tiles
    MPI_Request reply_request_ = MPI_REQUEST_NULL;
    bool asking_ = false;
    bool stopped_ = false;
    std::chrono::steady_clock::time_point quiet_until_;  // after an empty answer, ask again later
    int sent_ = 0;
    std::map<std::thread::id, double> mpi_seconds_;

    // Runs an MPI call (mutex_ held) and counts its time to the calling thread.
    template <typename F>
    void timed(F&& call) {
        const auto t = std::chrono::steady_clock::now();
        call();
        mpi_seconds_[std::this_thread::get_id()] +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }

    void ask_locked() {
        int request = want_ - static_cast<int>(at_hand_.size());
        timed([&] {
            MPI_Send(&request, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);  // 4 bytes: sent at once
            MPI_Irecv(reply_.data(), static_cast<int>(reply_.size()), MPI_INT, 0, kTile, MPI_COMM_WORLD,
                      &reply_request_);
        });
        asking_ = true;
    }

    void ask_if_low_locked() {
        if (asking_ || stopped_ || static_cast<int>(at_hand_.size()) * 2 > want_) return;
        if (std::chrono::steady_clock::now() < quiet_until_) return;
        ask_locked();
    }

    void take_reply_locked() {
        const int count = reply_[1];
        if (count == kStop) {
            stopped_ = true;
        } else {
            for (int i = 0; i < count; ++i) at_hand_.push_back(static_cast<std::size_t>(reply_[2 + i]));
            // None now: rank 0 may get some back (a failed device); ask again in 2 ms.
            if (count == 0) quiet_until_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
        }
    }

    // An answer come in, results gone out.
    void progress_locked() {
        if (asking_) {
            int done = 0;
            timed([&] { MPI_Test(&reply_request_, &done, MPI_STATUS_IGNORE); });
            if (done) {
                asking_ = false;
                take_reply_locked();
            }
        }
        while (!sending_.empty()) {
            int done = 0;
            timed([&] { MPI_Test(&sending_.front().request, &done, MPI_STATUS_IGNORE); });
            if (!done) break;
            sending_.pop_front();
        }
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

// LUZ_TEST_MPI_KILL="R:N": rank R dies by SIGKILL once it has sent N tiles, or, when the other
// ranks finished the frame before it sent that many (it was still loading its kernels), just
// before it reports: how the tests kill a rank mid-job (nothing else reads it), whatever the
// ranks' relative speed.
int tiles_before_death(int rank) {
    const char* v = std::getenv("LUZ_TEST_MPI_KILL");
    int r = -1, n = -1;
    if (!v || std::sscanf(v, "%d:%d", &r, &n) != 2 || r != rank) return -1;
    return n;
}

}  // namespace

namespace {

struct DeviceRuns {
    std::vector<TileLoopOutcome> outcomes;
    std::vector<double> mpi_seconds;
};

// Each device's tile loop on a thread of its own, over one film per device; an error other
// than a device's OpenCL failure (which its outcome carries) ends the job for every rank.
DeviceRuns run_devices(const Session& session, const std::vector<const KernelRenderer*>& devices, RemoteSource& source,
                       const TileLoopJob& job, int sw, int sh) {
    std::vector<DeviceBuffer<float4>> films;
    for (const KernelRenderer* d : devices)
        films.push_back(
            create_buffer<float4>(d->context(), "film", CL_MEM_READ_WRITE, static_cast<std::size_t>(sw) * sh));
    DeviceRuns runs{std::vector<TileLoopOutcome>(devices.size()), std::vector<double>(devices.size())};
    std::vector<std::exception_ptr> fatal(devices.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < devices.size(); ++i)
        threads.emplace_back([&, i] {
            try {
                runs.outcomes[i] = run_tile_loop(*devices[i], films[i], source, job);
                runs.mpi_seconds[i] = source.mpi_seconds();
            } catch (...) {
                fatal[i] = std::current_exception();
            }
        });
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& e : fatal)
        if (e) session.fail(exception_message(e));
    return runs;
}

// What this rank's devices did, for rank 0's stats; the job fails when none of them is left.
std::vector<DeviceTally> device_shares(const Session& session, const std::vector<const KernelRenderer*>& devices,
                                       const DeviceRuns& runs) {
    std::vector<DeviceTally> shares;
    bool any_left = false;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        DeviceTally t;
        t.index = devices[i]->context().device_info().index;
        t.name = devices[i]->context().device_info().name;
        t.host = session.host();
        t.tiles = runs.outcomes[i].tiles;
        t.rays = ray_counts(runs.outcomes[i].counts);
        t.seconds = runs.outcomes[i].seconds;
        t.mpi_seconds = runs.mpi_seconds[i];
        t.failed = runs.outcomes[i].failure != nullptr;
        any_left = any_left || !t.failed;
        shares.push_back(t);
    }
    if (!any_left) session.fail("every device failed; the last: " + exception_message(runs.outcomes.back().failure));
    return shares;
}

}  // namespace

void render_worker(const Session& session, const DeviceSet& set, const RenderSettings&) {
    const Camera& cam = set.prepared().camera;
    const bool corners = cam.sampling == PixelSampling::SpdCorners;
    const int sw = corners ? cam.width + 1 : cam.width;
    const int sh = corners ? cam.height + 1 : cam.height;
    std::vector<Tile> tiles;
    RemoteSource source(tiles, tiles_before_death(session.rank()), 4 * static_cast<int>(set.size()));
    TileLoopJob job;
    job.tile_edge = source.hello();
    job.start = std::chrono::steady_clock::now();                    // rank 0 has begun
    tiles = frame_tiles(cam, set.settings().region, job.tile_edge);  // rank 0's tiles; before any device reads it
    job.tiles = &tiles;
    job.film_width = sw;
    job.read_samples = true;

    const std::vector<const KernelRenderer*> devices = set.devices();
    const DeviceRuns runs = run_devices(session, devices, source, job, sw, sh);
    source.flush();
    const std::string text = shares_json(device_shares(session, devices, runs));
    if (tiles_before_death(session.rank()) >= 0) std::raise(SIGKILL);  // the test's rank, still alive
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kFinished, MPI_COMM_WORLD);
}

}  // namespace luz::mpi
