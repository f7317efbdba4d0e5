// luz::api::Scene and the devices (include/luz/luz.h) over host/scene and host/cl.
#include "api/scene_impl.h"

#include "cl/device.h"
#include "scene/load.h"

namespace luz::api {

std::string version() { return LUZ_VERSION; }

namespace {
Device device_of(const DeviceInfo& d) {
    return {d.index, d.name, d.platform_name, d.type, d.compute_units, d.global_memory, d.fp64, d.driver_version};
}
}  // namespace

std::vector<Device> devices() {
    return guarded([] {
        std::vector<Device> out;
        for (const DeviceInfo& d : list_devices()) out.push_back(device_of(d));
        return out;
    });
}

std::vector<Device> choose_devices(const std::string& spec) {
    return guarded([&] {
        std::vector<Device> out;
        for (const DeviceInfo& d : luz::choose_devices(spec)) out.push_back(device_of(d));
        return out;
    });
}

Device choose_device(const std::string& spec) {
    return guarded([&] { return device_of(luz::choose_device(spec)); });
}

namespace {
luz::LoadOptions load_options(const LoadOptions& o) {
    luz::LoadOptions l;
    l.crease_deg = o.crease_deg;
    l.up = o.z_up ? UpAxis::Z : UpAxis::Y;
    l.width = o.frame_width;
    l.height = o.frame_height;
    return l;
}
}  // namespace

Scene Scene::from_file(const std::string& path, const LoadOptions& options) {
    return guarded([&] {
        if (!(options.crease_deg >= 0.0 && options.crease_deg <= 180.0))
            throw UserError(path + ": the crease angle must be 0 to 180 degrees");
        if (options.frame_width < 0 || options.frame_height < 0)
            throw UserError(path + ": the frame size must be >= 0 (0: 640x480)");
        return Scene(std::make_shared<const Impl>(Impl{load_scene(path, load_options(options))}));
    });
}

Scene Scene::from_json(const std::string& json, const std::string& name, const std::string& base_dir) {
    return guarded([&] { return Scene(std::make_shared<const Impl>(Impl{parse_json_scene(json, name, base_dir)})); });
}

Scene Scene::default_scene() {
    return guarded([] { return Scene(std::make_shared<const Impl>(Impl{luz::default_scene()})); });
}

std::string Scene::source() const { return impl_->scene.source; }
int Scene::width() const { return impl_->scene.camera.width; }
int Scene::height() const { return impl_->scene.camera.height; }
std::vector<std::string> Scene::warnings() const { return impl_->scene.warnings; }

Scene apply(const Scene& scene, const Settings& settings) {
    return guarded([&] {
        return Scene(std::make_shared<const Scene::Impl>(Scene::Impl{
            apply_settings(scene.impl().scene, settings, [](const char* f) { return std::string("settings.") + f; })}));
    });
}

}  // namespace luz::api
