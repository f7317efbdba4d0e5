// One device, its OpenCL context and one in-order command queue with profiling enabled: what
// every build, buffer and launch in Luz goes through.
//   luz::Context ctx(luz::choose_device(device_spec));
#pragma once

#include "cl/device.h"
#include "cl/handle.h"

namespace luz {

class Context {
public:
    explicit Context(DeviceInfo device);
    Context(Context&&) noexcept = default;
    Context& operator=(Context&&) noexcept = default;

    const DeviceInfo& device_info() const { return info_; }
    cl_device_id device() const { return info_.device; }
    cl_context context() const { return context_.get(); }
    cl_command_queue queue() const { return queue_.get(); }

    // Waits until every command queued so far has finished.
    void finish() const;

private:
    DeviceInfo info_;
    ClContext context_;
    Queue queue_;
};

}  // namespace luz
