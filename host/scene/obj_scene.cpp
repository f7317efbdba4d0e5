// An OBJ file as a whole scene: its meshes and materials, a camera that frames it and a light rig.
#include "load.h"
#include "obj_framing.h"
#include "obj_import.h"

namespace luz {

Scene scene_from_obj(ObjImport&& imp, const std::string& source) {
    Scene scene;
    scene.source = source;
    scene.meshes = std::move(imp.meshes);
    scene.materials = std::move(imp.materials);
    scene.textures = std::move(imp.textures);
    scene.warnings = std::move(imp.warnings);
    frame_obj_scene(scene);
    validate_scene(scene);
    return scene;
}

Scene parse_obj_scene(std::string_view obj_text, std::string_view mtl_text, const std::string& source,
                      const std::string& base_dir) {
    std::vector<MtlSource> mtls;
    if (!mtl_text.empty()) mtls.push_back({source + ".mtl", std::string(mtl_text)});
    return scene_from_obj(import_obj(obj_text, source, mtls, base_dir), source);
}

}  // namespace luz
