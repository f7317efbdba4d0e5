// Turning the shared scene options into a Scene (load, profile, resolution) and a device.
#pragma once

#include "cli/commands.h"
#include "luz/luz.h"

#include <chrono>

namespace luz::cli {

// The overrides the options ask for, as the API takes them (--spd, --width, --samples, --eye, ...).
api::Settings settings_for(const SceneOptions& o);

// Loads through the API (api::Scene::from_file, or the default scene), applies settings_for(o)
// with the API's code, its errors naming the options ("--samples: ..."), validates; prints the
// loader's warnings unless quiet. `seconds` receives the load time, `parse_seconds` the part of
// it spent reading and converting the files (the rest: the overrides and validation).
api::Scene load_scene_for(const SceneOptions& o, double* seconds, double* parse_seconds = nullptr);

double seconds_since(std::chrono::steady_clock::time_point t);

}  // namespace luz::cli
