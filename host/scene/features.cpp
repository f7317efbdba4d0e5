#include "features.h"

#include <algorithm>
#include <sstream>

namespace luz {

namespace {

bool any_positive(const Color& c) { return c.r > 0.0 || c.g > 0.0 || c.b > 0.0; }

// Weights of the two secondary rays a material can spawn (the combination table of scene.h).
struct RayWeights {
    bool mirror = false;
    bool transmitted = false;
};

RayWeights secondary_rays(const Material& m) {
    const bool transmits = m.kt > 0.0 && m.transparency != Transparency::None &&
                           m.transparency != Transparency::Mask;
    RayWeights w;
    if (m.combine == CombineRule::Spd) {
        w.mirror = any_positive(m.kr);
        w.transmitted = m.kt > 0.0 && m.transparency == Transparency::Refractive;
        return w;
    }
    switch (m.transparency) {
    case Transparency::Interpolated:
    case Transparency::Refractive:
        w.mirror = any_positive(m.kr) && m.kt < 1.0;
        w.transmitted = transmits;
        break;
    case Transparency::Filtered:
        w.mirror = any_positive(m.kr);
        w.transmitted = transmits && any_positive(m.ot);
        break;
    case Transparency::None:
    case Transparency::Mask:
        w.mirror = any_positive(m.kr);
        break;
    }
    return w;
}

}  // namespace

SceneFeatures analyse_features(const Scene& scene) {
    SceneFeatures f;
    f.spheres = scene.spheres.size();
    f.planes = scene.planes.size();
    f.cones = scene.cones.size();
    f.triangles = scene.triangle_count();
    f.meshes = scene.meshes.size();
    f.materials = scene.materials.size();
    f.textures = scene.textures.size();
    f.sampling = scene.camera.sampling;
    f.max_depth = scene.max_depth;

    for (const Light& l : scene.lights) {
        switch (l.kind) {
        case LightKind::Point: ++f.point_lights; break;
        case LightKind::Directional: ++f.directional_lights; break;
        case LightKind::Rectangle: ++f.rectangle_lights; break;
        case LightKind::Sphere: ++f.sphere_lights; break;
        }
        if (l.kind != LightKind::Directional && !l.attenuation.is_none()) f.attenuation = true;
    }

    // Only materials that some object uses decide what the kernel must contain.
    std::vector<bool> used(scene.materials.size(), false);
    auto use = [&](int m) {
        if (m >= 0 && static_cast<std::size_t>(m) < used.size()) used[static_cast<std::size_t>(m)] = true;
    };
    for (const auto& s : scene.spheres) use(s.material);
    for (const auto& p : scene.planes) use(p.material);
    for (const auto& c : scene.cones) use(c.material);
    for (const auto& mesh : scene.meshes) {
        if (mesh.triangles.empty()) continue;
        use(mesh.material);
        const Material& m = scene.materials.at(static_cast<std::size_t>(mesh.material));
        const bool has_normals = !mesh.triangle_normals.empty();
        if (!has_normals || m.shading == MeshShading::Flat) f.flat = true;
        else if (m.shading == MeshShading::Gouraud) f.gouraud = true;
        else f.smooth = true;
    }

    const bool secondary_allowed = scene.max_depth > 1;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        if (!used[i]) continue;
        const Material& m = scene.materials[i];
        if (any_positive(m.ks)) (m.specular == SpecularModel::Phong ? f.phong : f.blinn) = true;
        if (m.combine == CombineRule::Spd) f.spd_combine = true;
        if (m.texture >= 0) {
            const Texture& t = scene.textures.at(static_cast<std::size_t>(m.texture));
            (t.kind == TextureKind::Image ? f.image_textures : f.checker_textures) = true;
        }
        if (m.kt > 0.0) {
            switch (m.transparency) {
            case Transparency::Mask: f.mask = true; break;
            case Transparency::Interpolated: f.interpolated = secondary_allowed || f.interpolated; break;
            case Transparency::Filtered: f.filtered = secondary_allowed || f.filtered; break;
            case Transparency::Refractive: f.refraction = secondary_allowed || f.refraction; break;
            case Transparency::None: break;
            }
            const bool lets_light_through =
                m.transparency != Transparency::None && m.transparency != Transparency::Mask &&
                (m.transparency != Transparency::Filtered || any_positive(m.ot));
            if (lets_light_through && !scene.opaque_shadows) f.transparent_shadows = true;
        }
        if (!secondary_allowed) continue;
        const RayWeights w = secondary_rays(m);
        if (w.mirror) f.reflection = true;
        f.max_branching = std::max(f.max_branching, int(w.mirror) + int(w.transmitted));
    }
    // Refraction reflects on total internal reflection, so a refractive scene needs the mirror
    // ray even when no material has kr > 0.
    if (f.refraction) f.reflection = true;
    f.cutoff = scene.cutoff > 0.0 && f.max_branching > 0;
    if (f.max_branching <= 1) f.ray_stack_depth = 1;
    else f.ray_stack_depth = 1 + (scene.max_depth - 1) * (f.max_branching - 1);
    return f;
}

std::vector<std::string> SceneFeatures::describe() const {
    auto yes = [](bool b) { return b ? "yes" : "no"; };
    std::vector<std::string> out;
    std::ostringstream s;
    s << "shapes: " << spheres << " spheres, " << planes << " planes, " << cones << " cones, "
      << triangles << " triangles in " << meshes << " meshes";
    out.push_back(s.str());
    s.str("");
    s << "lights: " << point_lights << " point, " << directional_lights << " directional, "
      << rectangle_lights << " rectangle, " << sphere_lights << " sphere; attenuation " << yes(attenuation);
    out.push_back(s.str());
    s.str("");
    s << "specular: phong " << yes(phong) << ", blinn " << yes(blinn) << "; combine: "
      << (spd_combine ? "spd" : "seed");
    out.push_back(s.str());
    s.str("");
    s << "rays: reflection " << yes(reflection) << ", refraction " << yes(refraction)
      << ", interpolated " << yes(interpolated) << ", filtered " << yes(filtered) << ", mask "
      << yes(mask) << ", transparent shadows " << yes(transparent_shadows) << ", cut-off " << yes(cutoff);
    out.push_back(s.str());
    s.str("");
    s << "mesh shading: flat " << yes(flat) << ", gouraud " << yes(gouraud) << ", phong " << yes(smooth)
      << "; textures: image " << yes(image_textures) << ", checker " << yes(checker_textures);
    out.push_back(s.str());
    s.str("");
    const char* sampling_name = sampling == PixelSampling::Centre       ? "centre"
                                : sampling == PixelSampling::SpdCorners ? "spd-corners"
                                                                        : "stratified";
    s << "ray tree: depth " << max_depth << ", branching " << max_branching << ", stack "
      << ray_stack_depth << "; sampling " << sampling_name;
    out.push_back(s.str());
    return out;
}

}  // namespace luz
