// luz::api::bench_scenes and bench_scene (include/luz/bench.h): the standard scenes of
// `luz bench`, embedded in libluz from tests/scenes (SPD balls, teapot and tetra at their small
// sizes, and the Cornell box mesh), so that every luz benchmarks the same images whatever folder
// it runs in.
#include "api/scene_impl.h"

#include "scene/load.h"
#include "util/embedded.h"
#include "util/error.h"

#include <string_view>

extern const luz::EmbeddedFile luz_bench_scenes[];
extern const unsigned luz_bench_scenes_count;

namespace luz::api {

namespace {

std::string_view embedded(const std::string& name) {
    for (unsigned i = 0; i < luz_bench_scenes_count; ++i)
        if (name == luz_bench_scenes[i].name) return {luz_bench_scenes[i].text, luz_bench_scenes[i].size};
    throw InternalError("luz bench: " + name + " is not embedded in this library");
}

bool is_obj(const BenchScene& s) { return s.file.size() > 4 && s.file.compare(s.file.size() - 4, 4, ".obj") == 0; }

}  // namespace

std::vector<BenchScene> bench_scenes(int size) {
    const std::string wh = " --width " + std::to_string(size) + " --height " + std::to_string(size);
    std::vector<BenchScene> out;
    for (const char* spd : {"balls_s3", "teapot_s3", "tetra_s4"}) {
        const std::string file = std::string("tests/scenes/spd/") + spd + ".nff";
        out.push_back(BenchScene{std::string(spd).substr(0, std::string(spd).find('_')), file, file + " --spd" + wh});
    }
    const std::string obj = "tests/scenes/models/CornellBox-Original.obj";
    out.push_back(BenchScene{"cornell", obj, obj + wh});
    return out;
}

Scene bench_scene(const BenchScene& s, int size) {
    return guarded([&] {
        Settings settings;
        settings.width = settings.height = size;
        luz::Scene scene;
        if (is_obj(s)) {
            luz::LoadOptions options;  // the CLI's defaults, framed for the size as luz render frames it
            options.width = options.height = size;
            const std::string mtl = s.file.substr(0, s.file.size() - 4) + ".mtl";
            scene = parse_obj_scene(embedded(s.file), embedded(mtl), s.file, ".", options);
        } else {
            scene = parse_nff_scene(embedded(s.file), s.file);
            settings.spd = true;
        }
        return Scene::Impl::wrap(
            apply_settings(scene, settings, [](const char* f) { return std::string("luz bench: ") + f; }));
    });
}

}  // namespace luz::api
