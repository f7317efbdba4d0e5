// Wavefront OBJ/MTL: the strict scans (obj_scan, mtl_scan) check the text, tinyobjloader reads
// it, and this file turns the result into meshes (one per material), materials and textures.
#include "scene/obj/obj_import.h"

#include "scene/geometry.h"
#include "scene/image_texture.h"
#include "scene/lexing.h"
#include "scene/limits.h"
#include "scene/line_scanner.h"
#include "scene/obj/mtl_material.h"
#include "scene/obj/mtl_scan.h"
#include "scene/obj/obj_scan.h"
#include "scene/polygon.h"
#include "scene/smooth_normals.h"
#include "scene/text_file.h"
#include "util/error.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <filesystem>
#include <istream>
#include <map>
#include <streambuf>

namespace luz {

namespace {

// An istream over a text without copying it (std::ispanstream is C++23).
struct ViewBuffer : std::streambuf {
    explicit ViewBuffer(std::string_view text) {
        char* p = const_cast<char*>(text.data());  // read-only use: the get area is never written
        setg(p, p, p + text.size());
    }
};

std::string first_line(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    return line;
}

// '#' comments at the end of statements blanked out: tinyobjloader would read them as indices.
std::string without_comments(std::string_view text) {
    std::string s(text);
    bool in_comment = false;
    for (char& c : s) {
        if (c == '\n' || c == '\r')
            in_comment = false;
        else if (c == '#')
            in_comment = true;
        if (in_comment) c = ' ';
    }
    return s;
}

struct LoadedMaterial {
    MappedMaterial mapped;
    std::string texture_path;   // map_Kd resolved beside its MTL, or ""
    std::string texture_where;  // its map_Kd line, "box.mtl:7", for messages
};

struct LoadedMtl {
    std::vector<LoadedMaterial> materials;
    std::map<std::string, int> by_name;  // first definition wins, as in tinyobjloader
};

// A map_Kd file name as the MTL writes it, beside the MTL. Windows exporters write
// textures\wood.png: where that name is no file, the backslash is read as a folder separator.
std::string texture_beside(const std::string& folder, std::string name) {
    const std::string as_written = resolve_path(folder, name);
    if (name.find('\\') == std::string::npos || std::filesystem::exists(as_written)) return as_written;
    std::replace(name.begin(), name.end(), '\\', '/');
    return resolve_path(folder, name);
}

LoadedMtl load_mtls(const std::vector<MtlSource>& mtls, std::vector<std::string>& warnings) {
    LoadedMtl out;
    for (const MtlSource& src : mtls) {
        const std::string_view text = without_utf8_bom(src.text);
        MtlScan scan = scan_mtl(text, src.name);
        for (auto& w : scan.warnings) warnings.push_back(std::move(w));
        // tinyobjloader returns one unnamed material for a text without newmtl.
        if (scan.materials.empty()) continue;
        const std::string clean = without_comments(text);
        ViewBuffer buf(clean);
        std::istream in(&buf);
        std::map<std::string, int> map;
        std::vector<tinyobj::material_t> mats;
        std::string warn, err;
        tinyobj::LoadMtl(&map, &mats, &in, &warn, &err);
        if (!err.empty()) throw UserError(src.name + ": " + first_line(err));
        if (mats.size() != scan.materials.size()) {
            throw InternalError(src.name + ": tinyobjloader read " + std::to_string(mats.size()) +
                                " materials, the scan " + std::to_string(scan.materials.size()));
        }
        for (std::size_t i = 0; i < mats.size(); ++i) {
            const MtlFacts& facts = scan.materials[i];
            const std::string where = src.name + ":" + std::to_string(facts.line);
            if (out.by_name.count(facts.name)) {
                warnings.push_back(where + ": material " + quote_token(facts.name) +
                                   " is defined again; the first definition is used");
                continue;
            }
            out.by_name[facts.name] = static_cast<int>(out.materials.size());
            LoadedMaterial m{map_mtl_material(mats[i], facts, where, warnings), "", ""};
            if (!m.mapped.texture_file.empty()) {
                m.texture_path = texture_beside(src.folder, m.mapped.texture_file);
                m.texture_where = src.name + ":" + std::to_string(facts.texture_line);
            }
            out.materials.push_back(std::move(m));
        }
    }
    return out;
}

// A material's map_Kd texture: its index in out.textures, or -1 when the file does not exist
// (models are often shared without their textures): one warning per missing file, and the
// material is drawn untextured. Any other failure (not an image, too large) is an error.
int texture_for(const LoadedMaterial& m, std::map<std::string, int>& texture_of_path, ObjImport& out) {
    const auto [it, inserted] = texture_of_path.try_emplace(m.texture_path, -1);
    if (!inserted) return it->second;
    std::error_code ec;
    if (!std::filesystem::exists(m.texture_path, ec) && !ec) {
        out.warnings.push_back(m.texture_where + ": map_Kd: texture " + m.texture_path + " not found; material " +
                               quote_token(m.mapped.material.name) + " is drawn untextured");
        return -1;
    }
    it->second = static_cast<int>(out.textures.size());
    out.textures.push_back(load_image_texture(m.texture_path, m.texture_where + ": map_Kd"));
    return it->second;
}

// Builds the meshes from tinyobjloader's faces: per material, one mesh of the faces that have
// vertex normals (given or computed) and one of the flat faces (`s off` without `vn`).
class MeshAssembler {
public:
    MeshAssembler(const tinyobj::attrib_t& a, const ObjScan& scan, const std::string& source)
        : a_(a), scan_(scan), source_(source) {}

    // Faces in file order, with the mesh (slot) each goes to.
    void add_face(std::size_t face, const tinyobj::index_t* idx, int n, int slot) {
        if (static_cast<std::size_t>(slot) >= slots_.size()) slots_.resize(static_cast<std::size_t>(slot) + 1);
        std::vector<Tri>& tris = slots_[static_cast<std::size_t>(slot)];
        corners_.clear();
        for (int k = 0; k < n; ++k) corners_.push_back(position(idx[k].vertex_index));
        auto emit = [&](int i0, int i1, int i2) {
            const tinyobj::index_t c[3] = {idx[i0], idx[i1], idx[i2]};
            Tri t;
            for (int k = 0; k < 3; ++k) {
                t.v[k] = c[k].vertex_index;
                t.vn[k] = c[k].normal_index;
                t.vt[k] = c[k].texcoord_index;
            }
            t.group = scan_.face_smoothing[face];
            tris.push_back(t);
        };
        if (n == 3) {
            if (degenerate_triangle(corners_[0], corners_[1], corners_[2])) return skip_degenerate(face);
            emit(0, 1, 2);
            return;
        }
        const Triangulation tri = triangulate_polygon(corners_, -1.0);
        if (!tri.error.empty()) {
            if (tri.error.find("intersects") != std::string::npos) {
                if (self_intersecting_++ == 0) first_self_intersecting_ = scan_.face_lines[face];
                return;
            }
            return skip_degenerate(face);
        }
        for (const glm::ivec3& t : tri.triangles) emit(t.x, t.y, t.z);
    }

    void finish(ObjImport& out, const std::vector<int>& slot_material, double crease_deg) {
        if (degenerate_ > 0) {
            out.warnings.push_back(UserError::located(
                source_, first_degenerate_,
                "skipped " + std::to_string(degenerate_) + " degenerate face(s) (no area); this is the first"));
        }
        if (self_intersecting_ > 0) {
            out.warnings.push_back(UserError::located(
                source_, first_self_intersecting_,
                "skipped " + std::to_string(self_intersecting_) + " self-intersecting face(s); this is the first"));
        }
        replace_zero_normals(out);
        compute_missing_normals(crease_deg);

        pmap_.assign(a_.vertices.size() / 3, -1);
        nmap_.assign(a_.normals.size() / 3, -1);
        tmap_.assign(a_.texcoords.size() / 2, -1);
        cmap_.assign(computed_.normals.size(), -1);
        std::vector<const Tri*> shaded, flat;
        for (std::size_t s = 0; s < slots_.size(); ++s) {
            shaded.clear();
            flat.clear();
            for (const Tri& t : slots_[s]) (t.has_normals() || t.computed >= 0 ? shaded : flat).push_back(&t);
            emit_mesh(shaded, slot_material[s], out);
            emit_mesh(flat, slot_material[s], out);
        }
    }

private:
    struct Tri {
        int v[3], vn[3], vt[3];
        int group;          // smoothing group (ObjScan::face_smoothing)
        int computed = -1;  // index into computed_.triangles when its normals are computed
        bool has_normals() const { return vn[0] >= 0 && vn[1] >= 0 && vn[2] >= 0; }
    };

    // A zero-length vn makes the whole triangle take computed normals (or none, when flat).
    void replace_zero_normals(ObjImport& out) {
        std::size_t zero_normals = 0;
        for (std::vector<Tri>& tris : slots_) {
            for (Tri& t : tris) {
                for (int k = 0; k < 3; ++k) {
                    dvec3 n = t.vn[k] >= 0 ? normal(t.vn[k]) : dvec3(0.0);
                    if (t.vn[k] >= 0 && !normalize_safely(n)) {
                        ++zero_normals;
                        t.vn[0] = t.vn[1] = t.vn[2] = -1;
                    }
                }
            }
        }
        if (zero_normals > 0) {
            out.warnings.push_back(source_ + ": " + std::to_string(zero_normals) +
                                   " zero-length vertex normal(s) replaced by computed ones"
                                   " (flat where smoothing is off)");
        }
    }

    // Over the whole OBJ, so that a vertex shared by two materials gets one normal and the seam
    // between them stays smooth; faces with their own normals take part in the fans around
    // their vertices but keep what they have.
    void compute_missing_normals(double crease_deg) {
        bool any_missing = false;
        for (const std::vector<Tri>& tris : slots_)
            for (const Tri& t : tris) any_missing |= !t.has_normals() && t.group >= 0;
        if (!any_missing) return;
        std::vector<dvec3> positions(a_.vertices.size() / 3);
        for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = position(static_cast<int>(i));
        std::vector<glm::ivec3> all;
        std::vector<int> groups;
        for (std::vector<Tri>& tris : slots_) {
            for (Tri& t : tris) {
                if (!t.has_normals() && t.group >= 0) t.computed = static_cast<int>(all.size());
                all.push_back({t.v[0], t.v[1], t.v[2]});
                groups.push_back(t.group);
            }
        }
        computed_ = smooth_normals(positions, all, groups, crease_deg);
    }

    // Maps from OBJ indices to the mesh's, reset after each mesh (only the entries it touched,
    // so that many materials over a big OBJ stay linear).
    static int mapped(std::vector<int>& map, int obj_index, std::vector<int>& touched, std::size_t next) {
        int& m = map[static_cast<std::size_t>(obj_index)];
        if (m < 0) {
            m = static_cast<int>(next);
            touched.push_back(obj_index);
        }
        return m;
    }

    void emit_mesh(const std::vector<const Tri*>& tris, int material, ObjImport& out) {
        if (tris.empty()) return;
        Mesh mesh;
        mesh.material = material;
        bool any_uv = false;
        for (const Tri* t : tris) any_uv |= t->vt[0] >= 0 && t->vt[1] >= 0 && t->vt[2] >= 0;
        const bool shaded = tris.front()->has_normals() || tris.front()->computed >= 0;
        int no_uv = -1;
        std::vector<int> touched_p, touched_n, touched_t, touched_c;
        for (const Tri* t : tris) {
            glm::ivec3 p(0), n(0), uv(0);
            const bool has_uv = t->vt[0] >= 0 && t->vt[1] >= 0 && t->vt[2] >= 0;
            for (int k = 0; k < 3; ++k) {
                p[k] = mapped(pmap_, t->v[k], touched_p, mesh.positions.size());
                if (p[k] == static_cast<int>(mesh.positions.size())) mesh.positions.push_back(position(t->v[k]));
                if (t->has_normals()) {
                    n[k] = mapped(nmap_, t->vn[k], touched_n, mesh.normals.size());
                    if (n[k] == static_cast<int>(mesh.normals.size())) {
                        dvec3 given = normal(t->vn[k]);
                        normalize_safely(given);  // zero-length ones were replaced
                        mesh.normals.push_back(given);
                    }
                } else if (t->computed >= 0) {
                    const int c = computed_.triangles[static_cast<std::size_t>(t->computed)][k];
                    n[k] = mapped(cmap_, c, touched_c, mesh.normals.size());
                    if (n[k] == static_cast<int>(mesh.normals.size()))
                        mesh.normals.push_back(computed_.normals[static_cast<std::size_t>(c)]);
                }
                if (has_uv) {
                    uv[k] = mapped(tmap_, t->vt[k], touched_t, mesh.uvs.size());
                    if (uv[k] == static_cast<int>(mesh.uvs.size())) {
                        const std::size_t i = static_cast<std::size_t>(t->vt[k]) * 2;
                        mesh.uvs.push_back({a_.texcoords[i], a_.texcoords[i + 1]});
                    }
                } else if (any_uv) {
                    // The mesh has UVs but this face has none: (0, 0), one shared entry.
                    if (no_uv < 0) {
                        no_uv = static_cast<int>(mesh.uvs.size());
                        mesh.uvs.push_back({0.0, 0.0});
                    }
                    uv[k] = no_uv;
                }
            }
            mesh.triangles.push_back(p);
            if (shaded) mesh.triangle_normals.push_back(n);
            if (any_uv) mesh.triangle_uvs.push_back(uv);
        }
        for (int i : touched_p) pmap_[static_cast<std::size_t>(i)] = -1;
        for (int i : touched_n) nmap_[static_cast<std::size_t>(i)] = -1;
        for (int i : touched_t) tmap_[static_cast<std::size_t>(i)] = -1;
        for (int i : touched_c) cmap_[static_cast<std::size_t>(i)] = -1;
        out.meshes.push_back(std::move(mesh));
    }

    dvec3 position(int i) const {
        const std::size_t k = static_cast<std::size_t>(i) * 3;
        return {a_.vertices[k], a_.vertices[k + 1], a_.vertices[k + 2]};
    }
    dvec3 normal(int i) const {
        const std::size_t k = static_cast<std::size_t>(i) * 3;
        return {a_.normals[k], a_.normals[k + 1], a_.normals[k + 2]};
    }
    void skip_degenerate(std::size_t face) {
        if (degenerate_++ == 0) first_degenerate_ = scan_.face_lines[face];
    }

    const tinyobj::attrib_t& a_;
    const ObjScan& scan_;
    const std::string& source_;
    std::vector<std::vector<Tri>> slots_;
    std::vector<dvec3> corners_;
    CornerNormals computed_;
    std::vector<int> pmap_, nmap_, tmap_, cmap_;
    std::size_t degenerate_ = 0, self_intersecting_ = 0;
    int first_degenerate_ = 0, first_self_intersecting_ = 0;
};

struct TinyObj {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
};

// tinyobjloader's reading of a text the scan has passed, checked against the scan's counts.
TinyObj read_with_tinyobj(std::string_view obj_text, const ObjScan& scan, const std::string& source) {
    TinyObj obj;
    std::string warn, err;
    const std::string clean = scan.trailing_comments ? without_comments(obj_text) : std::string();
    ViewBuffer buf(scan.trailing_comments ? std::string_view(clean) : obj_text);
    std::istream in(&buf);
    if (!tinyobj::LoadObj(&obj.attrib, &obj.shapes, nullptr, &warn, &err, &in, nullptr, /*triangulate=*/false)) {
        throw UserError(source + ": " + first_line(err));
    }
    if (obj.attrib.vertices.size() / 3 != scan.positions || obj.attrib.normals.size() / 3 != scan.normals ||
        obj.attrib.texcoords.size() / 2 != scan.uvs) {
        throw InternalError(source + ": tinyobjloader and the scan disagree on the vertex counts");
    }
    return obj;
}

// Material slots: one per usemtl name that an MTL defines, plus the default for the rest, each
// made (with its texture) the first time a face uses it.
class MaterialSlots {
public:
    MaterialSlots(const ObjScan& scan, const LoadedMtl& lib, const std::string& source, ObjImport& out)
        : scan_(scan), lib_(lib), source_(source), out_(out), slot_of_name_(scan.material_names.size(), -1) {}

    // The slot of the usemtl name `name` indexes (-1: none given).
    int slot_for(int name) {
        if (name < 0) return default_slot();
        int& slot = slot_of_name_[static_cast<std::size_t>(name)];
        if (slot >= 0) return slot;
        const std::string& used = scan_.material_names[static_cast<std::size_t>(name)];
        const auto it = lib_.by_name.find(used);
        if (it == lib_.by_name.end()) {
            out_.warnings.push_back(
                UserError::located(source_, scan_.material_lines[static_cast<std::size_t>(name)],
                                   "usemtl " + quote_token(used) + ": no MTL defines it; using the default material"));
            return slot = default_slot();
        }
        const LoadedMaterial& lm = lib_.materials[static_cast<std::size_t>(it->second)];
        Material m = lm.mapped.material;
        if (!lm.texture_path.empty()) m.texture = texture_for(lm, texture_of_path_, out_);
        return slot = add_slot(std::move(m));
    }

    const std::vector<int>& slot_material() const { return slot_material_; }

private:
    int default_slot() {
        if (default_slot_ < 0) default_slot_ = add_slot(default_obj_material());
        return default_slot_;
    }
    int add_slot(Material m) {
        slot_material_.push_back(static_cast<int>(out_.materials.size()));
        out_.materials.push_back(std::move(m));
        return static_cast<int>(slot_material_.size()) - 1;
    }

    const ObjScan& scan_;
    const LoadedMtl& lib_;
    const std::string& source_;
    ObjImport& out_;
    std::vector<int> slot_of_name_;
    std::vector<int> slot_material_;  // slot -> index into out.materials
    std::map<std::string, int> texture_of_path_;
    int default_slot_ = -1;
};

// tinyobjloader's faces, in file order, to the assembler, each with its material's slot.
void add_faces(const TinyObj& obj, const ObjScan& scan, const std::string& source, MaterialSlots& slots,
               MeshAssembler& assembler) {
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : obj.shapes) {
        const tinyobj::mesh_t& mesh = shape.mesh;
        std::size_t offset = 0;
        for (const unsigned int fv : mesh.num_face_vertices) {
            if (face >= scan.face_sizes.size() || fv != scan.face_sizes[face] || offset + fv > mesh.indices.size()) {
                throw InternalError(source + ": tinyobjloader and the scan disagree on the faces");
            }
            assembler.add_face(face, &mesh.indices[offset], static_cast<int>(fv),
                               slots.slot_for(scan.face_material[face]));
            offset += fv;
            ++face;
        }
    }
    if (face != scan.face_sizes.size())
        throw InternalError(source + ": tinyobjloader and the scan disagree on the face count");
}

}  // namespace

ObjImport import_obj(std::string_view obj_text, const std::string& source, const std::vector<MtlSource>& mtls,
                     double crease_deg) {
    ObjImport out;
    obj_text = without_utf8_bom(obj_text);
    const ObjScan scan = scan_obj(obj_text, source);
    out.warnings = scan.warnings;
    const LoadedMtl lib = load_mtls(mtls, out.warnings);
    const TinyObj obj = read_with_tinyobj(obj_text, scan, source);
    MaterialSlots slots(scan, lib, source, out);
    MeshAssembler assembler(obj.attrib, scan, source);
    add_faces(obj, scan, source, slots, assembler);
    assembler.finish(out, slots.slot_material(), crease_deg);
    if (out.meshes.empty()) {
        throw UserError(
            source, 0,
            scan.face_sizes.empty() ? "no faces: nothing to draw" : "every face is degenerate: nothing to draw");
    }
    return out;
}

ObjImport import_obj_file(const std::string& path, double crease_deg) {
    const std::string file = read_text_file(path);
    const std::string_view text = without_utf8_bom(file);
    // mtllib names come from the scan inside import_obj too; a light pass here finds them first.
    std::vector<MtlSource> mtls;
    std::vector<std::string> warnings;
    const std::string folder = parent_folder(path);
    LineScanner lines(text);
    while (lines.next_line()) {
        if (lines.token() != "mtllib") continue;
        for (std::string_view name = lines.token(); !name.empty(); name = lines.token()) {
            const std::string mtl_path = resolve_path(folder, std::string(name));
            try {
                mtls.push_back({mtl_path, read_text_file(mtl_path), parent_folder(mtl_path)});
            } catch (const UserError& e) {
                warnings.push_back(UserError::located(
                    path, lines.line(),
                    "mtllib: " + std::string(e.what()) + "; its materials fall back to the default"));
            }
        }
    }
    ObjImport imp = import_obj(text, path, mtls, crease_deg);
    imp.warnings.insert(imp.warnings.begin(), warnings.begin(), warnings.end());
    return imp;
}

}  // namespace luz
