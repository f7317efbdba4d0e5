// libFuzzer target: the OBJ/MTL reader. The input is the OBJ text, then (after the first NUL
// byte, if any) the MTL text, so one input drives both parsers. A UserError is the correct
// answer to bad input; anything else is a bug.
#include "scene/load.h"
#include "util/error.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const std::size_t split = input.find('\0');
    const std::string_view obj = input.substr(0, split);
    const std::string_view mtl = split == std::string_view::npos ? std::string_view() : input.substr(split + 1);
    try {
        // No folder: a map_Kd the fuzzer invents names no file it could reach by accident.
        luz::parse_obj_scene(obj, mtl, "fuzz.obj", "/nonexistent-luz-fuzz");
    } catch (const luz::UserError&) {
    }
    return 0;
}
