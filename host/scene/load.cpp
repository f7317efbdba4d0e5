// load_scene (the format by extension) and the embedded default scene.
#include "load.h"

#include "scene/obj/obj_import.h"
#include "text_file.h"
#include "util/embedded.h"
#include "util/error.h"

#include <algorithm>
#include <filesystem>

extern const luz::EmbeddedFile luz_embedded_scenes[];
extern const unsigned luz_embedded_scenes_count;

namespace luz {

namespace {

// Messages must stay on one line whatever a library below wrote into them.
[[noreturn]] void rethrow_one_line(const UserError& e) {
    std::string s = e.what();
    for (char& c : s) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    throw UserError(s);
}

}  // namespace

std::string scene_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

Scene load_scene(const std::string& path, const LoadOptions& options) {
    try {
        const std::string ext = scene_extension(path);
        if (ext == ".json") return parse_json_scene(read_text_file(path), path, parent_folder(path), options);
        if (ext == ".nff") return parse_nff_scene(read_text_file(path), path);
        if (ext == ".obj") return scene_from_obj(import_obj_file(path, options.crease_deg), path, options);
        throw UserError(path + ": unknown scene format " +
                        (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
                        "; expected .json, .nff or .obj");
    } catch (const UserError& e) {
        rethrow_one_line(e);
    }
}

Scene default_scene() {
    for (unsigned i = 0; i < luz_embedded_scenes_count; ++i) {
        const EmbeddedFile& f = luz_embedded_scenes[i];
        if (std::string_view(f.name) == "scenes/default.json") {
            Scene s = parse_json_scene(std::string_view(f.text, f.size), "<default>", "");
            return s;
        }
    }
    throw InternalError("the default scene (scenes/default.json) is not embedded");
}

}  // namespace luz
