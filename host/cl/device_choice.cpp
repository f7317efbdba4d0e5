// Which device a --device / LUZ_DEVICE spec means.
#include "cl/device.h"

#include "util/error.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace luz {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

bool all_digits(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

const DeviceInfo* first_of_type(const std::vector<DeviceInfo>& devices, const std::string& type) {
    for (const DeviceInfo& d : devices)
        if (d.type == type) return &d;
    return nullptr;
}

// origin says where the spec came from, for the message ("" or " (from LUZ_DEVICE)").
DeviceInfo choose(const std::vector<DeviceInfo>& devices, const std::string& raw_spec, const std::string& origin) {
    const std::string spec = trim(raw_spec);
    if (spec.empty()) {
        if (devices.empty()) throw UserError("no OpenCL device found (is an OpenCL driver such as PoCL installed?)");
        const DeviceInfo* gpu = first_of_type(devices, "gpu");
        return gpu ? *gpu : devices.front();
    }
    const std::string want = lower(spec);
    if (want == "cpu" || want == "gpu" || want == "accelerator") {
        if (const DeviceInfo* d = first_of_type(devices, want)) return *d;
    } else if (all_digits(want)) {
        // Nine digits at most, so that "99999999999999999999" cannot overflow: no such device.
        if (want.size() < 10) {
            const unsigned long index = std::strtoul(want.c_str(), nullptr, 10);
            for (const DeviceInfo& d : devices)
                if (d.index == index) return d;
        }
    } else {
        for (const DeviceInfo& d : devices)
            if (lower(d.name).find(want) != std::string::npos || lower(d.platform_name).find(want) != std::string::npos)
                return d;
    }
    throw UserError("no OpenCL device matches \"" + spec + "\"" + origin + " (devices: " + describe_devices(devices) + ")");
}

}  // namespace

std::string describe_devices(const std::vector<DeviceInfo>& devices) {
    if (devices.empty()) return "none";
    std::string s;
    for (const DeviceInfo& d : devices) {
        if (!s.empty()) s.append(", ");
        s.append(std::to_string(d.index)).append(" ").append(d.name).append(" [").append(d.type).append("]");
    }
    return s;
}

DeviceInfo choose_device_among(const std::vector<DeviceInfo>& devices, const std::string& spec) {
    return choose(devices, spec, "");
}

DeviceInfo choose_device(const std::string& spec) {
    std::string used = spec;
    std::string origin;
    if (used.empty()) {
        if (const char* env = std::getenv("LUZ_DEVICE"); env && !trim(env).empty()) {
            used = env;
            origin = " (from LUZ_DEVICE)";
        }
    }
    return choose(list_devices(), used, origin);
}

}  // namespace luz
