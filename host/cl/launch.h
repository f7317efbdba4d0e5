// Kernel arguments and launches. Every launch has a name, used in its errors and its timings:
//   luz::set_args(kernel.get(), nodes, triangles, globals_value, luz::LocalMemory{1024});
//   luz::Event e = luz::launch(ctx, kernel.get(), "render", 2, global, local, nullptr);
//   double s = luz::event_seconds(e);  // waits for it, then reads the profiling counters
// In debug builds (NDEBUG undefined) each launch is followed by clFinish and a look at the
// command's status, so that a failure is reported by the launch that caused it.
#pragma once

#include "cl/buffer.h"
#include "cl/context.h"
#include "cl/handle.h"

#include <type_traits>

namespace luz {

// Enqueues an NDRange of dims (1 to 3) dimensions; local and offset may be null.
Event launch(const Context& ctx, cl_kernel kernel, const char* name, cl_uint dims, const std::size_t* global,
             const std::size_t* local, const std::size_t* offset);
// The same on another queue of the context (the tile loop's own: render/tile_loop.cpp).
Event launch(cl_command_queue queue, cl_kernel kernel, const char* name, cl_uint dims, const std::size_t* global,
             const std::size_t* local, const std::size_t* offset);

// The profiled run time of a finished (or running: it waits) command, in seconds.
double event_seconds(const Event& event);

// __local memory of the given size for one kernel argument.
struct LocalMemory {
    std::size_t bytes;
};

// The untyped core: a ClError naming the kernel and the argument's index.
void set_arg_bytes(cl_kernel kernel, cl_uint index, std::size_t size, const void* value);

inline void set_arg(cl_kernel kernel, cl_uint index, cl_mem buffer) {
    set_arg_bytes(kernel, index, sizeof buffer, &buffer);
}
inline void set_arg(cl_kernel kernel, cl_uint index, const Mem& buffer) { set_arg(kernel, index, buffer.get()); }
template <typename T>
void set_arg(cl_kernel kernel, cl_uint index, const DeviceBuffer<T>& buffer) {
    set_arg(kernel, index, buffer.get());
}
inline void set_arg(cl_kernel kernel, cl_uint index, LocalMemory local) {
    set_arg_bytes(kernel, index, local.bytes, nullptr);
}
// A value passed by copy (an int, a float4, a LuzGlobals): plain data only; a host pointer is
// never a kernel argument.
template <typename T>
void set_arg(cl_kernel kernel, cl_uint index, const T& value) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T>,
                  "kernel arguments are plain values or buffers");
    set_arg_bytes(kernel, index, sizeof(T), &value);
}

// Sets arguments 0, 1, 2, ... in order.
template <typename... Args>
void set_args(cl_kernel kernel, const Args&... args) {
    cl_uint index = 0;
    (set_arg(kernel, index++, args), ...);
}

}  // namespace luz
