#include "util/device.h"

#include "cl/device.h"

#include <cstdlib>

namespace luz::test {

const Context& test_device() {
    static const Context ctx = [] {
        const char* spec = std::getenv("LUZ_TEST_DEVICE");
        return Context(choose_device(spec && *spec ? spec : "cpu"));
    }();
    return ctx;
}

RenderSettings test_settings() {
    RenderSettings s;
    s.progress = false;
    s.cache.enabled = true;
    s.cache.dir = LUZ_TEST_OUTPUT_DIR "/kernel-cache";
    s.kernel.render_only = true;
    return s;
}

RenderSettings stage_settings() {
    RenderSettings s = full_program_settings();
    s.kernel.packet_mode = PacketMode::Off;
    return s;
}

RenderSettings full_program_settings() {
    RenderSettings s = test_settings();
    s.kernel.render_only = false;
    return s;
}

}  // namespace luz::test
