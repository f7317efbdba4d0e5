#include "cli/first_render.h"

#include "cli/background_build.h"
#include "cli/commands.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace luz::cli {

bool wait_for_kernels(bool flag) {
    const char* env = std::getenv("LUZ_WAIT_FOR_KERNELS");
    return flag || (env && *env && std::string(env) != "0");
}

ColdStart cold_start(bool universal, bool fallback, bool quiet) {
    ColdStart cold;
    cold.universal_fallback = fallback;
    if (!quiet) {
        const char* line = universal
                               ? "building the universal kernel (first time on this device; it is cached for the next "
                                 "render) ..."
                               : "building the kernels for this scene's features (first time for them; they are cached "
                                 "for the next render) ...";
        // std::endl: the line must be out before the compiler starts, whatever buffers stderr.
        cold.before_build = [line] { std::cerr << line << std::endl; };
    }
    return cold;
}

void build_for_next_time(const api::PreparedDevice& device, bool quiet) {
    auto start = [quiet](const char* kind, const std::string& entry) {
        const std::string trouble = start_background_build(command_line(), kind, entry);
        if (!trouble.empty() && !quiet) std::cerr << "warning: " << trouble << '\n';
    };
    if (!device.deferred_entry.empty()) {
        if (!quiet)
            std::cerr
                << "note: rendering with the universal kernel; this scene's own, faster kernels are being built in "
                   "the background for the next render\n";
        start(kBuildSpecialised, device.deferred_entry);
    }
    if (!device.universal_entry_missing.empty()) start(kBuildUniversal, device.universal_entry_missing);
}

}  // namespace luz::cli
