// Where a device's rendering loop gets its tiles and hands in what it made of them: a TilePool
// shared by the devices of one process (tile_pool.h), or the MPI coordinator (mpi/).
#pragma once

#include "render/renderer.h"

#include <CL/cl.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace luz {

// The sample rectangle [x0, x1) × [y0, y1) of the film one launch renders.
struct Tile {
    int x0, y0, x1, y1;
    std::size_t samples() const { return static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0); }
};

// The tiles of the samples [x0, x1) × [y0, y1) in raster order: edge×edge samples each, cut
// from (x0, y0) and at the right and bottom.
std::vector<Tile> cut_tiles(int x0, int y0, int x1, int y1, int edge);

// The tiles a render of this camera draws: the whole sample grid ((width+1)×(height+1) corners
// for SpdCorners, else a sample position per pixel), or only the samples the region's pixels
// are made of. Every process of a render (devices, MPI ranks) cuts the same ones.
std::vector<Tile> frame_tiles(const Camera& camera, const std::optional<PixelRegion>& region, int edge);

// A finished tile: its samples, row by row (tile width × height float4, as the film holds them),
// and its ray counts by kind (kernels/shared/types.h, LUZ_COUNTED_KINDS).
struct TileResult {
    std::size_t tile = 0;
    const float4* samples = nullptr;
    const std::uint64_t* counts = nullptr;
};

class TileSource {
public:
    virtual ~TileSource() = default;
    // The next tile (an index into the tiles), or nothing: see TilePool::take.
    virtual std::optional<std::size_t> take(bool wait) = 0;
    virtual void done(const TileResult& result) = 0;
    // Tiles taken and not done, of a device that failed.
    virtual void give_back(const std::vector<std::size_t>& tiles) = 0;
};

}  // namespace luz
