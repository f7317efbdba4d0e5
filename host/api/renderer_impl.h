// What a luz::api::Renderer holds (include/luz/luz.h), for the code inside Luz that renders
// through it in ways the public API does not offer: verify()'s and bench()'s judgement of the
// film, and `mpirun luz render`, whose tiles host/mpi's coordinator and workers hand out between the
// ranks (an MPI communicator and the ranks' roles are no part of the public API).
#pragma once

#include "api/scene_impl.h"
#include "api/watcher.h"
#include "reference/reference.h"
#include "render/device_set.h"

#include <functional>
#include <memory>
#include <optional>

namespace luz::api {

// How the prepared devices render the image instead of DeviceSet::render: as one MPI rank
// among several (host/cli/render_command.cpp).
using TileDistribution = std::function<luz::Image(const DeviceSet& set, KernelRenderStats& stats)>;

struct Renderer::Impl {
    Impl(const Scene& scene, const Settings& settings);

    Scene scene;                        // the caller's (kept: the engines may refer to it)
    std::optional<luz::Scene> applied;  // with the settings' overrides (none: the scene itself)
    Settings settings;
    int threads = 0;                                   // the reference's, resolved
    std::unique_ptr<Watcher> watch;                    // the engines hold its address
    std::unique_ptr<DeviceSet> set;                    // Engine::Kernels
    std::unique_ptr<ref::Renderer<double>> reference;  // Engine::Reference
    Preparation preparation;

    const luz::Scene& drawn() const { return applied ? *applied : scene.impl().scene; }
    const DeviceSet& devices() const { return *set; }

    // The film the engine made (linear RGB; alpha with Settings::alpha; the crop's region) and
    // its stats; `distribute` renders the tiles instead of DeviceSet::render (MPI). The caller
    // rethrows watch's exception afterwards.
    luz::Image film(Stats* stats, const TileDistribution* distribute = nullptr) const;
};

// The engine's film as the API's RGBA image (alpha 1 where the film has none).
Image rgba(const luz::Image& film);

// What Renderer::render makes before it becomes RGBA: the engine's film, its errors as
// api::Error and a callback's exception rethrown. `luz render` writes this film as it is: going
// through RGBA and back cost two more copies of the image (58 MB of fresh pages at 1080p, more
// than a tetra_s6 render's kernel time spends in its own page faults).
luz::Image render_film(const Renderer& renderer, Stats* stats);

}  // namespace luz::api
