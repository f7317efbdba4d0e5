#include "cl/launch.h"

#include "cl/error.h"

#include <cstring>

namespace luz {

namespace {

std::string kernel_name(cl_kernel kernel) {
    std::size_t size = 0;
    if (clGetKernelInfo(kernel, CL_KERNEL_FUNCTION_NAME, 0, nullptr, &size) != CL_SUCCESS || size == 0) return "?";
    std::string s(size, '\0');
    if (clGetKernelInfo(kernel, CL_KERNEL_FUNCTION_NAME, size, s.data(), nullptr) != CL_SUCCESS) return "?";
    s.resize(std::strlen(s.c_str()));
    return s;
}

std::string sizes(cl_uint dims, const std::size_t* v) {
    std::string s;
    for (cl_uint i = 0; i < dims; ++i) s.append(i ? "x" : "").append(std::to_string(v[i]));
    return s;
}

// "render, global 512x512, local 8x8": what an error about this launch should say.
std::string launch_detail(const char* name, cl_uint dims, const std::size_t* global, const std::size_t* local,
                          const std::size_t* offset) {
    std::string s = name;
    s.append(", global ").append(sizes(dims, global));
    s.append(", local ").append(local ? sizes(dims, local) : std::string("any"));
    if (offset) s.append(", offset ").append(sizes(dims, offset));
    return s;
}

}  // namespace

Event launch(const Context& ctx, cl_kernel kernel, const char* name, cl_uint dims, const std::size_t* global,
             const std::size_t* local, const std::size_t* offset) {
    return launch(ctx.queue(), kernel, name, dims, global, local, offset);
}

Event launch(cl_command_queue queue, cl_kernel kernel, const char* name, cl_uint dims, const std::size_t* global,
             const std::size_t* local, const std::size_t* offset) {
    if (dims < 1 || dims > 3 || !global)
        throw InternalError(std::string("launch of ") + name + ": " + std::to_string(dims) +
                            " dimensions (1 to 3, with a global size)");
    cl_event raw = nullptr;
    const cl_int err = clEnqueueNDRangeKernel(queue, kernel, dims, offset, global, local, 0, nullptr, &raw);
    if (err != CL_SUCCESS)
        throw ClError("clEnqueueNDRangeKernel", err, launch_detail(name, dims, global, local, offset));
    Event event(raw);
#ifndef NDEBUG
    check(clFinish(queue), "clFinish", std::string("after ") + name);
    cl_int status = CL_COMPLETE;
    check(clGetEventInfo(event.get(), CL_EVENT_COMMAND_EXECUTION_STATUS, sizeof status, &status, nullptr),
          "clGetEventInfo");
    if (status < 0) throw ClError("kernel execution", status, launch_detail(name, dims, global, local, offset));
#endif
    return event;
}

double event_seconds(const Event& event) {
    const cl_event raw = event.get();
    check(clWaitForEvents(1, &raw), "clWaitForEvents");
    cl_ulong start = 0, end = 0;
    check(clGetEventProfilingInfo(raw, CL_PROFILING_COMMAND_START, sizeof start, &start, nullptr),
          "clGetEventProfilingInfo");
    check(clGetEventProfilingInfo(raw, CL_PROFILING_COMMAND_END, sizeof end, &end, nullptr), "clGetEventProfilingInfo");
    return end > start ? static_cast<double>(end - start) * 1e-9 : 0.0;
}

void set_arg_bytes(cl_kernel kernel, cl_uint index, std::size_t size, const void* value) {
    const cl_int err = clSetKernelArg(kernel, index, size, value);
    if (err != CL_SUCCESS)
        throw ClError(
            "clSetKernelArg", err,
            kernel_name(kernel) + ", argument " + std::to_string(index) + ", " + std::to_string(size) + " bytes");
}

}  // namespace luz
