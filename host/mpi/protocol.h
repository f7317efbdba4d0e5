// The messages of a render across MPI ranks, all between rank 0 and one worker (docs/scale-out.md
// counts them):
//   worker -> 0  kRequest   int: up to this many tiles, please (answered at once; a worker keeps a
//                           few at hand and asks before they run out)
//   0 -> worker  kTile      int[2 + n]: the tile edge (the worker cuts the same tiles); n, the
//                           number of tiles that follow (0: none now, ask again later), or kStop
//                           (none ever again); their indices
//   worker -> 0  kResult    bytes: ResultHeader, then the tile's samples (float4, row by row)
//   worker -> 0  kGiveBack  int[]: tiles of a device that failed, to go to others
//   worker -> 0  kFailed    chars: "host\nwhat went wrong" (rank 0 names the rank and host, ends the job)
//   worker -> 0  kFinished  chars: JSON, the rank's devices' shares (after kStop)
#pragma once

#include "shared/types.h"

#include <cstdint>

namespace luz::mpi {

enum Tag : int {
    kRequest = 1,
    kTile = 2,
    kResult = 3,
    kGiveBack = 4,
    kFailed = 5,
    kFinished = 6,
    kNever = 99
};  // kNever: no one sends it

constexpr int kStop = -2;

struct ResultHeader {
    std::uint64_t tile;
    std::uint64_t counts[LUZ_COUNTED_KINDS];
};

}  // namespace luz::mpi
