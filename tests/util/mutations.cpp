#include "util/mutations.h"

#include "util/scenes.h"
#include "util/test_dir.h"

#include "scene/load.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace luz::test {

const std::vector<Mutation>& mutations() {
    static const std::vector<Mutation> m = {
        {"phong_sign", "shade/lighting.h", "c = dot3(r, v);", "c = -dot3(r, v);", "seed/03-phong-vs-blinn",
         "the Phong cosine's sign flipped: the highlight moves to the far side"},
        {"light_index", "stages/shade.h", "return &s->lights[li];", "return &s->lights[0];", "seed/05-coloured-lights",
         "every light evaluated as light 0"},
        {"attenuation", "shade/lighting.h", "a.z * d * d;", "a.z * d;", "seed/04-attenuation",
         "the quadratic attenuation term linear in d"},
        // The push itself zeroed (not the distance: a zero distance still moves by the smallest
        // normal float, which clears a plane through the origin such as 02-diffuse's floor).
        {"no_offset", "geom/offset.h", "const real push = fmax(d, (real)1.17549435e-38f);",
         "const real push = 0.0f * fmax(d, (real)1.17549435e-38f);", "seed/02-diffuse",
         "spawned rays not offset (shadow acne)"},
        {"checker_parity", "shade/texture.h", "return parity ? R3(f4_xyz(tex->colour_b)) : R3(f4_xyz(tex->colour_a));",
         "return parity ? R3(f4_xyz(tex->colour_a)) : R3(f4_xyz(tex->colour_b));", "seed/13-textures",
         "the checker's colours swapped"},
        {"refraction_eta", "stages/trace.h", "const real eta = sf->entering ? 1.0f / m->ks.w : m->ks.w;",
         "const real eta = sf->entering ? m->ks.w : 1.0f / m->ks.w;", "seed/08-glass-tir",
         "the relative index inverted on entering and leaving"},
        {"blinn_half", "shade/lighting.h", "const real3 h = l + v;", "const real3 h = l - v;", "seed/03-phong-vs-blinn",
         "Blinn's halfway vector from L − V"},
        // The offset rule before the error bounds (4 ulps of |c| + r per coordinate, Wächter and
        // Binder's on the sphere's magnitude) on the ground sphere of radius 1e6 the kernels compute
        // in double: harmless at unit scale (4 ulps of 1), half a unit there, where the small
        // sphere's shadow detaches from it (issue 13: 27 dB).
        {"sphere_offset_old_rule", "stages/surface.h", "*err = sphere_fp64_point_error(p, *n, sp.w);",
         "*err = (fabs(r4_xyz(sp)) + (real3)(sp.w)) * LUZ_GAMMA(8);", "tests/scenes/hard/ground-sphere-1e6.json",
         "the spheres' spawned-ray offset by the old rule, 4 ulps of |c| + r (wrong at large scale only)"},
    };
    return m;
}

const Mutation& mutation(const std::string& name) {
    for (const Mutation& m : mutations())
        if (m.name == name) return m;
    throw std::runtime_error("no mutation named " + name);
}

std::string mutation_scene_path(const Mutation& m) {
    for (const CatalogueScene& c : catalogue())
        if (c.name == m.scene) return c.path;
    if (m.scene.size() > 5 && m.scene.compare(m.scene.size() - 5, 5, ".json") == 0) return m.scene;
    throw std::runtime_error("mutation " + m.name + ": " + m.scene + " is neither a catalogue scene nor a .json file");
}

Scene load_mutation_scene(const Mutation& m) {
    for (const CatalogueScene& c : catalogue())
        if (c.name == m.scene) return load_catalogue_scene(c);
    Scene scene = load_scene(source_path(mutation_scene_path(m)));
    validate_scene(scene);
    return scene;
}

namespace {

struct Span {
    std::size_t begin, end;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Where `what` occurs in `text` when spaces, tabs and line breaks are ignored on both sides,
// and only if it occurs exactly once: a mutation names a statement, and reformatting the kernels
// (scripts/format.sh) may move its spaces or break it over lines without changing its tokens.
// The span runs from the first to the last character of the match, so the text around it keeps
// its own spacing.
std::optional<Span> find_once_ignoring_spaces(const std::string& text, const std::string& what) {
    std::string packed;           // text without spaces
    std::vector<std::size_t> at;  // packed[i] is text[at[i]]
    for (std::size_t i = 0; i < text.size(); ++i)
        if (!is_space(text[i])) {
            packed.push_back(text[i]);
            at.push_back(i);
        }
    std::string needle;
    for (char c : what)
        if (!is_space(c)) needle.push_back(c);
    if (needle.empty()) return std::nullopt;
    const std::size_t first = packed.find(needle);
    if (first == std::string::npos || packed.find(needle, first + 1) != std::string::npos) return std::nullopt;
    return Span{at[first], at[first + needle.size() - 1] + 1};
}

}  // namespace

std::string apply_mutation(std::string text, const Mutation& m) {
    const std::optional<Span> at = find_once_ignoring_spaces(text, m.from);
    if (!at)
        throw std::runtime_error("mutation " + m.name + ": '" + m.from + "' is not in kernels/" + m.file +
                                 " exactly once (the kernels changed: update tests/util/mutations.cpp)");
    text.replace(at->begin, at->end - at->begin, m.to);
    return text;
}

std::string broken_kernels(const Mutation& m) {
    namespace fs = std::filesystem;
    // The running test's own folder: the image cross-check and the verify test both break the
    // same kernels and may run at once.
    const fs::path dir = own_test_dir("broken-kernels", true, m.name) / "kernels";
    fs::copy(fs::path(LUZ_SOURCE_DIR) / "kernels", dir, fs::copy_options::recursive);
    const fs::path file = dir / m.file;
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = apply_mutation(text.str(), m);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << s;
    if (!out) throw std::runtime_error("cannot write " + file.string());
    return dir.string();
}

}  // namespace luz::test
