// libFuzzer target: the native JSON reader. A UserError is the correct answer to bad input;
// anything else is a bug.
#include "scene/load.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        // Relative "obj" and "file" names resolve into a folder that does not exist.
        luz::parse_json_scene(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json",
                              "/nonexistent-luz-fuzz");
    } catch (const luz::UserError&) {
    }
    return 0;
}
