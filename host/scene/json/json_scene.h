// Internals of the native JSON loader, shared by its two halves: json_scene.cpp (the scene,
// camera, textures, materials and lights) and json_objects.cpp (the objects).
#pragma once

#include "scene/json/json_reader.h"
#include "scene/obj/obj_cache.h"
#include "scene/scene.h"

#include <map>
#include <set>
#include <string>

namespace luz {

struct JsonSceneBuilder {
    Scene& scene;
    std::string base_dir;                  // where relative file names resolve
    std::map<std::string, int> materials;  // name -> index into scene.materials
    std::map<std::string, int> textures;   // name -> index into scene.textures
    int default_material = -1;             // the built-in "default", created on first use
    double crease_deg = 30.0;              // OBJ objects without their own "crease_angle"
    ObjCache obj_files;                    // each OBJ file read once
    // Instancing (docs/scene-format.md, "Instances")
    bool instancing = true;                            // "instancing": false flattens every instance
    std::map<std::string, JsonNode> mesh_definitions;  // the top-level "meshes", by name
    std::set<std::string> used_definitions;            // names some instance draws
    std::map<std::string, int> prototypes;             // prototype key -> index into scene.prototypes
    std::map<std::string, int> obj_uses;               // "obj" objects per prototype key

    // The material an object names at `node` ("material": "name"), or the default one.
    int material_for(const JsonNode& object);
};

void read_json_mesh_definitions(const JsonNode& meshes, JsonSceneBuilder& builder);
void read_json_objects(const JsonNode& objects, JsonSceneBuilder& builder);

}  // namespace luz
