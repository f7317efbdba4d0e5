// libFuzzer target: the NFF reader. A UserError is the correct answer to bad input; anything
// else (a crash, a sanitizer report, another exception, a hang, a leak) is a bug.
#include "scene/load.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        luz::parse_nff_scene(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.nff");
    } catch (const luz::UserError&) {
    }
    return 0;
}
