// The OpenCL devices of this machine, and which one a --device / LUZ_DEVICE spec means.
#pragma once

#include <CL/cl.h>

#include <cstdint>
#include <string>
#include <vector>

namespace luz {

struct DeviceInfo {
    unsigned index = 0;  // global index over all platforms, in the order list_devices() returns
    unsigned platform_index = 0;
    std::string platform_name, platform_vendor, platform_version;
    std::string name, vendor;
    std::string type;  // "gpu", "cpu", "accelerator", "custom" or "other"
    unsigned compute_units = 0;
    std::uint64_t global_memory = 0;   // bytes
    std::uint64_t max_allocation = 0;  // bytes, CL_DEVICE_MAX_MEM_ALLOC_SIZE
    std::size_t max_work_group_size = 0;
    std::string opencl_c_version;  // "OpenCL C 1.2 ..."
    std::string device_version;    // "OpenCL 3.0 ..."
    std::string driver_version;
    bool fp64 = false;
    std::string extensions;  // space-separated, as the driver reports them
    cl_platform_id platform = nullptr;
    cl_device_id device = nullptr;
};

// Every device of every platform. No platform or no device at all is an empty list.
std::vector<DeviceInfo> list_devices();

// The device a spec names (from --device; when that is empty, from LUZ_DEVICE):
//   ""                      the first GPU, else the first device
//   "cpu" "gpu" "accelerator"  the first device of that type (case-insensitive)
//   "2"                     the device of that global index
//   anything else           the first device whose name or platform name contains it
//                           (case-insensitive)
// No match is a UserError: `no OpenCL device matches "foo" (devices: 0 pthread-... [cpu])`.
DeviceInfo choose_device(const std::string& spec);
// The same choice among given devices, ignoring the environment (what the tests exercise).
DeviceInfo choose_device_among(const std::vector<DeviceInfo>& devices, const std::string& spec);

// The devices a spec naming one or several means: "all" (every device), or a comma-separated
// list of the specs above ("0,1", "gpu,cpu"); a single spec is the one device choose_device
// gives. A device named twice is used once, in the order first named. An entry that matches no
// device is the UserError above, which lists the devices; an empty entry ("0,,1") is one too.
std::vector<DeviceInfo> choose_devices(const std::string& spec);
std::vector<DeviceInfo> choose_devices_among(const std::vector<DeviceInfo>& devices, const std::string& spec);

// `luz devices`: one block per device, or a line saying there is none.
std::string format_device_table(const std::vector<DeviceInfo>& devices);

// The short list used in error messages: "0 pthread-skylake [cpu], 1 NVIDIA H100 [gpu]".
std::string describe_devices(const std::vector<DeviceInfo>& devices);

}  // namespace luz
