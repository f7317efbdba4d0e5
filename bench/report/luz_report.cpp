// luz_report: the speed-against-error report (docs/bench.md). For any scene (default: the
// embedded default scene), sweeps the settings that trade time for accuracy and writes
// report-<name>.csv, .md and .png into the output folder.
//
//   build-bench/luz_report [SCENE] [--out DIR] [--name NAME] [--width W --height H] [--runs N]
//                          [--sweeps sampling,depth,cutoff,offset,precision,scaled]
//                          [--ref-light-samples N] [--ref-supersampling N] [--smoke]
#include "cl/device.h"
#include "report/report_output.h"
#include "report/sweeps.h"
#include "scene/load.h"
#include "util/error.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
            return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace luz;
    report::Options o;
    o.out_dir = std::string(LUZ_SOURCE_DIR) + "/docs";
    o.cache_dir = LUZ_BENCH_CACHE_DIR;
    CLI::App app{"luz_report: speed against error for one scene (docs/bench.md)"};
    app.add_option("scene", o.scene_path, "scene file (.json, .nff, .obj); default: the embedded default scene");
    app.add_option("--out", o.out_dir, "folder for report-<name>.csv/.md/.png")->capture_default_str();
    app.add_option("--name", o.name, "output file stem (default: the scene file's stem, or 'default')");
    app.add_option("--width", o.width, "image width (default: the scene's, scaled so the longer side is 320)");
    app.add_option("--height", o.height, "image height (with --width)");
    app.add_option("--runs", o.runs, "timed renders per setting; the median is reported")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    app.add_option("--sweeps", o.sweeps, "only these: sampling, depth, cutoff, offset, precision, scaled")
        ->delimiter(',');
    app.add_option("--ref-light-samples", o.ref_light_samples, "light samples of the light-sample sweep's reference")
        ->capture_default_str()
        ->check(CLI::Range(1, 1024));
    app.add_option("--ref-supersampling", o.ref_supersampling,
                   "N: the supersampling sweep's reference is N×N stratified")
        ->capture_default_str()
        ->check(CLI::Range(2, 16));
    app.add_option("--cache-dir", o.cache_dir, "the kernels' binary cache (absolute)")->capture_default_str();
    app.add_option("--device", o.device, "OpenCL device (as luz --device)")->capture_default_str();
    app.add_flag("--smoke", o.smoke, "the smallest sweep (depth 1..3) at 32×24, one run: a test that the tool works");
    CLI11_PARSE(app, argc, argv);
    // Paths inside the source tree are shown relative to it (the report is committed to docs/).
    const std::string root = std::string(LUZ_SOURCE_DIR) + "/";
    auto shown = [&](std::string s) { return s.rfind(root, 0) == 0 ? s.substr(root.size()) : s; };
    for (int i = 0; i < argc; ++i) o.command_line += (i ? " " : "") + shown(i ? argv[i] : "luz_report");
    try {
        for (const std::string& s : o.sweeps)
            if (s != "sampling" && s != "depth" && s != "cutoff" && s != "offset" && s != "precision" && s != "scaled")
                throw UserError("--sweeps: unknown sweep \"" + s + "\"");
        const auto start = std::chrono::steady_clock::now();
        Scene scene = o.scene_path.empty() ? default_scene() : load_scene(o.scene_path);
        if (o.name.empty())
            o.name = o.scene_path.empty() ? "default" : std::filesystem::path(o.scene_path).stem().string();
        if (o.smoke) {
            o.width = 32;
            o.height = 24;
            o.runs = 1;
        }
        if (o.width <= 0 || o.height <= 0) {
            const double k = 320.0 / std::max(scene.camera.width, scene.camera.height);
            o.width = std::max(1, static_cast<int>(std::lround(scene.camera.width * std::min(1.0, k))));
            o.height = std::max(1, static_cast<int>(std::lround(scene.camera.height * std::min(1.0, k))));
        }
        scene.camera.width = o.width;
        scene.camera.height = o.height;
        validate_scene(scene);

        Context ctx(choose_device(o.device));
        report::ReportContext rc;
        rc.scene_label = o.scene_path.empty()
                             ? "the default scene"
                             : shown(std::filesystem::absolute(o.scene_path).lexically_normal().string());
        rc.width = o.width;
        rc.height = o.height;
        rc.device = ctx.device_info().name + " (" + ctx.device_info().platform_version + ")";
        rc.machine = cpu_model() + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";

        {
            const Camera& cam = scene.camera;
            std::string sampling =
                cam.sampling == PixelSampling::Centre ? "1 ray per pixel (centre)"
                : cam.sampling == PixelSampling::SpdCorners
                    ? "SPD corner rays"
                    : std::to_string(cam.samples_per_axis) + "x" + std::to_string(cam.samples_per_axis) + " stratified";
            int area = 0, samples = 0;
            for (const Light& l : scene.lights)
                if (l.kind == LightKind::Rectangle || l.kind == LightKind::Sphere) {
                    ++area;
                    samples = std::max(samples, l.samples);
                }
            char cut[32];
            std::snprintf(cut, sizeof cut, "%g", scene.cutoff);
            rc.base = "depth " + std::to_string(scene.max_depth) + ", cut-off " + (scene.cutoff > 0 ? cut : "off") +
                      ", " + sampling + ", " + std::to_string(scene.lights.size()) + " lights (" +
                      std::to_string(area) + " area" + (area ? ", up to " + std::to_string(samples) + " samples" : "") +
                      ")";
        }
        std::vector<report::Measurement> m = report::run_sweeps(ctx, o, scene);
        report::mark_pareto(m);
        rc.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        std::filesystem::create_directories(o.out_dir);
        const std::string stem = (std::filesystem::path(o.out_dir) / ("report-" + o.name)).string();
        report::write_csv(stem + ".csv", m);
        report::write_markdown(stem + ".md", "report-" + o.name + ".png", o, rc, m);
        const std::string work =
            (std::filesystem::temp_directory_path() / ("luz-report-" + std::to_string(::getpid()))).string();
        report::write_plot(stem + ".png", work, rc, m);
        std::filesystem::remove_all(work);
        std::fprintf(stderr, "[luz_report] wrote %s.csv, .md and .png in %.0f s\n", stem.c_str(), rc.total_seconds);
        return 0;
    } catch (const UserError& e) {
        std::fprintf(stderr, "luz_report: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "luz_report: internal error: %s\n", e.what());
        return 2;
    }
}
