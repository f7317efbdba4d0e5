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

std::vector<DeviceTally> serve(const Session& session, TilePool& pool, const TileLoopJob& job) {
    std::vector<DeviceTally> shares;
    int finished = 0;
    const std::vector<Tile>& tiles = *job.tiles;
    int idle = 0;  // probes in a row that found nothing
    while (finished < session.size() - 1) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            // Nothing waiting: nap rather than block (OpenMPI's blocking probe spins a core,
            // which rank 0's own devices need), longer the longer it stays quiet, up to 200 µs:
            // a worker asks with tiles still in flight, so the wait costs it nothing.
            idle = std::min(idle + 1, 10);
            std::this_thread::sleep_for(std::chrono::microseconds(20 * idle));
            continue;
        }
        idle = 0;
        const int from = st.MPI_SOURCE;
        switch (st.MPI_TAG) {
            case kRequest: {
                int want = 0;
                MPI_Recv(&want, 1, MPI_INT, from, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                // The edge, then how many tiles (or kStop: none ever again), then the tiles.
                std::vector<int> answer = {job.tile_edge, 0};
                while (static_cast<int>(answer.size()) - 2 < want)
                    if (const std::optional<std::size_t> t = pool.take(false))
                        answer.push_back(static_cast<int>(*t));
                    else
                        break;
                answer[1] = static_cast<int>(answer.size()) - 2;
                if (answer[1] == 0 && pool.settled()) answer[1] = kStop;
                MPI_Send(answer.data(), static_cast<int>(answer.size()), MPI_INT, from, kTile, MPI_COMM_WORLD);
                break;
            }
            case kResult: {
                const std::vector<char> bytes = receive(st, MPI_BYTE, 1);
                ResultHeader h;
                std::memcpy(&h, bytes.data(), sizeof h);
                const Tile& t = tiles.at(h.tile);
                if (bytes.size() != sizeof h + t.samples() * sizeof(float4))
                    throw InternalError("rank " + std::to_string(from) + " sent a result of the wrong size");
                const float4* samples = reinterpret_cast<const float4*>(bytes.data() + sizeof h);
                const std::size_t w = static_cast<std::size_t>(t.x1 - t.x0);
                for (int y = t.y0; y < t.y1; ++y)
                    std::memcpy(job.host_film + static_cast<std::size_t>(y) * job.film_width + t.x0,
                                samples + static_cast<std::size_t>(y - t.y0) * w, w * sizeof(float4));
                const TileResult result{h.tile, samples, h.counts};
                pool.done(result);
                job.finished(result);
                break;
            }
            case kGiveBack: {
                const std::vector<char> bytes = receive(st, MPI_INT, sizeof(int));
                std::vector<std::size_t> back;
                for (std::size_t i = 0; i < bytes.size() / sizeof(int); ++i) {
                    int t = 0;
                    std::memcpy(&t, bytes.data() + i * sizeof(int), sizeof t);
                    back.push_back(static_cast<std::size_t>(t));
                }
                pool.give_back(back);
                break;
            }
            case kFailed: {
                const std::vector<char> bytes = receive(st, MPI_CHAR, 1);
                const std::string text(bytes.begin(), bytes.end());  // "host\nmessage"
                const std::size_t nl = text.find('\n');
                throw RankFailure("rank " + std::to_string(from) + " on " + text.substr(0, nl) + " failed: " +
                                    (nl == std::string::npos ? std::string() : text.substr(nl + 1)));
            }
            case kFinished: {
                const std::vector<char> bytes = receive(st, MPI_CHAR, 1);
                const std::vector<DeviceTally> s = parse_shares(std::string(bytes.begin(), bytes.end()), from);
                shares.insert(shares.end(), s.begin(), s.end());
                ++finished;
                break;
            }
            default:
                throw InternalError("rank " + std::to_string(from) + " sent an unknown message (tag " + std::to_string(st.MPI_TAG) + ")");
        }
    }
    return shares;
}

}  // namespace

Image render_coordinator(const Session& session, const DeviceSet& set, const RenderSettings& settings, KernelRenderStats* stats) {
    const Helpers helpers = [&](TilePool& pool, const TileLoopJob& job) { return serve(session, pool, job); };
    Image image = render_on_devices(set.devices(), settings, stats, &helpers);
    if (stats)
        for (DeviceTally& d : stats->devices) {
            if (d.rank == 0) d.host = session.host();
            if (d.rank != 0 && d.failed)
                stats->warnings.push_back("device " + std::to_string(d.index) + " (" + d.name + ") of rank " + std::to_string(d.rank) +
                                          " on " + d.host + " failed mid-render; its unfinished tiles were rendered elsewhere");
        }
    return image;
}

}  // namespace luz::mpi
