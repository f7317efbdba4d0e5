#include "util/scenes.h"

#include "scene/load.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace luz::test {

namespace {

std::vector<std::string> files_in(const std::string& relative_dir, const std::string& extension) {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(source_path(relative_dir)))
        if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path().stem().string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

std::string source_path(const std::string& relative) { return std::string(LUZ_SOURCE_DIR) + "/" + relative; }

std::vector<CatalogueScene> catalogue() {
    std::vector<CatalogueScene> out;
    // The default scene is 640×480; half that keeps the test cheap and changes no convention.
    out.push_back({"default", "scenes/default.json", false, 320, 240});
    for (const std::string& stem : files_in("scenes/seed", ".json"))
        out.push_back({"seed/" + stem, "scenes/seed/" + stem + ".json", false, 0, 0});
    for (const std::string& stem : files_in("tests/scenes/spd", ".nff"))
        out.push_back({"spd/" + stem, "tests/scenes/spd/" + stem + ".nff", true, 0, 0});
    return out;
}

Scene load_catalogue_scene(const CatalogueScene& s) {
    Scene scene = load_scene(source_path(s.path));
    if (s.spd) apply_spd_profile(scene);
    if (s.width > 0) scene.camera.width = s.width;
    if (s.height > 0) scene.camera.height = s.height;
    validate_scene(scene);
    return scene;
}

std::string catalogue_path(const std::string& name) {
    for (const CatalogueScene& s : catalogue())
        if (s.name == name) return s.path;
    throw std::out_of_range("no catalogue scene " + name);
}

std::string identifier(const std::string& name) {
    std::string id = name;
    for (char& c : id)
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) c = '_';
    return id;
}

}  // namespace luz::test
