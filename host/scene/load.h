// Reading scenes: one entry point per format, and one that picks by file extension.
// Every loader returns a validated Scene or throws UserError with one line
// "FILE:LINE: what is wrong" (JSON: "FILE: /path/to/field: what is wrong").
#pragma once

#include "scene.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace luz {

enum class UpAxis : std::uint8_t { Y, Z };

// What the user chooses about reading meshes (luz render/verify/info --crease, --up).
struct LoadOptions {
    // OBJ normals that are computed do not smooth across an edge whose faces' normals are more
    // than this many degrees apart (0..180; 30 as Blender's auto-smooth). A JSON scene's OBJ
    // object may set its own ("crease_angle").
    double crease_deg = 30.0;
    // OBJ scenes: the model's up axis, for the camera that frames it (Y: the OBJ convention;
    // Z: Blender's, CAD's).
    UpAxis up = UpAxis::Y;
    // OBJ scenes: the image size the camera frames the model for; 0 keeps 640×480.
    int width = 0, height = 0;
};

// The extension that decides a file's format, in lower case (".obj").
std::string scene_extension(const std::string& path);

// .json, .nff or .obj, by extension (case-insensitive). Relative paths inside a scene (OBJ files,
// textures) resolve against the scene file's folder, never the working directory.
Scene load_scene(const std::string& path, const LoadOptions& options = {});

// In-memory parsers (the fuzz targets call these). `source` names the input in messages;
// `base_dir` is where relative paths inside it resolve (for OBJ: the MTL's map_Kd files).
Scene parse_json_scene(std::string_view text, const std::string& source, const std::string& base_dir,
                       const LoadOptions& options = {});
Scene parse_nff_scene(std::string_view text, const std::string& source);
Scene parse_obj_scene(std::string_view obj_text, std::string_view mtl_text, const std::string& source,
                      const std::string& base_dir, const LoadOptions& options = {});

// The scene `luz render` draws when given none (embedded in the binary from scenes/default.json).
Scene default_scene();

// Checks everything a loader cannot check locally (indices in range, unit vectors, camera
// vectors not parallel, ...); throws UserError naming `scene.source`. Loaders call it last.
void validate_scene(Scene& scene);

// The SPD testing procedure (spd/README.md): 512×512 from 513×513 corner rays averaged four per
// pixel, depth 5 counting the eye ray as 1, no weight cut-off.
void apply_spd_profile(Scene& scene);

}  // namespace luz
