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
    throw UserError("no OpenCL device matches \"" + spec + "\"" + origin + " (devices: " + describe_devices(devices) +
                    ")");
}

std::vector<DeviceInfo> choose_list(const std::vector<DeviceInfo>& devices, const std::string& raw_spec,
                                    const std::string& origin) {
    const std::string spec = trim(raw_spec);
    if (lower(spec) == "all") {
        if (devices.empty()) throw UserError("no OpenCL device found (is an OpenCL driver such as PoCL installed?)");
        return devices;
    }
    if (spec.find(',') == std::string::npos) return {choose(devices, spec, origin)};
    std::vector<DeviceInfo> chosen;
    std::size_t begin = 0;
    while (begin <= spec.size()) {
        const std::size_t comma = std::min(spec.find(',', begin), spec.size());
        const std::string entry = trim(spec.substr(begin, comma - begin));
        // An empty entry would silently mean "the default device": say it instead.
        if (entry.empty())
            throw UserError("empty entry in the device list \"" + spec + "\"" + origin +
                            " (devices: " + describe_devices(devices) + ")");
        const DeviceInfo d = choose(devices, entry, origin);
        if (std::none_of(chosen.begin(), chosen.end(), [&](const DeviceInfo& c) { return c.index == d.index; }))
            chosen.push_back(d);
        begin = comma + 1;
    }
    return chosen;
}

// The spec itself, or LUZ_DEVICE when it is empty; origin says which, for the messages.
std::string spec_or_environment(const std::string& spec, std::string& origin) {
    if (spec.empty()) {
        if (const char* env = std::getenv("LUZ_DEVICE"); env && !trim(env).empty()) {
            origin = " (from LUZ_DEVICE)";
            return env;
        }
    }
    return spec;
}

}  // namespace

std::vector<DeviceInfo> choose_devices_among(const std::vector<DeviceInfo>& devices, const std::string& spec) {
    return choose_list(devices, spec, "");
}

std::vector<DeviceInfo> choose_devices(const std::string& spec) {
    std::string origin;
    const std::string used = spec_or_environment(spec, origin);
    return choose_list(list_devices(), used, origin);
}

std::string describe_devices(const std::vector<DeviceInfo>& devices) {
    if (devices.empty()) return "none";
    std::string s;
    for (const DeviceInfo& d : devices) {
        if (!s.empty()) s.append(", ");
        s.append(std::to_string(d.index)).append(" ").append(d.name).append(" [").append(d.type).append("]");
    }
    return s;
}

// What uses one device only (verify, bench, the API's single device) says so of a list.
static DeviceInfo choose_one(const std::vector<DeviceInfo>& devices, const std::string& spec,
                             const std::string& origin) {
    if (spec.find(',') != std::string::npos || lower(trim(spec)) == "all")
        throw UserError("\"" + trim(spec) + "\"" + origin +
                        " names several devices; this uses one (devices: " + describe_devices(devices) + ")");
    return choose(devices, spec, origin);
}

DeviceInfo choose_device_among(const std::vector<DeviceInfo>& devices, const std::string& spec) {
    return choose_one(devices, spec, "");
}

DeviceInfo choose_device(const std::string& spec) {
    std::string origin;
    const std::string used = spec_or_environment(spec, origin);
    return choose_one(list_devices(), used, origin);
}

}  // namespace luz
