// Owning wrappers for OpenCL handles: move-only, released in the destructor. Nothing else in
// Luz calls clRelease*; a function that creates a handle returns one of these.
//   Program p(clCreateProgramWithSource(...));   // takes ownership of the new reference
//   clBuildProgram(p.get(), ...);
//   Event e = Event::retain(raw);                // shares a handle someone else owns
// cl_platform_id and cl_device_id (root devices) are not reference counted and need none.
#pragma once

#include <CL/cl.h>

#include <utility>

namespace luz {

template <typename T, cl_int(CL_API_CALL* Retain)(T), cl_int(CL_API_CALL* Release)(T)>
class Handle {
public:
    Handle() = default;
    explicit Handle(T raw) noexcept : raw_(raw) {}  // adopts a reference (a clCreate* result)
    Handle(Handle&& other) noexcept : raw_(std::exchange(other.raw_, nullptr)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) reset(std::exchange(other.raw_, nullptr));
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    // A new reference to a handle that someone else owns.
    static Handle retain(T raw) {
        if (raw) Retain(raw);
        return Handle(raw);
    }

    T get() const noexcept { return raw_; }
    explicit operator bool() const noexcept { return raw_ != nullptr; }

    // Releases the current handle (if any) and adopts raw.
    void reset(T raw = nullptr) noexcept {
        // A release can only fail for an invalid handle, which would be a bug elsewhere; a
        // destructor has no way to report it.
        if (raw_) Release(raw_);
        raw_ = raw;
    }
    // Gives up ownership without releasing.
    [[nodiscard]] T release() noexcept { return std::exchange(raw_, nullptr); }

private:
    T raw_ = nullptr;
};

using ClContext = Handle<cl_context, clRetainContext, clReleaseContext>;
using Queue = Handle<cl_command_queue, clRetainCommandQueue, clReleaseCommandQueue>;
using Program = Handle<cl_program, clRetainProgram, clReleaseProgram>;
using Kernel = Handle<cl_kernel, clRetainKernel, clReleaseKernel>;
using Mem = Handle<cl_mem, clRetainMemObject, clReleaseMemObject>;
using Event = Handle<cl_event, clRetainEvent, clReleaseEvent>;

}  // namespace luz
