#include "cl/buffer.h"

#include "cl/error.h"
#include "util/large_memory.h"

#include <cstdio>
#include <limits>

namespace luz {

namespace {

std::string size_text(std::uint64_t bytes) {
    char buf[96];
    const double mib = static_cast<double>(bytes) / (1024.0 * 1024.0);
    if (mib >= 1024.0)
        std::snprintf(buf, sizeof buf, "%.2f GiB (%llu bytes)", mib / 1024.0, static_cast<unsigned long long>(bytes));
    else
        std::snprintf(buf, sizeof buf, "%.2f MiB (%llu bytes)", mib, static_cast<unsigned long long>(bytes));
    return buf;
}

}  // namespace

std::size_t buffer_bytes(const std::string& name, std::size_t count, std::size_t element_size) {
    if (element_size != 0 && count > std::numeric_limits<std::size_t>::max() / element_size)
        throw UserError("buffer \"" + name + "\" of " + std::to_string(count) + " elements of " +
                        std::to_string(element_size) + " bytes is larger than memory can address");
    return count * element_size;
}

DeviceBuffer<std::byte> create_written_buffer_bytes(const Context& ctx, std::string name, cl_mem_flags flags,
                                                    std::size_t bytes) {
    // Beyond the device's limit, create_buffer_bytes' error names the buffer and both sizes.
    if (ctx.device_info().type != "cpu" || !is_large_allocation(bytes) || bytes > ctx.device_info().max_allocation)
        return DeviceBuffer<std::byte>(create_buffer_bytes(ctx, name, flags, bytes, nullptr), bytes, name);
    std::shared_ptr<void> memory(allocate_large(bytes), [bytes](void* p) { free_large(p, bytes); });
    Mem mem = create_buffer_bytes(ctx, name, flags | CL_MEM_USE_HOST_PTR, bytes, memory.get());
    return DeviceBuffer<std::byte>(std::move(memory), std::move(mem), bytes, std::move(name));
}

void check_buffer_range(const std::string& name, std::size_t first, std::size_t count, std::size_t size) {
    if (first > size || count > size - first)
        throw InternalError("buffer \"" + name + "\": elements [" + std::to_string(first) + ", " +
                            std::to_string(first) + " + " + std::to_string(count) + ") lie outside its " +
                            std::to_string(size) + " elements");
}

Mem create_buffer_bytes(const Context& ctx, const std::string& name, cl_mem_flags flags, std::size_t bytes,
                        const void* host_data) {
    const DeviceInfo& d = ctx.device_info();
    if (bytes > d.max_allocation)
        throw UserError("buffer \"" + name + "\" needs " + size_text(bytes) + " but device \"" + d.name +
                        "\" allows at most " + size_text(d.max_allocation) + " per buffer");
    // OpenCL forbids empty buffers; a kernel never reads an empty array's one element.
    const std::size_t allocate = bytes == 0 ? 16 : bytes;
    cl_int err = CL_SUCCESS;
    Mem mem(clCreateBuffer(ctx.context(), flags, allocate, const_cast<void*>(host_data), &err));
    check(err, "clCreateBuffer", "\"" + name + "\", " + size_text(bytes));
    return mem;
}

void write_buffer_bytes(const Context& ctx, cl_mem buffer, const std::string& name, std::size_t offset,
                        std::size_t bytes, const void* data) {
    check(clEnqueueWriteBuffer(ctx.queue(), buffer, CL_TRUE, offset, bytes, data, 0, nullptr, nullptr),
          "clEnqueueWriteBuffer", "\"" + name + "\", " + std::to_string(bytes) + " bytes at " + std::to_string(offset));
}

void read_buffer_bytes(const Context& ctx, cl_mem buffer, const std::string& name, std::size_t offset,
                       std::size_t bytes, void* data) {
    check(clEnqueueReadBuffer(ctx.queue(), buffer, CL_TRUE, offset, bytes, data, 0, nullptr, nullptr),
          "clEnqueueReadBuffer", "\"" + name + "\", " + std::to_string(bytes) + " bytes at " + std::to_string(offset));
}

}  // namespace luz
