// luz devices: every OpenCL platform and device.
#include "cli/commands.h"

#include "cl/device.h"

#include <iostream>

namespace luz::cli {

void add_devices_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("devices", "List every OpenCL platform and device");
    cmd->callback([] {
        const auto devices = list_devices();
        if (devices.empty()) {
            std::cout << "no OpenCL devices (is an ICD such as pocl-opencl-icd installed?)\n";
            exit_code() = 1;
            return;
        }
        std::cout << format_device_table(devices);
        exit_code() = 0;
    });
}

}  // namespace luz::cli
