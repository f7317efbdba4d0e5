// Renders a scene (the default one, or the file given) through Luz's C++ API and prints what it
// got: the smallest program against an installed Luz (examples/embed/CMakeLists.txt).
//   luz_embed [SCENE [WIDTH HEIGHT]]
#include <luz/luz.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    try {
        const std::vector<luz::api::Device> devices = luz::api::devices();
        for (const auto& d : devices) std::printf("device %u: %s [%s]\n", d.index, d.name.c_str(), d.type.c_str());
        if (devices.empty()) {
            std::fprintf(stderr, "luz_embed: no OpenCL device\n");
            return 1;
        }
        const luz::api::Scene scene = argc > 1 ? luz::api::Scene::from_file(argv[1]) : luz::api::Scene::default_scene();
        luz::api::Settings settings;
        settings.width = argc > 3 ? std::atoi(argv[2]) : 64;
        settings.height = argc > 3 ? std::atoi(argv[3]) : 48;
        std::size_t calls = 0;
        settings.progress = [&calls](std::size_t, std::size_t) { return ++calls > 0; };
        luz::api::Stats stats;
        const luz::api::Image image = luz::api::render(scene, settings, &stats);
        double sum = 0;
        for (std::size_t i = 0; i < image.rgba.size(); i += 4)
            sum += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2];
        std::printf("luz %s: %s %dx%d on %s, %llu rays, %zu progress calls, mean %.6f\n", luz::api::version().c_str(),
                    scene.source().c_str(), image.width, image.height, stats.device.c_str(),
                    static_cast<unsigned long long>(stats.total()), calls, sum / (3.0 * image.width * image.height));
        return sum > 0 && calls > 0 ? 0 : 1;  // the default scene is not black
    } catch (const luz::api::Error& e) {
        std::fprintf(stderr, "luz_embed: %s\n", e.what());
        return e.user() ? 1 : 2;
    }
}
