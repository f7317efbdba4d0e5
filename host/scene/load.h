// Reading scenes: one entry point per format, and one that picks by file extension.
// Every loader returns a validated Scene or throws UserError with one line
// "FILE:LINE: what is wrong" (JSON: "FILE: /path/to/field: what is wrong").
#pragma once

#include "scene.h"

#include <string>
#include <string_view>

namespace luz {

// .json, .nff or .obj, by extension (case-insensitive). Relative paths inside a scene (OBJ files,
// textures) resolve against the scene file's folder, never the working directory.
Scene load_scene(const std::string& path);

// In-memory parsers (the fuzz targets call these). `source` names the input in messages;
// `base_dir` is where relative paths inside it resolve.
Scene parse_json_scene(std::string_view text, const std::string& source, const std::string& base_dir);
Scene parse_nff_scene(std::string_view text, const std::string& source);
Scene parse_obj_scene(std::string_view obj_text, std::string_view mtl_text, const std::string& source,
                      const std::string& base_dir);

// The scene `luz render` draws when given none (embedded in the binary from scenes/default.json).
Scene default_scene();

// Checks everything a loader cannot check locally (indices in range, unit vectors, camera
// vectors not parallel, ...); throws UserError naming `scene.source`. Loaders call it last.
void validate_scene(Scene& scene);

// The SPD testing procedure (spd/README.md): 512×512 from 513×513 corner rays averaged four per
// pixel, depth 5 counting the eye ray as 1, no weight cut-off.
void apply_spd_profile(Scene& scene);

}  // namespace luz
