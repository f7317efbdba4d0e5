// The README's tour of the C++ API ("Installing, the C++ API and Python") as a program that
// compiles and runs against an installed Luz, so that the example a new user copies works:
//   luz_api_tour [SCENE]        (none: the default scene)
// Each step prints one line; any failure is a luz::api::Error (user(): bad input or settings).
#include <luz/luz.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    try {
        for (const luz::api::Device& d : luz::api::devices())
            std::printf("device %u: %s [%s], driver %s\n", d.index, d.name.c_str(), d.type.c_str(), d.driver.c_str());

        // A scene from a file (or from_json(text), default_scene()).
        const luz::api::Scene scene = argc > 1 ? luz::api::Scene::from_file(argv[1]) : luz::api::Scene::default_scene();
        luz::api::Settings s;  // width, height, samples, max_depth, cutoff, eye, look_at, up, fov_deg, spd, device, ...
        s.width = 64;
        s.height = 48;
        s.progress = [](std::size_t, std::size_t) { return true; };  // false cancels (or s.cancel: an atomic flag)
        luz::api::Stats stats;
        const luz::api::Image img = luz::api::render(scene, s, &stats);  // linear RGBA floats, row 0 at the top
        std::printf("render: %dx%d, %llu rays on %s\n", img.width, img.height,
                    static_cast<unsigned long long>(stats.total()), stats.device.c_str());

        // Only some pixels of the frame: bit for bit the full render's.
        luz::api::Settings part = s;
        part.crop = luz::api::Crop{16, 8, 48, 40};
        const luz::api::Image region = luz::api::render(scene, part);
        std::printf("crop: %dx%d of the %dx%d frame\n", region.width, region.height, img.width, img.height);

        // Prepared once (BVH, upload, kernels), then rendered again and again.
        const luz::api::Renderer r(scene, s);
        std::printf("prepared: the %s kernel, %zu BVH nodes\n", r.preparation().devices.at(0).kernel.c_str(),
                    r.preparation().bvh_nodes);
        r.render(&stats);

        // `luz verify`: the whole frame (no crop) against the reference on a sample of pixels.
        luz::api::VerifyOptions vo;
        vo.pixels = 200;
        const luz::api::VerifyResult v = luz::api::verify(r, vo);
        std::printf("verify: %s; worst pixel (%d, %d)%s\n", v.summary.c_str(), v.worst.at(0).x, v.worst.at(0).y,
                    v.worst.at(0).fragile ? (" fragile: " + v.worst.at(0).cause).c_str() : "");

        // `luz info`: what the scene holds.
        const luz::api::SceneInfo info = luz::api::info(scene);
        std::printf("info: %zu primitives, BVH depth %d, build options %s\n", info.primitives, info.bvh_depth,
                    info.build_options.c_str());

        // `luz bench`: here small and quick, on the first device alone (the command's default is
        // 512x512, every device, the fastest of 3).
        luz::api::BenchOptions bo;
        bo.device = "0";
        bo.size = 32;
        bo.repeat = 1;
        bo.verify_pixels = 100;
        for (const luz::api::BenchDevice& d : luz::api::bench(bo))
            std::printf("bench: %s, %zu of %zu scenes validated, score %.2f Mrays/s\n", d.device.name.c_str(),
                        d.validated, d.scenes.size(), d.score);
        return v.pass ? 0 : 3;
    } catch (const luz::api::Error& e) {
        std::fprintf(stderr, "luz_api_tour: %s\n", e.what());
        return e.user() ? 1 : 2;
    }
}
