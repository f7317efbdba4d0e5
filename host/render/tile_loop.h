// One device's rendering loop: tiles taken from a TileSource, a few in flight so that the device
// never waits on the host, each tile's ray counts read back behind its kernel and summed in 64
// bits, and (with several devices) each tile's samples read back into the host's film.
#pragma once

#include "cl/buffer.h"
#include "render/renderer.h"
#include "render/tile_source.h"

#include <array>
#include <chrono>
#include <exception>
#include <functional>

namespace luz {

struct TileLoopJob {
    const std::vector<Tile>* tiles = nullptr;
    int tile_edge = 0;                            // what the tiles were cut with
    int film_width = 0;                           // samples per film row
    float4* host_film = nullptr;                  // null: the tiles stay in the device's film alone
    bool read_samples = false;                    // read each tile's samples back even without a host film (MPI)
    std::chrono::steady_clock::time_point start;  // the render's, for the device's seconds
    // After each finished tile (the caller serialises it across devices).
    std::function<void(const TileResult&)> finished;
};

struct TileLoopOutcome {
    std::array<std::uint64_t, LUZ_COUNTED_KINDS> counts{};  // of the tiles finished
    std::size_t tiles = 0;
    double seconds = 0.0;        // from the job's start to the last tile finished
    std::exception_ptr failure;  // the OpenCL error that stopped the device (its tiles given back)
};

// Renders tiles from `source` into `film` (the device's full sample film) until the source has
// none left. An OpenCL error (ClError) stops this device only: its unfinished tiles go back to
// the source and the error is returned; any other exception propagates.
TileLoopOutcome run_tile_loop(const KernelRenderer& device, const DeviceBuffer<float4>& film, TileSource& source,
                              const TileLoopJob& job);

// A tile's samples, rows packed, into its rectangle of a host film `film_width` samples wide.
void copy_tile_into_film(float4* host_film, int film_width, const Tile& t, const float4* samples);

RayCounts ray_counts(const std::array<std::uint64_t, LUZ_COUNTED_KINDS>& counts);

}  // namespace luz
