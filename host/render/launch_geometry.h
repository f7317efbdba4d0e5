// The work-group shapes luz_render is launched with, in one place: PoCL (and some GPU drivers)
// compile a kernel anew for each local size, so the warm-up launch (renderer.cpp), the tile loop
// (tile_loop.cpp) and the tests' sample regions (tests/util/stages.cpp) must use the same ones.
#pragma once

#include <cstddef>

namespace luz {

// Per-pixel kernel: 8×8 work-items, measured within a few percent of the best on PoCL and a
// safe size on GPUs (also the film resolve's group). The global size is rounded up to it and
// the kernel ignores the overhang.
inline constexpr std::size_t kPixelGroup = 8;
// Packet kernel: a work-item covers a 4×4 block of samples; 4×4 of them make the same 16×16
// samples a group.
inline constexpr std::size_t kPacketBlock = 4;
inline constexpr std::size_t kPacketGroup = 4;

// luz_render's work-group edge and the samples a work-item covers along each axis.
inline constexpr std::size_t render_group(bool packets) { return packets ? kPacketGroup : kPixelGroup; }
inline constexpr std::size_t render_block(bool packets) { return packets ? kPacketBlock : 1; }

}  // namespace luz
