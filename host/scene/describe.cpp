#include "describe.h"

#include <sstream>

namespace luz {

namespace {

std::string vec(const dvec3& v) {
    std::ostringstream s;
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

const char* sampling_name(const Camera& c) {
    switch (c.sampling) {
        case PixelSampling::Centre:
            return "centre";
        case PixelSampling::SpdCorners:
            return "spd-corners";
        case PixelSampling::Stratified:
            return "stratified";
    }
    return "?";
}

}  // namespace

std::vector<std::string> describe_scene(const Scene& scene) {
    std::vector<std::string> out;
    std::ostringstream s;
    auto line = [&] {
        out.push_back(s.str());
        s.str("");
    };

    s << "scene: " << scene.source;
    line();
    const Camera& c = scene.camera;
    s << "camera: " << c.width << "x" << c.height << ", fov " << c.fov_y_deg << " deg, eye " << vec(c.eye)
      << ", look_at " << vec(c.look_at) << ", up " << vec(c.up) << ", sampling " << sampling_name(c);
    if (c.sampling == PixelSampling::Stratified) s << " " << c.samples_per_axis << "x" << c.samples_per_axis;
    line();
    s << "objects: " << scene.spheres.size() << " spheres, " << scene.planes.size() << " planes, " << scene.cones.size()
      << " cones, " << scene.meshes.size() << " meshes";
    line();
    std::size_t with_normals = 0, with_uvs = 0;
    for (const Mesh& m : scene.meshes) {
        if (!m.triangle_normals.empty()) with_normals += m.triangles.size();
        if (!m.triangle_uvs.empty()) with_uvs += m.triangles.size();
    }
    s << "triangles: " << scene.triangle_count() << " (" << with_normals << " with vertex normals, " << with_uvs
      << " with uvs)";
    line();
    if (!scene.instances.empty()) {
        std::size_t stored = 0;
        for (const Prototype& p : scene.prototypes)
            for (const Mesh& m : p.meshes) stored += m.triangles.size();
        s << "instances: " << scene.instances.size() << " of " << scene.prototypes.size() << " meshes stored once ("
          << stored << " triangles stored, " << scene.instanced_triangle_count() << " drawn)";
        line();
    }
    std::size_t kinds[4] = {0, 0, 0, 0};
    for (const Light& l : scene.lights) ++kinds[static_cast<int>(l.kind)];
    s << "lights: " << scene.lights.size() << " (" << kinds[0] << " point, " << kinds[1] << " directional, " << kinds[2]
      << " rectangle, " << kinds[3] << " sphere); ambient " << vec(scene.ambient) << ", background "
      << vec(scene.background);
    line();
    s << "materials: " << scene.materials.size();
    line();
    std::size_t images = 0;
    for (const Texture& t : scene.textures) images += t.kind == TextureKind::Image;
    s << "textures: " << scene.textures.size() << " (" << images << " image, " << scene.textures.size() - images
      << " checker)";
    line();
    s << "ray tree: max depth " << scene.max_depth << ", cutoff " << scene.cutoff << ", shadows "
      << (scene.opaque_shadows ? "opaque" : "transmitted");
    line();
    s << "warnings: " << scene.warnings.size();
    line();
    return out;
}

std::size_t scene_host_bytes(const Scene& scene) {
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    std::size_t n = sizeof(Scene) + bytes(scene.lights) + bytes(scene.materials) + bytes(scene.textures) +
                    bytes(scene.spheres) + bytes(scene.planes) + bytes(scene.cones) + bytes(scene.meshes);
    for (const Texture& t : scene.textures) n += bytes(t.texels);
    n += bytes(scene.prototypes) + bytes(scene.instances);
    std::vector<const Mesh*> meshes;
    for (const Mesh& m : scene.meshes) meshes.push_back(&m);
    for (const Prototype& p : scene.prototypes)
        for (const Mesh& m : p.meshes) meshes.push_back(&m);
    for (const Mesh* mp : meshes)
        n += bytes(mp->positions) + bytes(mp->normals) + bytes(mp->uvs) + bytes(mp->triangles) +
             bytes(mp->triangle_normals) + bytes(mp->triangle_uvs);
    return n;
}

}  // namespace luz
