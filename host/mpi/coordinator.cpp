// Rank 0's side (render.h): the other ranks' requests, results and reports, served from the
// tile pool its own devices take from.
#include "mpi/protocol.h"
#include "mpi/render.h"
#include "util/error.h"

#include <mpi.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>

namespace luz::mpi {

namespace {

std::vector<char> receive(const MPI_Status& probed, MPI_Datatype type, std::size_t element) {
    int count = 0;
    MPI_Get_count(&probed, type, &count);
    std::vector<char> buffer(static_cast<std::size_t>(count) * element);
    MPI_Recv(buffer.data(), count, type, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return buffer;
}

std::vector<DeviceTally> parse_shares(const std::string& text, int rank) {
    std::vector<DeviceTally> out;
    for (const nlohmann::json& j : nlohmann::json::parse(text)) {
        DeviceTally t;
        t.index = j.at("index");
        t.name = j.at("name");
        t.rank = rank;
        t.host = j.at("host");
        t.tiles = j.at("tiles");
        t.rays.eye = j.at("eye"), t.rays.eye_hit = j.at("eye_hit"), t.rays.shadow = j.at("shadow");
        t.rays.reflected = j.at("reflected"), t.rays.refracted = j.at("refracted");
        t.seconds = j.at("seconds");
        t.mpi_seconds = j.at("mpi_seconds");
        t.failed = j.at("failed");
        out.push_back(t);
    }
    return out;
}

// Rank 0's answer to a request for `want` tiles: the edge, then how many tiles (or kStop: none
// ever again), then the tiles.
void answer_request(TilePool& pool, const TileLoopJob& job, int from) {
    int want = 0;
    MPI_Recv(&want, 1, MPI_INT, from, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::vector<int> answer = {job.tile_edge, 0};
    while (static_cast<int>(answer.size()) - 2 < want)
        if (const std::optional<std::size_t> t = pool.take(false))
            answer.push_back(static_cast<int>(*t));
        else
            break;
    answer[1] = static_cast<int>(answer.size()) - 2;
    if (answer[1] == 0 && pool.settled()) answer[1] = kStop;
    MPI_Send(answer.data(), static_cast<int>(answer.size()), MPI_INT, from, kTile, MPI_COMM_WORLD);
}

// A finished tile: its header (protocol.h), then its samples, into the host film.
void accept_result(const MPI_Status& st, TilePool& pool, const TileLoopJob& job) {
    const std::vector<char> bytes = receive(st, MPI_BYTE, 1);
    ResultHeader h;
    std::memcpy(&h, bytes.data(), sizeof h);
    const Tile& t = job.tiles->at(h.tile);
    if (bytes.size() != sizeof h + t.samples() * sizeof(float4))
        throw InternalError("rank " + std::to_string(st.MPI_SOURCE) + " sent a result of the wrong size");
    const float4* samples = reinterpret_cast<const float4*>(bytes.data() + sizeof h);
    copy_tile_into_film(job.host_film, job.film_width, t, samples);
    const TileResult result{h.tile, samples, h.counts};
    pool.done(result);
    job.finished(result);
}

// The tiles a rank's failed device had not finished, back into the pool.
void accept_give_back(const MPI_Status& st, TilePool& pool) {
    const std::vector<char> bytes = receive(st, MPI_INT, sizeof(int));
    std::vector<std::size_t> back;
    for (std::size_t i = 0; i < bytes.size() / sizeof(int); ++i) {
        int t = 0;
        std::memcpy(&t, bytes.data() + i * sizeof(int), sizeof t);
        back.push_back(static_cast<std::size_t>(t));
    }
    pool.give_back(back);
}

[[noreturn]] void report_failure(const MPI_Status& st) {
    const std::vector<char> bytes = receive(st, MPI_CHAR, 1);
    const std::string text(bytes.begin(), bytes.end());  // "host\nmessage"
    const std::size_t nl = text.find('\n');
    throw RankFailure("rank " + std::to_string(st.MPI_SOURCE) + " on " + text.substr(0, nl) +
                      " failed: " + (nl == std::string::npos ? std::string() : text.substr(nl + 1)));
}

// Waits for the next message without blocking: nothing waiting, it naps rather than block
// (OpenMPI's blocking probe spins a core, which rank 0's own devices need), longer the longer
// it stays quiet, up to 200 µs: a worker asks with tiles still in flight, so the wait costs it
// nothing.
MPI_Status next_message() {
    for (int idle = 0;;) {  // probes in a row that found nothing
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (flag) return st;
        idle = std::min(idle + 1, 10);
        std::this_thread::sleep_for(std::chrono::microseconds(20 * idle));
    }
}

// Serves the other ranks until each has reported; returns their devices' shares.
std::vector<DeviceTally> serve(const Session& session, TilePool& pool, const TileLoopJob& job) {
    std::vector<DeviceTally> shares;
    for (int finished = 0; finished < session.size() - 1;) {
        const MPI_Status st = next_message();
        switch (st.MPI_TAG) {
            case kRequest:
                answer_request(pool, job, st.MPI_SOURCE);
                break;
            case kResult:
                accept_result(st, pool, job);
                break;
            case kGiveBack:
                accept_give_back(st, pool);
                break;
            case kFailed:
                report_failure(st);
            case kFinished: {
                const std::vector<char> bytes = receive(st, MPI_CHAR, 1);
                const std::vector<DeviceTally> s = parse_shares(std::string(bytes.begin(), bytes.end()), st.MPI_SOURCE);
                shares.insert(shares.end(), s.begin(), s.end());
                ++finished;
                break;
            }
            default:
                throw InternalError("rank " + std::to_string(st.MPI_SOURCE) + " sent an unknown message (tag " +
                                    std::to_string(st.MPI_TAG) + ")");
        }
    }
    return shares;
}

}  // namespace

Image render_coordinator(const Session& session, const DeviceSet& set, const RenderSettings& settings,
                         KernelRenderStats* stats) {
    const Helpers helpers = [&](TilePool& pool, const TileLoopJob& job) { return serve(session, pool, job); };
    Image image = render_on_devices(set.devices(), settings, stats, &helpers);
    if (stats)
        for (DeviceTally& d : stats->devices) {
            if (d.rank == 0) d.host = session.host();
            if (d.rank != 0 && d.failed)
                stats->warnings.push_back("device " + std::to_string(d.index) + " (" + d.name + ") of rank " +
                                          std::to_string(d.rank) + " on " + d.host +
                                          " failed mid-render; its unfinished tiles were rendered elsewhere");
        }
    return image;
}

}  // namespace luz::mpi
