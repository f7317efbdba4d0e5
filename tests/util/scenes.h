// The scenes every image cross-check covers: each example scene of scenes/ and each SPD scene of
// tests/scenes/spd/ (under apply_spd_profile, 512×512 from 513×513 corner rays). Loaded through
// LUZ_SOURCE_DIR, never the working directory.
#pragma once

#include "scene/scene.h"

#include <ostream>
#include <string>
#include <vector>

namespace luz::test {

struct CatalogueScene {
    std::string name;  // e.g. "seed/08-glass-tir", "spd/balls_s4"
    std::string path;  // relative to LUZ_SOURCE_DIR
    bool spd = false;  // apply_spd_profile
    int width = 0;     // 0: the scene's own resolution
    int height = 0;
};
inline void PrintTo(const CatalogueScene& s, std::ostream* os) { *os << s.name; }  // GoogleTest's name for it

// scenes/default.json, scenes/seed/*.json (sorted), tests/scenes/spd/*.nff (sorted).
std::vector<CatalogueScene> catalogue();

// Loaded, profiled, resized and validated.
Scene load_catalogue_scene(const CatalogueScene& s);

// The catalogue entry's file, relative to LUZ_SOURCE_DIR ("seed/08-glass-tir" ->
// "scenes/seed/08-glass-tir.json"); throws std::out_of_range for an unknown name.
std::string catalogue_path(const std::string& name);

// A name usable in a ctest/gtest name or a file name ("seed_08_glass_tir").
std::string identifier(const std::string& name);

// LUZ_SOURCE_DIR/<relative>
std::string source_path(const std::string& relative);

}  // namespace luz::test
