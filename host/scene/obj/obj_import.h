// Wavefront OBJ/MTL geometry and materials, before they join a Scene: the OBJ loader turns one
// into a whole scene (with a camera and lights), the JSON loader places one as a mesh object.
#pragma once

#include "scene/load.h"
#include "scene/scene.h"

#include <string>
#include <string_view>
#include <vector>

namespace luz {

struct MtlSource {
    std::string name;  // for messages: "models/box.mtl"
    std::string text;
    std::string folder;  // where its map_Kd files resolve: the MTL's own folder
};

struct ObjImport {
    std::vector<Mesh> meshes;         // one per material used; Mesh::material indexes `materials`
    std::vector<Material> materials;  // Material::texture indexes `textures`
    std::vector<Texture> textures;
    std::vector<std::string> warnings;
};

// Parses an OBJ text and the MTL texts it may refer to (all of them are searched for the names
// `usemtl` uses; `mtllib` lines only say which files load_scene reads). Normals the OBJ lacks
// are computed by its smoothing groups with `crease_deg` (smooth_normals.h). Throws UserError
// "SOURCE:LINE: ..." (MTL errors name the MTL).
ObjImport import_obj(std::string_view obj_text, const std::string& source, const std::vector<MtlSource>& mtls,
                     double crease_deg);

// Reads the OBJ at `path` and every MTL file its `mtllib` lines name (relative to the OBJ's
// folder; a missing MTL is a warning and its materials fall back to the default).
ObjImport import_obj_file(const std::string& path, double crease_deg);

// The import as a whole scene, framed for options.up and the image size, lit by
// frame_obj_scene (obj_framing.h), validated.
Scene scene_from_obj(ObjImport&& imp, const std::string& source, const LoadOptions& options);

}  // namespace luz
