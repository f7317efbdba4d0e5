// A sphere in front of the background, filling the middle of a 48×32 frame, with a mirror share
// so that secondary rays leave it too: what the --alpha and --crop tests render (one feature set,
// so that their kernels are built once for all of them in the shared test cache).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace luz::test {

// Written into `dir`; returns its name there.
inline std::string write_sphere_scene(const std::filesystem::path& dir) {
    std::ofstream(dir / "sphere.json")
        << R"({"camera": {"eye": [0, 0, 6], "look_at": [0, 0, 0], "fov": 30, "width": 48, "height": 32},
      "background": [0.2, 0.3, 0.4], "ambient": 0.1,
      "materials": {"m": {"kd": 0.6, "ks": 0.4, "ns": 20, "kr": 0.3}},
      "lights": [{"type": "point", "position": [-3, 5, 4], "intensity": 1}],
      "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}]})";
    return "sphere.json";
}

}  // namespace luz::test
