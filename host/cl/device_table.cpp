// `luz devices`: a readable block per device.
#include "cl/device.h"

#include <cstdio>

namespace luz {

namespace {

std::string bytes_text(std::uint64_t bytes) {
    char buf[64];
    const double gib = static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0);
    if (gib >= 1.0)
        std::snprintf(buf, sizeof buf, "%.1f GiB", gib);
    else
        std::snprintf(buf, sizeof buf, "%.0f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return buf;
}

void row(std::string& out, const char* label, const std::string& value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "    %-16s", label);
    out.append(buf).append(value).append("\n");
}

}  // namespace

std::string format_device_table(const std::vector<DeviceInfo>& devices) {
    if (devices.empty()) return "no OpenCL devices found (is an OpenCL driver such as PoCL installed?)\n";
    std::string out;
    for (const DeviceInfo& d : devices) {
        if (!out.empty()) out.append("\n");
        out.append("[").append(std::to_string(d.index)).append("] ").append(d.name).append("\n");
        row(out, "platform",
            std::to_string(d.platform_index) + " " + d.platform_name + " (" + d.platform_version + ")");
        row(out, "vendor", d.vendor);
        row(out, "type", d.type);
        row(out, "compute units", std::to_string(d.compute_units));
        row(out, "global memory",
            bytes_text(d.global_memory) + " (largest buffer " + bytes_text(d.max_allocation) + ")");
        row(out, "work-group size", "up to " + std::to_string(d.max_work_group_size));
        row(out, "OpenCL C", d.opencl_c_version);
        row(out, "device version", d.device_version);
        row(out, "driver version", d.driver_version);
        row(out, "fp64", d.fp64 ? "yes" : "no");
    }
    return out;
}

}  // namespace luz
