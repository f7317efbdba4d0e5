// What a luz::api::Scene holds (include/luz/luz.h), and the settings applied to a copy of it:
// the one place where the API's and the CLI's overrides (--width, --samples, --eye, ...) become
// scene values, so that both render the same scene for the same request.
#pragma once

#include "luz/luz.h"
#include "scene/scene.h"

#include <functional>

namespace luz::api {

struct Scene::Impl {
    luz::Scene scene;
    // An api::Scene of a scene the engine's own code made (the CLI's load, its overrides applied
    // with its option names).
    static Scene wrap(luz::Scene scene) { return Scene(std::make_shared<const Impl>(Impl{std::move(scene)})); }
};

// Whether the settings override anything of the scene (else it renders as it is, not copied).
bool overrides_scene(const Settings& settings);

// The scene with the settings applied and validated again. A setting out of range is a UserError
// naming it as `name(field)` calls it ("--samples" for the CLI, "settings.samples" for the API).
luz::Scene apply_settings(const luz::Scene& scene, const Settings& settings,
                          const std::function<std::string(const char* field)>& name);

// Runs f, turning the engine's exceptions into api::Error (user or internal).
template <class F>
auto guarded(F&& f) -> decltype(f());

}  // namespace luz::api

#include "api/guarded.h"
