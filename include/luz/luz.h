// Luz as a library: the C++ API that the `luz` command (render, verify, info, bench) and the
// Python module use, and what an installed Luz gives other programs (find_package(Luz) -> Luz::luz).
// info.h (a scene's figures) and bench.h (the device benchmark), included below, are part of it.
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

#include <array>
#include <atomic>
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
    unsigned index = 0;    // what Settings::device may name ("0", "1", ...)
    std::string name;      // "pthread-skylake-avx512", "NVIDIA H100 ..."
    std::string platform;  // "Portable Computing Language"
    std::string type;      // "cpu", "gpu", "accelerator", "custom" or "other"
    unsigned compute_units = 0;
    std::uint64_t global_memory = 0;  // bytes
    bool fp64 = false;
    std::string driver;  // the driver's version ("3.1+debian")
};
// Every OpenCL device of every platform (empty when there is none).
LUZ_API std::vector<Device> devices();
// The devices a Settings::device spec names: "all", a comma-separated list, or one spec (an
// index, a name substring, "cpu", "gpu"; "": LUZ_DEVICE, else the first GPU, else the first
// device). A spec that matches no device is a user Error listing the devices.
LUZ_API std::vector<Device> choose_devices(const std::string& spec);
// The one device a spec names; a spec naming several ("all", "0,1") is a user Error.
LUZ_API Device choose_device(const std::string& spec);

// ---- scenes ---------------------------------------------------------------------------------
struct LoadOptions {
    double crease_deg = 30.0;  // OBJ: no smoothing of computed normals across sharper edges
    bool z_up = false;         // OBJ: the model's up axis is z (Blender, CAD) instead of y
    // OBJ: the image size its framing camera is made for (0: 640×480); give the size you will
    // render at (Settings::width, height), so that the model fills that frame.
    int frame_width = 0, frame_height = 0;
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
    static Scene from_json(const std::string& json, const std::string& name = "<json>",
                           const std::string& base_dir = ".");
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

// Pixels [x0, x1) × [y0, y1) of the full frame (Settings::crop).
struct Crop {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

enum class Engine { Kernels, Reference };
enum class Packets { Auto, On, Off };

// How the kernels are built and launched. The defaults are what a render should use; the others
// measure what a part of the design buys (the CLI's --general, --fast-math, ...; README).
struct KernelOptions {
    bool general = false;             // every feature compiled in, not only the scene's
    bool fast_math = false;           // -cl-fast-relaxed-math
    bool double_precision = false;    // the kernels compute in double (cl_khr_fp64)
    bool brute_force = false;         // every primitive for every ray, no BVH
    bool universal = false;           // the universal kernel (every feature, sized for any scene)
    bool primary_only = false;        // eye rays only, each pixel the diffuse colour of what it hits
    Packets packets = Packets::Auto;  // 4×4 sample packets: Auto = on CPU devices with float kernels
    int tile = 0;                     // tile edge in samples, one launch each; 0: the device's (64 CPU, 512 GPU)
};

// What overrides the scene's own values; every field left empty keeps the scene's.
struct Settings {
    int width = 0, height = 0;     // 0: the scene's (the vertical field of view stays)
    int samples = 0;               // N: N×N stratified samples per pixel (1: one through the centre)
    int max_depth = 0;             // the ray tree's depth, the eye ray counting 1
    std::optional<double> cutoff;  // secondary rays under this weight are not traced (0: off)
    std::optional<Vec3> eye, look_at, up;
    std::optional<double> fov_deg;  // vertical, in (0, 180)
    bool spd = false;               // the SPD testing profile (512×512 from corner rays, depth 5)
    bool alpha =
        false;  // Image's alpha: each pixel's coverage (the fraction of its eye rays that hit a surface), else 1

    std::string device;  // index, name substring, "cpu" or "gpu"; "": LUZ_DEVICE, else the first GPU, else the first
                         // device; "all" or a comma-separated list ("0,1", "gpu,cpu"): render() uses every device named
    bool use_cache = true;  // the kernels' binary cache (~/.cache/luz, LUZ_CACHE_DIR)
    // Called on the rendering thread after each finished tile (kernels) or row (reference) with
    // (done, total); returning false cancels: the render stops after the work in flight, the
    // rest of the image stays black and Stats::cancelled is set.
    std::function<bool(std::size_t done, std::size_t total)> progress;

    // Render only these pixels of the full frame (the camera stays the frame's): the Image is the
    // region's, its pixels those of the full render bit for bit. The kernels trace only the tiles
    // that cover it (Stats's rays are the region's); the reference renders the frame and cuts it.
    std::optional<Crop> crop;
    Engine engine = Engine::Kernels;  // what render() and Renderer render with
    int threads = 0;                  // the reference engine's threads (0: one per core)
    KernelOptions kernel;
    // Set (from a signal handler, another thread) to cancel as `progress` returning false does;
    // with a progress callback as well, it is looked at after each tile or row.
    const std::atomic<bool>* cancel = nullptr;
    bool progress_bar = false;  // a progress bar on stderr, when stderr is a terminal (the CLI's)
    // The first render of a feature set: when the scene's own kernels are not in the cache and
    // the cached universal kernel can stand in, render with it (the same image, somewhat slower)
    // instead of waiting for the build; Preparation says which cache entries are left to build
    // (the `luz` command builds them in a background process for the next render).
    bool universal_fallback = false;
    // Called just before kernels are compiled from source (seconds on PoCL): the wait to announce.
    std::function<void()> before_build;
};

// One device's share of a render on several (Stats::devices).
struct DeviceShare {
    unsigned index = 0;  // as Device::index (on its MPI rank's machine)
    std::string name;
    int rank = 0;            // the MPI rank it ran in (`mpirun luz render`; 0 otherwise)
    std::string host;        // that rank's host (MPI only)
    double mpi_seconds = 0;  // an MPI worker's device: of `seconds`, the time in MPI calls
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
    double mrays_per_s() const {
        return render_seconds > 0 ? static_cast<double>(total()) / render_seconds / 1e6 : 0.0;
    }
    std::string engine;                // "kernels" or "reference"
    std::string device;                // the device's name (several: their names, ", " between them)
    std::vector<DeviceShare> devices;  // several devices: each one's share (empty for one)
    std::string kernel;                // "specialised", "general" or "universal"
    bool cache_hit = false;
    bool cancelled = false;
    std::size_t pixels = 0;                       // those traced: Settings::crop's with the kernels, else the frame's
    std::size_t tiles_done = 0, tiles_total = 0;  // the kernels' tiles (or the reference's rows)
    double layout_seconds = 0;                    // preparing the device layout around the BVH (kernels)
    std::vector<std::string> warnings;            // e.g. a device that failed mid-render, by name
};

// Linear RGBA floats, width·height·4, row 0 at the top. Alpha is 1 (every pixel is rendered
// opaque; the background colour is the scene's) unless Settings::alpha asks for the coverage:
// 0 where a pixel's eye rays saw only the background, 1 where all hit a surface. RGB is never
// premultiplied.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba;
};

// ---- a render prepared, then run ----------------------------------------------------------
// What Renderer prepared: for logs and diagnostics (`luz render --verbose`); the wording of the
// text fields is not part of the API.
struct PreparedDevice {
    unsigned index = 0;
    std::string name, platform, driver;
    std::string kernel;       // "specialised", "general" or "universal"
    bool from_cache = false;  // the program came from the binary cache
    std::string cache_file;   // its cache entry
    double build_seconds = 0, upload_seconds = 0;
    std::string build_log;
    std::vector<std::string> warnings;  // the build's (e.g. no fp64 for a sphere that needs it)
    // Cache entries left to build for the next render (Settings::universal_fallback): the
    // scene's own kernels when the universal kernel stood in, the universal kernel when it was
    // looked for and missing.
    std::string deferred_entry, universal_entry_missing;
};

struct Preparation {
    std::vector<std::string> features;  // the feature analysis, one line each (kernels)
    std::size_t bvh_primitives = 0, bvh_nodes = 0, bvh_leaves = 0;
    int bvh_depth = 0;
    double bvh_sah_cost = 0, bvh_seconds = 0;
    double layout_seconds = 0;            // the device layout around the BVH
    std::string build_options;            // the first device's program: what the compiler got
    std::string kernel_source;            // and its assembled source
    std::uint64_t device_bytes = 0;       // the scene's device memory, per device
    std::vector<PreparedDevice> devices;  // empty for the reference engine
};

// A scene prepared to render with Settings::engine: the kernels' BVH, device upload and program
// (built or from the cache) on every device named, or the reference's BVH. render() may be
// called again (the same image); render(scene, settings) is Renderer(scene, settings).render().
class LUZ_API Renderer {
public:
    Renderer(const Scene& scene, const Settings& settings = {});
    ~Renderer();
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;

    Image render(Stats* stats = nullptr) const;
    const Preparation& preparation() const;

    struct Impl;
    const Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

// The scene with the settings applied, as both engines would render it: its resolution, sampling
// and camera (for checking the settings, and for the reference engine).
LUZ_API Scene apply(const Scene& scene, const Settings& settings);

// Renders with the OpenCL kernels on the chosen device, compiled for the scene's features
// (through the binary cache; the first render of a feature set builds them, seconds on PoCL),
// or with the reference when Settings::engine says so.
LUZ_API Image render(const Scene& scene, const Settings& settings = {}, Stats* stats = nullptr);
// Renders with the scalar double-precision reference (the oracle) on `threads` CPU threads
// (0: Settings::threads, else one per core); Settings::device, use_cache and kernel do not apply.
LUZ_API Image render_reference(const Scene& scene, const Settings& settings = {}, Stats* stats = nullptr,
                               int threads = 0);

// ---- verification ---------------------------------------------------------------------------
struct VerifyOptions {
    int pixels = 1000;  // pixels re-rendered by the reference (a seeded random sample)
    unsigned seed = 1;
    double min_psnr = 0;  // dB; 0: 60, or 50 when the scene refracts
    int worst = 5;        // how many of the sample's worst pixels VerifyResult::worst lists
};

// One sampled pixel, the kernels' colour against the reference's.
struct VerifyPixel {
    int x = 0, y = 0;
    double error = 0;  // the largest channel difference
    std::array<float, 3> kernel{}, reference{};
    bool fragile = false;       // a decision of its ray tree within float rounding of its boundary
    std::string cause, detail;  // fragile: which decision ("shadow edge", ...) and its figures
    bool unexplained() const { return !fragile && error > 1.0 / 255.0; }
};

struct VerifyResult {
    bool pass = false;
    std::size_t sampled = 0, fragile = 0, unexplained = 0;  // unexplained: over 1/255 and not fragile
    std::size_t non_finite = 0;                             // sampled pixels that are NaN or Inf
    std::uint64_t bad_samples = 0;                          // the kernels' NaN/Inf samples (written as black)
    double max_abs = 0, rmse = 0, psnr = 0;                 // over the sample
    int worst_x = 0, worst_y = 0;                           // where max_abs is
    double robust_psnr = 0;                                 // over its non-fragile pixels
    double min_psnr = 0;                                    // the threshold applied
    // The floors no fragile decision excuses (docs/crosscheck.md): the sampled pixels over 1/255,
    // explained or not (`over`, of which fraction_over is the share), against the most float
    // rounding explains (`over_floor` pixels), and the sample's PSNR against `psnr_floor`.
    std::size_t over = 0;
    double fraction_over = 0, over_floor = 0, psnr_floor = 0;
    bool within_floors = false;
    bool probe_pass = false;         // the verdict without the floors: every pixel over 1/255 explained
    double reference_seconds = 0;    // the reference's time for the sample
    std::vector<VerifyPixel> worst;  // VerifyOptions::worst of the sample, worst first
    std::string summary;             // one line
};

// `luz verify`: renders with the kernels (settings as render(); the whole frame, so no crop),
// re-renders a sample of pixels with the reference and judges the difference
// (docs/crosscheck.md, "luz verify").
LUZ_API VerifyResult verify(const Scene& scene, const Settings& settings = {}, const VerifyOptions& options = {},
                            Stats* stats = nullptr);
// The same with a prepared Renderer (Engine::Kernels, no crop): one render, judged.
LUZ_API VerifyResult verify(const Renderer& renderer, const VerifyOptions& options = {}, Stats* stats = nullptr);

}  // namespace luz::api

#include "luz/bench.h"  // luz::api::bench: the device benchmark (luz bench)
#include "luz/info.h"   // luz::api::info: what a scene holds (luz info)
