// An OBJ file as a whole scene: its meshes and materials, a camera that frames it and a light rig.
#include "scene/load.h"
#include "scene/obj/obj_framing.h"
#include "scene/obj/obj_import.h"

namespace luz {

Scene scene_from_obj(ObjImport&& imp, const std::string& source, const LoadOptions& options) {
    Scene scene;
    scene.source = source;
    scene.meshes = std::move(imp.meshes);
    scene.materials = std::move(imp.materials);
    scene.textures = std::move(imp.textures);
    scene.warnings = std::move(imp.warnings);
    frame_obj_scene(scene, options.up, options.width, options.height);
    validate_scene(scene);
    return scene;
}

Scene parse_obj_scene(std::string_view obj_text, std::string_view mtl_text, const std::string& source,
                      const std::string& base_dir, const LoadOptions& options) {
    std::vector<MtlSource> mtls;
    if (!mtl_text.empty()) mtls.push_back({source + ".mtl", std::string(mtl_text), base_dir});
    return scene_from_obj(import_obj(obj_text, source, mtls, options.crease_deg), source, options);
}

}  // namespace luz
