// Typed device buffers: a cl_mem that knows its element type, element count and name, so that
// every error about it can say which buffer it was.
//   auto nodes = luz::create_buffer(ctx, "bvh nodes", CL_MEM_READ_ONLY, node_vector);
//   auto film  = luz::create_buffer<float4>(ctx, "film", CL_MEM_WRITE_ONLY, width * height);
//   std::vector<float4> pixels = luz::read_buffer(ctx, film);
// Reads and writes are blocking: simple, and the render host waits for its results anyway.
#pragma once

#include "cl/context.h"
#include "cl/handle.h"

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace luz {

template <typename T>
class DeviceBuffer {
    static_assert(std::is_trivially_copyable_v<T>, "device buffers hold plain data");

public:
    DeviceBuffer() = default;
    DeviceBuffer(Mem mem, std::size_t count, std::string name)
        : mem_(std::move(mem)), count_(count), name_(std::move(name)) {}
    // A buffer over host memory it keeps (CL_MEM_USE_HOST_PTR), freed after the cl_mem is
    // released. The caller sees to it that no command still uses the buffer by then.
    DeviceBuffer(std::shared_ptr<void> host_memory, Mem mem, std::size_t count, std::string name)
        : host_memory_(std::move(host_memory)), mem_(std::move(mem)), count_(count), name_(std::move(name)) {}
    DeviceBuffer(DeviceBuffer&&) noexcept = default;
    // The old cl_mem goes before the host memory under it (the default would free that first).
    DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
        mem_ = std::move(o.mem_);
        host_memory_ = std::move(o.host_memory_);
        count_ = o.count_;
        name_ = std::move(o.name_);
        return *this;
    }

    cl_mem get() const { return mem_.get(); }
    std::size_t size() const { return count_; }  // elements (0 is allowed: see create_buffer_bytes)
    std::size_t bytes() const { return count_ * sizeof(T); }
    const std::string& name() const { return name_; }
    const std::shared_ptr<void>& host_memory() const { return host_memory_; }
    Mem take() { return std::move(mem_); }

private:
    std::shared_ptr<void> host_memory_;  // before mem_: released after it
    Mem mem_;
    std::size_t count_ = 0;
    std::string name_;
};

// The untyped core. bytes == 0 allocates a minimal buffer (OpenCL forbids empty ones, and an
// empty primitive array is normal: a scene without cones). More than the device's
// CL_DEVICE_MAX_MEM_ALLOC_SIZE is a UserError naming the buffer and both sizes (the scene is too
// large for the device; another device may take it). host_data, when not null, is copied in.
Mem create_buffer_bytes(const Context& ctx, const std::string& name, cl_mem_flags flags, std::size_t bytes,
                        const void* host_data);
void write_buffer_bytes(const Context& ctx, cl_mem buffer, const std::string& name, std::size_t offset,
                        std::size_t bytes, const void* data);
void read_buffer_bytes(const Context& ctx, cl_mem buffer, const std::string& name, std::size_t offset,
                       std::size_t bytes, void* data);
// count * element_size, or a UserError naming the buffer when that overflows.
std::size_t buffer_bytes(const std::string& name, std::size_t count, std::size_t element_size);
// An InternalError unless [first, first + count) lies within a buffer of size elements.
void check_buffer_range(const std::string& name, std::size_t first, std::size_t count, std::size_t size);

// An uninitialised buffer of count elements.
template <typename T>
DeviceBuffer<T> create_buffer(const Context& ctx, std::string name, cl_mem_flags flags, std::size_t count) {
    Mem mem = create_buffer_bytes(ctx, name, flags, buffer_bytes(name, count, sizeof(T)), nullptr);
    return DeviceBuffer<T>(std::move(mem), count, std::move(name));
}

// An uninitialised buffer of count elements that the device writes once from end to end (a
// film): on a CPU device it lives in huge-page-advised host memory of its own
// (util/large_memory.h; CL_MEM_USE_HOST_PTR, the device's memory being the host's), whose first
// touch costs a page fault per 2 MiB instead of per 4 KiB; elsewhere create_buffer's. No command
// may still use it when it goes.
DeviceBuffer<std::byte> create_written_buffer_bytes(const Context& ctx, std::string name, cl_mem_flags flags,
                                                    std::size_t bytes);
template <typename T>
DeviceBuffer<T> create_written_buffer(const Context& ctx, std::string name, cl_mem_flags flags, std::size_t count) {
    DeviceBuffer<std::byte> b = create_written_buffer_bytes(ctx, name, flags, buffer_bytes(name, count, sizeof(T)));
    return DeviceBuffer<T>(b.host_memory(), b.take(), count, std::move(name));
}

// A buffer holding a copy of data.
template <typename T>
DeviceBuffer<T> create_buffer(const Context& ctx, std::string name, cl_mem_flags flags,
                              std::span<const std::type_identity_t<T>> data) {
    Mem mem = create_buffer_bytes(ctx, name, data.empty() ? flags : flags | CL_MEM_COPY_HOST_PTR,
                                  buffer_bytes(name, data.size(), sizeof(T)), data.empty() ? nullptr : data.data());
    return DeviceBuffer<T>(std::move(mem), data.size(), std::move(name));
}
template <typename T>
DeviceBuffer<T> create_buffer(const Context& ctx, std::string name, cl_mem_flags flags, const std::vector<T>& data) {
    return create_buffer<T>(ctx, std::move(name), flags, std::span<const T>(data));
}

// Copies data into the buffer from element first on.
template <typename T>
void write_buffer(const Context& ctx, const DeviceBuffer<T>& buffer, std::span<const std::type_identity_t<T>> data,
                  std::size_t first = 0) {
    check_buffer_range(buffer.name(), first, data.size(), buffer.size());
    if (data.empty()) return;
    write_buffer_bytes(ctx, buffer.get(), buffer.name(), first * sizeof(T), data.size() * sizeof(T), data.data());
}

// Copies elements [first, first + out.size()) of the buffer into out.
template <typename T>
void read_buffer(const Context& ctx, const DeviceBuffer<T>& buffer, std::span<std::type_identity_t<T>> out,
                 std::size_t first = 0) {
    check_buffer_range(buffer.name(), first, out.size(), buffer.size());
    if (out.empty()) return;
    read_buffer_bytes(ctx, buffer.get(), buffer.name(), first * sizeof(T), out.size() * sizeof(T), out.data());
}

// The whole buffer.
template <typename T>
std::vector<T> read_buffer(const Context& ctx, const DeviceBuffer<T>& buffer) {
    std::vector<T> out(buffer.size());
    read_buffer(ctx, buffer, std::span<T>(out));
    return out;
}

}  // namespace luz
