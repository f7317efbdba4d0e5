// `import luz`: the C++ API (include/luz/luz.h) for Python. Images are NumPy float32 arrays of
// shape (height, width, 4), linear RGBA, row 0 at the top; scenes are a file name, a dict in the
// native JSON format, or a luz.Scene. Bad input raises luz.Error (a RuntimeError) whose message
// names the file and, for NFF and OBJ, the line.
#include "luz/luz.h"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>

namespace py = pybind11;
using namespace luz::api;

namespace {

// None (the default scene), a path, a dict (the JSON format; relative paths inside resolve against the working
// directory, as Python's own open() would) or a luz.Scene. A path's OBJ camera frames the model for the
// size about to be rendered (`luz render x.obj --width W` alike).
Scene scene_of(const py::object& s, const py::kwargs& kw = {}) {
    if (s.is_none()) return Scene::default_scene();
    if (py::isinstance<Scene>(s)) return s.cast<Scene>();
    if (py::isinstance<py::dict>(s)) {
        const std::string text = py::module_::import("json").attr("dumps")(s).cast<std::string>();
        const std::string cwd = py::module_::import("os").attr("getcwd")().cast<std::string>();
        return Scene::from_json(text, "<dict>", cwd);
    }
    if (py::isinstance<py::str>(s) || py::hasattr(s, "__fspath__")) {
        // A bad size is left to the settings' own check, which names it.
        auto size = [&](const char* key) {
            return kw.contains(key) && !kw[key].is_none() ? std::max(0, kw[key].cast<int>()) : 0;
        };
        LoadOptions options;
        options.frame_width = size("width");
        options.frame_height = size("height");
        return Scene::from_file(py::module_::import("os").attr("fspath")(s).cast<std::string>(), options);
    }
    throw py::type_error("scene: expected a file name, a dict or a luz.Scene");
}

std::optional<Vec3> vec3_of(const py::object& o, const char* name) {
    if (o.is_none()) return std::nullopt;
    const auto v = o.cast<std::vector<double>>();
    if (v.size() != 3) throw py::value_error(std::string(name) + ": expected three numbers (x, y, z)");
    return Vec3{v[0], v[1], v[2]};
}

Settings settings_of(const py::kwargs& kw) {
    Settings s;
    for (const auto& [key, value] : kw) {
        const std::string k = key.cast<std::string>();
        if (k == "width")
            s.width = value.cast<int>();
        else if (k == "height")
            s.height = value.cast<int>();
        else if (k == "samples")
            s.samples = value.cast<int>();
        else if (k == "max_depth")
            s.max_depth = value.cast<int>();
        else if (k == "cutoff") {
            if (!value.is_none()) s.cutoff = value.cast<double>();
        } else if (k == "eye")
            s.eye = vec3_of(py::reinterpret_borrow<py::object>(value), "eye");
        else if (k == "look_at")
            s.look_at = vec3_of(py::reinterpret_borrow<py::object>(value), "look_at");
        else if (k == "up")
            s.up = vec3_of(py::reinterpret_borrow<py::object>(value), "up");
        else if (k == "fov") {
            if (!value.is_none()) s.fov_deg = value.cast<double>();
        } else if (k == "spd")
            s.spd = value.cast<bool>();
        else if (k == "alpha")
            s.alpha = value.cast<bool>();
        else if (k == "crop") {
            if (!value.is_none()) {
                const auto v = value.cast<std::vector<int>>();
                if (v.size() != 4) throw py::value_error("crop: expected four integers (x0, y0, x1, y1)");
                s.crop = Crop{v[0], v[1], v[2], v[3]};
            }
        } else if (k == "device")
            s.device = value.is_none() ? "" : py::str(value).cast<std::string>();
        else if (k == "use_cache")
            s.use_cache = value.cast<bool>();
        else if (k == "progress") {
            if (!value.is_none()) {
                auto fn = py::reinterpret_borrow<py::function>(value);
                // None or anything true goes on; False cancels.
                s.progress = [fn](std::size_t done, std::size_t total) {
                    py::gil_scoped_acquire gil;
                    const py::object r = fn(done, total);
                    return r.is_none() || r.cast<bool>();
                };
            }
        } else
            throw py::type_error("unexpected keyword argument '" + k + "'");
    }
    return s;
}

py::dict stats_dict(const Stats& s) {
    py::dict rays;
    rays["eye"] = s.eye, rays["eye_hit"] = s.eye_hit, rays["shadow"] = s.shadow;
    rays["reflected"] = s.reflected, rays["refracted"] = s.refracted, rays["total"] = s.total();
    py::dict seconds;
    seconds["bvh"] = s.bvh_seconds, seconds["build"] = s.build_seconds, seconds["upload"] = s.upload_seconds;
    seconds["render"] = s.render_seconds;
    py::dict d;
    d["engine"] = s.engine, d["device"] = s.device, d["rays"] = rays, d["seconds"] = seconds;
    d["mrays_per_s"] = s.mrays_per_s(), d["bad_samples"] = s.bad_samples, d["kernel"] = s.kernel;
    d["cache_hit"] = s.cache_hit, d["cancelled"] = s.cancelled, d["pixels_rendered"] = s.pixels;
    return d;
}

py::dict verify_dict(const VerifyResult& v) {
    py::list worst;
    for (const VerifyPixel& p : v.worst) {
        py::dict e;
        e["x"] = p.x, e["y"] = p.y, e["error"] = p.error, e["kernel"] = p.kernel, e["reference"] = p.reference;
        e["fragile"] = p.fragile, e["cause"] = p.cause, e["detail"] = p.detail, e["unexplained"] = p.unexplained();
        worst.append(e);
    }
    py::dict d;
    d["passed"] = v.pass, d["sampled"] = v.sampled, d["fragile"] = v.fragile, d["unexplained"] = v.unexplained;
    d["non_finite"] = v.non_finite, d["bad_samples"] = v.bad_samples;
    d["max_abs"] = v.max_abs, d["worst_xy"] = py::make_tuple(v.worst_x, v.worst_y), d["rmse"] = v.rmse,
    d["psnr"] = v.psnr;
    d["robust_psnr"] = v.robust_psnr, d["min_psnr"] = v.min_psnr;
    d["over"] = v.over, d["fraction_over"] = v.fraction_over, d["over_floor"] = v.over_floor,
    d["psnr_floor"] = v.psnr_floor;
    d["within_floors"] = v.within_floors, d["probe_pass"] = v.probe_pass, d["reference_seconds"] = v.reference_seconds;
    d["worst"] = worst, d["summary"] = v.summary;
    return d;
}

py::array_t<float> array_of(Image&& image) {
    py::array_t<float> out({image.height, image.width, 4});
    std::memcpy(out.mutable_data(), image.rgba.data(), image.rgba.size() * sizeof(float));
    return out;
}

// Every OpenCL device, as dicts.
py::list device_dicts() {
    py::list out;
    for (const Device& d : devices()) {
        py::dict e;
        e["index"] = d.index, e["name"] = d.name, e["platform"] = d.platform, e["type"] = d.type;
        e["compute_units"] = d.compute_units, e["global_memory"] = d.global_memory, e["fp64"] = d.fp64;
        e["driver"] = d.driver;
        out.append(e);
    }
    return out;
}

// luz.render: the image as an array, with the stats when asked.
py::object render_array(const py::object& scene, const std::string& engine, bool return_stats, int threads,
                        const py::kwargs& kw) {
    const Scene s = scene_of(scene, kw);
    const Settings settings = settings_of(kw);
    if (engine != "kernels" && engine != "reference")
        throw py::value_error("engine: expected 'kernels' or 'reference', not '" + engine + "'");
    Stats stats;
    Image image;
    {
        py::gil_scoped_release release;  // the reference's threads call progress, which takes the GIL
        image = engine == "reference" ? render_reference(s, settings, &stats, threads) : render(s, settings, &stats);
    }
    py::array_t<float> a = array_of(std::move(image));
    if (return_stats) return py::make_tuple(a, stats_dict(stats));
    return a;
}

// luz.verify: `luz verify`'s report as a dict.
py::dict verify_report(const py::object& scene, int pixels, unsigned seed, double min_psnr, int worst,
                       const py::kwargs& kw) {
    const Scene s = scene_of(scene, kw);
    const Settings settings = settings_of(kw);
    VerifyOptions o;
    o.pixels = pixels, o.seed = seed, o.min_psnr = min_psnr, o.worst = worst;
    VerifyResult v;
    {
        py::gil_scoped_release release;
        v = verify(s, settings, o);
    }
    return verify_dict(v);
}

// luz.info: `luz info` as a dict.
py::dict info_dict(const py::object& scene, const py::kwargs& kw) {
    const Scene s = apply(scene_of(scene, kw), settings_of(kw));
    const SceneInfo i = info(s);
    py::dict bvh;
    bvh["nodes"] = i.bvh_nodes, bvh["leaves"] = i.bvh_leaves, bvh["depth"] = i.bvh_depth;
    bvh["sah_cost"] = i.bvh_sah_cost, bvh["seconds"] = i.bvh_seconds;
    py::dict d;
    d["source"] = s.source(), d["width"] = s.width(), d["height"] = s.height();
    d["description"] = i.description, d["features"] = i.features, d["primitives"] = i.primitives, d["bvh"] = bvh;
    d["device_bytes"] = i.device_bytes, d["host_scene_bytes"] = i.host_scene_bytes,
    d["host_layout_bytes"] = i.host_layout_bytes;
    d["build_options"] = i.build_options;
    return d;
}

// luz.Error, a RuntimeError, for every luz::api::Error.
void bind_error(py::module_& m) {
    static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Error& e) {
            error(e.what());
        }
    });
}

void bind_scene(py::module_& m) {
    py::class_<Scene>(m, "Scene", "A loaded, validated scene")
        .def(py::init([](const py::object& s) { return scene_of(s); }), py::arg("scene"),
             "From a file name (.json, .nff, .obj) or a dict in the JSON format")
        .def_static("from_json", &Scene::from_json, py::arg("json"), py::arg("name") = "<json>",
                    py::arg("base_dir") = ".")
        .def_static("default", &Scene::default_scene, "The scene `luz render` draws when given none")
        .def_property_readonly("source", &Scene::source)
        .def_property_readonly("width", &Scene::width)
        .def_property_readonly("height", &Scene::height)
        .def_property_readonly("warnings", &Scene::warnings);
}

}  // namespace

PYBIND11_MODULE(_luz, m) {
    m.doc() = "Luz: an OpenCL Whitted ray tracer checked against a double-precision reference";
    m.attr("__version__") = version();
    bind_error(m);
    bind_scene(m);

    m.def("devices", &device_dicts,
          "Every OpenCL device, as dicts (index, name, platform, type, compute_units, global_memory, fp64, driver)");

    m.def(
        "render", &render_array, py::arg("scene") = py::none(), py::kw_only(), py::arg("engine") = "kernels",
        py::arg("return_stats") = false, py::arg("threads") = 0,
        "Renders to a float32 array (height, width, 4). Keywords: width, height, samples, max_depth, cutoff, eye, "
        "look_at, up, fov, spd, alpha (the 4th channel: coverage, else 1), crop=(x0, y0, x1, y1) (that region of the "
        "full frame, the same pixels), device, use_cache, progress(done, total) -> False cancels; engine 'kernels' or "
        "'reference'; return_stats=True returns (image, stats)");

    m.def(
        "verify", &verify_report, py::arg("scene") = py::none(), py::kw_only(), py::arg("pixels") = 1000,
        py::arg("seed") = 1u, py::arg("min_psnr") = 0.0, py::arg("worst") = 5,
        "`luz verify`: the kernels' image against the reference on a sample of pixels; the report `luz verify` prints "
        "as a dict: 'passed', the metrics, the floors and 'worst' (the worst pixels, worst first, each with its "
        "kernel and reference colours and, when fragile, the decision that explains it). Keywords as render()");

    m.def("info", &info_dict, py::arg("scene") = py::none(),
          "`luz info`: what the scene holds (with render()'s keywords applied) as a dict: description, features, "
          "primitives, bvh, device and host bytes, the kernels' build options");
}
