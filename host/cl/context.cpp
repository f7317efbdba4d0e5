#include "cl/context.h"

#include "cl/error.h"

#include <cstdio>

namespace luz {

namespace {

// The driver's asynchronous complaints (PoCL and NVIDIA report some failures only here) would
// otherwise be lost; they go to stderr as they come, because the failing call that follows is
// what raises the exception.
void CL_CALLBACK context_notify(const char* message, const void*, std::size_t, void*) {
    std::fprintf(stderr, "luz: OpenCL: %s\n", message);
}

}  // namespace

Context::Context(DeviceInfo device) : info_(std::move(device)) {
    const cl_context_properties properties[] = {CL_CONTEXT_PLATFORM,
                                                reinterpret_cast<cl_context_properties>(info_.platform), 0};
    cl_int err = CL_SUCCESS;
    context_ = ClContext(clCreateContext(properties, 1, &info_.device, context_notify, nullptr, &err));
    check(err, "clCreateContext", info_.name);
    queue_ = Queue(clCreateCommandQueue(context_.get(), info_.device, CL_QUEUE_PROFILING_ENABLE, &err));
    check(err, "clCreateCommandQueue", info_.name);
}

void Context::finish() const { check(clFinish(queue_.get()), "clFinish"); }

}  // namespace luz
