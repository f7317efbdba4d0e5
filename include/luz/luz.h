// Luz as a library: the C++ API that the `luz` command's render path and the Python module use,
// and what an installed Luz gives other programs (find_package(Luz) -> Luz::luz).
//
//   luz::api::Scene scene = luz::api::Scene::from_file("scene.json");
//   luz::api::Settings settings;
//   settings.width = 640;
//   settings.height = 480;
//   luz::api::Stats stats;
//   luz::api::Image image = luz::api::render(scene, settings, &stats);  // RGBA float, row 0 at the top
//
// The header needs nothing but the standard library: the OpenCL, scene and image code stays
// inside libluz. Errors are luz::api::Error: `user()` for bad input (a scene file, a setting;
// the message names the file and, for NFF and OBJ, the line), else an internal error (an OpenCL
// failure naming the call).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#define LUZ_API __attribute__((visibility("default")))

namespace luz::api {

class LUZ_API Error : public std::runtime_error {
public:
    Error(const std::string& message, bool user) : std::runtime_error(message), user_(user) {}
    bool user() const { return user_; }  // bad input or settings (the CLI's exit 1), else internal (exit 2)

private:
    bool user_;
};

// The library's version, "0.1.0" (the CMake project's).
LUZ_API std::string version();

// ---- devices --------------------------------------------------------------------------------
struct Device {
    unsigned index = 0;     // what Settings::device may name ("0", "1", ...)
    std::string name;       // "pthread-skylake-avx512", "NVIDIA H100 ..."
    std::string platform;   // "Portable Computing Language"
    std::string type;       // "cpu", "gpu", "accelerator", "custom" or "other"
    unsigned compute_units = 0;
    std::uint64_t global_memory = 0;  // bytes
    bool fp64 = false;
};
// Every OpenCL device of every platform (empty when there is none).
LUZ_API std::vector<Device> devices();

// ---- scenes ---------------------------------------------------------------------------------
struct LoadOptions {
    double crease_deg = 30.0;  // OBJ: no smoothing of computed normals across sharper edges
    bool z_up = false;         // OBJ: the model's up axis is z (Blender, CAD) instead of y
};

struct Settings;
class Scene;
LUZ_API Scene apply(const Scene& scene, const Settings& settings);

// A loaded, validated scene. Cheap to copy (shared, immutable).
class LUZ_API Scene {
public:
    // .json, .nff or .obj by extension; relative paths inside resolve against its folder.
    static Scene from_file(const std::string& path, const LoadOptions& options = {});
    // The native JSON format (docs/scene-format.md) from a string; `name` is what messages call
    // it, `base_dir` where relative paths inside it (OBJ files, textures) resolve.
    static Scene from_json(const std::string& json, const std::string& name = "<json>", const std::string& base_dir = ".");
    // The scene `luz render` draws when given none.
    static Scene default_scene();

    std::string source() const;  // the file (or name) it came from
    int width() const;           // the scene's own resolution
    int height() const;
    std::vector<std::string> warnings() const;  // the loader's, one line each

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    friend Scene apply(const Scene& scene, const Settings& settings);
    explicit Scene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
    std::shared_ptr<const Impl> impl_;
};

// ---- rendering ------------------------------------------------------------------------------
struct Vec3 {
    double x = 0, y = 0, z = 0;
};

// What overrides the scene's own values; every field left empty keeps the scene's.
struct Settings {
    int width = 0, height = 0;        // 0: the scene's (the vertical field of view stays)
    int samples = 0;                  // N: N×N stratified samples per pixel (1: one through the centre)
    int max_depth = 0;                // the ray tree's depth, the eye ray counting 1
    std::optional<double> cutoff;     // secondary rays under this weight are not traced (0: off)
    std::optional<Vec3> eye, look_at, up;
    std::optional<double> fov_deg;    // vertical, in (0, 180)
    bool spd = false;                 // the SPD testing profile (512×512 from corner rays, depth 5)
    bool alpha = false;               // Image's alpha: each pixel's coverage (the fraction of its eye rays that hit a surface), else 1

    std::string device;               // index, name substring, "cpu" or "gpu"; "": LUZ_DEVICE, else the first GPU, else the first device;
                                      // "all" or a comma-separated list ("0,1", "gpu,cpu"): render() uses every device named
    bool use_cache = true;            // the kernels' binary cache (~/.cache/luz, LUZ_CACHE_DIR)
    // Called on the rendering thread after each finished tile (kernels) or row (reference) with
    // (done, total); returning false cancels: the render stops after the work in flight, the
    // rest of the image stays black and Stats::cancelled is set.
    std::function<bool(std::size_t done, std::size_t total)> progress;
};

// One device's share of a render on several (Stats::devices).
struct DeviceShare {
    unsigned index = 0;  // as Device::index
    std::string name;
    std::size_t tiles = 0;
    std::uint64_t rays = 0;  // every ray its tiles traced
    double seconds = 0;      // from the render's start to its last tile
    bool failed = false;     // an OpenCL error mid-render: its unfinished tiles were re-run on the others
};

struct Stats {
    std::uint64_t eye = 0, eye_hit = 0, shadow = 0, reflected = 0, refracted = 0;  // rays (docs: `--stats`)
    std::uint64_t total() const { return eye + shadow + reflected + refracted; }
    std::uint64_t bad_samples = 0;  // NaN or Inf colours written as black
    double bvh_seconds = 0, build_seconds = 0, upload_seconds = 0, render_seconds = 0;
    double mrays_per_s() const { return render_seconds > 0 ? static_cast<double>(total()) / render_seconds / 1e6 : 0.0; }
    std::string engine;  // "kernels" or "reference"
    std::string device;  // the device's name (several: their names, ", " between them)
    std::vector<DeviceShare> devices;  // several devices: each one's share (empty for one)
    std::string kernel;  // "specialised", "general" or "universal"
    bool cache_hit = false;
    bool cancelled = false;
};

// Linear RGBA floats, width·height·4, row 0 at the top. Alpha is 1 (every pixel is rendered
// opaque; the background colour is the scene's) unless Settings::alpha asks for the coverage:
// 0 where a pixel's eye rays saw only the background, 1 where all hit a surface. RGB is never
// premultiplied.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba;
};

// The scene with the settings applied, as both engines would render it: its resolution, sampling
// and camera (for checking the settings, and for the reference engine).
LUZ_API Scene apply(const Scene& scene, const Settings& settings);

// Renders with the OpenCL kernels on the chosen device, compiled for the scene's features
// (through the binary cache; the first render of a feature set builds them, seconds on PoCL).
LUZ_API Image render(const Scene& scene, const Settings& settings = {}, Stats* stats = nullptr);
// Renders with the scalar double-precision reference (the oracle) on `threads` CPU threads
// (0: one per core); Settings::device and use_cache do not apply.
LUZ_API Image render_reference(const Scene& scene, const Settings& settings = {}, Stats* stats = nullptr, int threads = 0);

// ---- verification ---------------------------------------------------------------------------
struct VerifyOptions {
    int pixels = 1000;     // pixels re-rendered by the reference (a seeded random sample)
    unsigned seed = 1;
    double min_psnr = 0;   // dB; 0: 60, or 50 when the scene refracts
};

struct VerifyResult {
    bool pass = false;
    std::size_t sampled = 0, fragile = 0, unexplained = 0;  // unexplained: over 1/255 and not fragile
    std::size_t non_finite = 0;
    double max_abs = 0, rmse = 0, psnr = 0;  // over the sample
    double robust_psnr = 0;                  // over its non-fragile pixels
    double min_psnr = 0;                     // the threshold applied
    std::string summary;                     // one line
};

// `luz verify`: renders with the kernels (settings as render()), re-renders a sample of pixels
// with the reference and judges the difference (docs/crosscheck.md, "luz verify").
LUZ_API VerifyResult verify(const Scene& scene, const Settings& settings = {}, const VerifyOptions& options = {},
                            Stats* stats = nullptr);

}  // namespace luz::api
