#include "scene/obj/mtl_material.h"

#include <algorithm>

namespace luz {

namespace {

Color colour_of(const tinyobj::real_t c[3], bool grey) { return grey ? Color(c[0]) : Color(c[0], c[1], c[2]); }

}  // namespace

Material default_obj_material() {
    Material m;
    m.name = "default";
    m.ka = Color(0.8);
    m.kd = Color(0.8);
    m.ks = Color(0.2);
    m.ns = 32.0;
    m.shading = MeshShading::Phong;
    return m;
}

MappedMaterial map_mtl_material(const tinyobj::material_t& src, const MtlFacts& facts, const std::string& where,
                                std::vector<std::string>& warnings) {
    MappedMaterial out;
    Material& m = out.material;
    m.name = facts.name;
    m.kd = colour_of(src.diffuse, facts.grey_kd);
    // Without Ka the surface would be black wherever no light reaches; take Kd (as NFF does).
    m.ka = facts.has_ka ? colour_of(src.ambient, facts.grey_ka) : m.kd;
    m.ks = colour_of(src.specular, facts.grey_ks);
    m.ns = std::max(0.0, static_cast<double>(src.shininess));
    m.specular = SpecularModel::Phong;
    m.shading = MeshShading::Phong;

    const int illum = src.illum;
    // illum 0 (colour only) and 1 (ambient + diffuse) have no highlight.
    if (illum <= 1) m.ks = Color(0.0);
    // 3..7 trace a mirror ray weighted by Ks (5 and 7 ask for Fresnel, which the model lacks).
    if (illum >= 3 && illum <= 7) m.kr = colour_of(src.specular, facts.grey_ks);

    const double kt = facts.has_dissolve ? 1.0 - static_cast<double>(src.dissolve) : 0.0;
    const Color tf = colour_of(src.transmittance, facts.grey_tf);
    if (kt > 0.0) {
        m.kt = std::min(1.0, kt);
        if (illum == 6 || illum == 7) {
            m.transparency = Transparency::Refractive;
            m.ior = facts.has_ni && src.ior > 0.0 ? static_cast<double>(src.ior) : 1.5;
            if (!(facts.has_ni && src.ior > 0.0))
                warnings.push_back(where + ": refractive material " + m.name + " has no Ni > 0; using 1.5");
        } else if (facts.has_tf && tf != Color(1.0)) {
            m.transparency = Transparency::Filtered;
            m.ot = glm::clamp(tf, 0.0, 1.0);
        } else {
            m.transparency = Transparency::Interpolated;
        }
    } else if (illum == 6 || illum == 7) {
        warnings.push_back(where + ": material " + m.name + " asks for refraction (illum " + std::to_string(illum) +
                           ") but is opaque (d = 1): drawn as an opaque mirror");
    }

    const bool emits = src.emission[0] > 0.0 || src.emission[1] > 0.0 || src.emission[2] > 0.0;
    if (emits) {
        warnings.push_back(where + ": material " + m.name +
                           " has Ke (emission), which Luz ignores: surfaces do not emit; "
                           "add a light instead");
    }
    if (!src.diffuse_texname.empty()) {
        out.texture_file = src.diffuse_texname;
        if (facts.has_texture_options) {
            warnings.push_back(where + ": material " + m.name + ": map_Kd options (-o, -s, ...) are ignored");
        }
    }
    return out;
}

}  // namespace luz
