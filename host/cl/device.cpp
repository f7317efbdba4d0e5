// Querying the platforms and devices.
#include "cl/device.h"

#include "cl/driver_settings.h"
#include "cl/error.h"

#include <CL/cl_ext.h>

#include <cstring>

namespace luz {

namespace {

std::string platform_string(cl_platform_id p, cl_platform_info what) {
    std::size_t size = 0;
    check(clGetPlatformInfo(p, what, 0, nullptr, &size), "clGetPlatformInfo");
    std::string s(size, '\0');
    check(clGetPlatformInfo(p, what, size, s.data(), nullptr), "clGetPlatformInfo");
    s.resize(std::strlen(s.c_str()));  // drop the terminating NUL (and anything after it)
    return s;
}

std::string device_string(cl_device_id d, cl_device_info what) {
    std::size_t size = 0;
    check(clGetDeviceInfo(d, what, 0, nullptr, &size), "clGetDeviceInfo");
    std::string s(size, '\0');
    check(clGetDeviceInfo(d, what, size, s.data(), nullptr), "clGetDeviceInfo");
    s.resize(std::strlen(s.c_str()));
    // Some drivers pad names with spaces.
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

template <typename T>
T device_value(cl_device_id d, cl_device_info what) {
    T value{};
    check(clGetDeviceInfo(d, what, sizeof value, &value, nullptr), "clGetDeviceInfo");
    return value;
}

// One word for the device type; a device may set several bits (e.g. CPU | DEFAULT).
std::string type_name(cl_device_type t) {
    if (t & CL_DEVICE_TYPE_GPU) return "gpu";
    if (t & CL_DEVICE_TYPE_CPU) return "cpu";
    if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
    if (t & CL_DEVICE_TYPE_CUSTOM) return "custom";
    return "other";
}

bool has_extension(const std::string& extensions, const char* name) {
    const std::size_t n = std::strlen(name);
    for (std::size_t at = extensions.find(name); at != std::string::npos; at = extensions.find(name, at + 1)) {
        const bool starts = at == 0 || extensions[at - 1] == ' ';
        const bool ends = at + n == extensions.size() || extensions[at + n] == ' ';
        if (starts && ends) return true;
    }
    return false;
}

}  // namespace

std::vector<DeviceInfo> list_devices() {
    apply_driver_settings();
    cl_uint platform_count = 0;
    // The ICD loader answers CL_PLATFORM_NOT_FOUND_KHR when no driver is installed: no devices.
    cl_int err = clGetPlatformIDs(0, nullptr, &platform_count);
    if (err == CL_PLATFORM_NOT_FOUND_KHR || platform_count == 0) return {};
    check(err, "clGetPlatformIDs");
    std::vector<cl_platform_id> platforms(platform_count);
    check(clGetPlatformIDs(platform_count, platforms.data(), nullptr), "clGetPlatformIDs");

    std::vector<DeviceInfo> devices;
    for (cl_uint p = 0; p < platform_count; ++p) {
        cl_uint device_count = 0;
        err = clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, 0, nullptr, &device_count);
        if (err == CL_DEVICE_NOT_FOUND || device_count == 0) continue;
        check(err, "clGetDeviceIDs");
        std::vector<cl_device_id> ids(device_count);
        check(clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, device_count, ids.data(), nullptr), "clGetDeviceIDs");

        const std::string platform_name = platform_string(platforms[p], CL_PLATFORM_NAME);
        const std::string platform_vendor = platform_string(platforms[p], CL_PLATFORM_VENDOR);
        const std::string platform_version = platform_string(platforms[p], CL_PLATFORM_VERSION);
        for (cl_device_id id : ids) {
            DeviceInfo d;
            d.index = static_cast<unsigned>(devices.size());
            d.platform_index = p;
            d.platform_name = platform_name;
            d.platform_vendor = platform_vendor;
            d.platform_version = platform_version;
            d.name = device_string(id, CL_DEVICE_NAME);
            d.vendor = device_string(id, CL_DEVICE_VENDOR);
            d.type = type_name(device_value<cl_device_type>(id, CL_DEVICE_TYPE));
            d.compute_units = device_value<cl_uint>(id, CL_DEVICE_MAX_COMPUTE_UNITS);
            d.global_memory = device_value<cl_ulong>(id, CL_DEVICE_GLOBAL_MEM_SIZE);
            d.max_allocation = device_value<cl_ulong>(id, CL_DEVICE_MAX_MEM_ALLOC_SIZE);
            d.max_work_group_size = device_value<std::size_t>(id, CL_DEVICE_MAX_WORK_GROUP_SIZE);
            d.opencl_c_version = device_string(id, CL_DEVICE_OPENCL_C_VERSION);
            d.device_version = device_string(id, CL_DEVICE_VERSION);
            d.driver_version = device_string(id, CL_DRIVER_VERSION);
            d.extensions = device_string(id, CL_DEVICE_EXTENSIONS);
            // OpenCL 1.2 makes cl_khr_fp64 the test; CL_DEVICE_DOUBLE_FP_CONFIG says the same
            // on devices that support doubles as a core feature.
            // on devices that support doubles as a core feature. An old driver may reject the
            // query itself, which means no.
            cl_device_fp_config fp64_config = 0;
            if (clGetDeviceInfo(id, CL_DEVICE_DOUBLE_FP_CONFIG, sizeof fp64_config, &fp64_config, nullptr) !=
                CL_SUCCESS)
                fp64_config = 0;
            d.fp64 = has_extension(d.extensions, "cl_khr_fp64") || fp64_config != 0;
            d.platform = platforms[p];
            d.device = id;
            devices.push_back(std::move(d));
        }
    }
    return devices;
}

}  // namespace luz
