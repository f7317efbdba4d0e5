// Wavefront OBJ/MTL: the strict scans (obj_scan, mtl_scan) check the text, tinyobjloader reads
// it, and this file turns the result into meshes (one per material), materials and textures.
#include "obj_import.h"

#include "geometry.h"
#include "image_texture.h"
#include "lexing.h"
#include "limits.h"
#include "line_scanner.h"
#include "mtl_material.h"
#include "mtl_scan.h"
#include "obj_scan.h"
#include "polygon.h"
#include "text_file.h"
#include "util/error.h"

#include <tiny_obj_loader.h>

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
        if (c == '\n' || c == '\r') in_comment = false;
        else if (c == '#') in_comment = true;
        if (in_comment) c = ' ';
    }
    return s;
}

struct LoadedMtl {
    std::vector<MappedMaterial> materials;
    std::map<std::string, int> by_name;  // first definition wins, as in tinyobjloader
};

LoadedMtl load_mtls(const std::vector<MtlSource>& mtls, std::vector<std::string>& warnings) {
    LoadedMtl out;
    for (const MtlSource& src : mtls) {
        MtlScan scan = scan_mtl(src.text, src.name);
        for (auto& w : scan.warnings) warnings.push_back(std::move(w));
        // tinyobjloader returns one unnamed material for a text without newmtl.
        if (scan.materials.empty()) continue;
        const std::string clean = without_comments(src.text);
        ViewBuffer buf(clean);
        std::istream in(&buf);
        std::map<std::string, int> map;
        std::vector<tinyobj::material_t> mats;
        std::string warn, err;
        tinyobj::LoadMtl(&map, &mats, &in, &warn, &err);
        if (!err.empty()) throw UserError(src.name + ": " + first_line(err));
        if (mats.size() != scan.materials.size()) {
            throw InternalError(src.name + ": tinyobjloader read " + std::to_string(mats.size()) + " materials, the scan " +
                                std::to_string(scan.materials.size()));
        }
        for (std::size_t i = 0; i < mats.size(); ++i) {
            const MtlFacts& facts = scan.materials[i];
            const std::string where = src.name + ":" + std::to_string(facts.line);
            if (out.by_name.count(facts.name)) {
                warnings.push_back(where + ": material " + quote_token(facts.name) + " is defined again; the first definition is used");
                continue;
            }
            out.by_name[facts.name] = static_cast<int>(out.materials.size());
            out.materials.push_back(map_mtl_material(mats[i], facts, where, warnings));
        }
    }
    return out;
}

// Builds one mesh per material from tinyobjloader's faces.
class MeshAssembler {
public:
    MeshAssembler(const tinyobj::attrib_t& a, const ObjScan& scan, const std::string& source)
        : a_(a), scan_(scan), source_(source) {}

    // Faces in file order, with the mesh (slot) each goes to.
    void add_face(std::size_t face, const tinyobj::index_t* idx, int n, int slot) {
        if (static_cast<std::size_t>(slot) >= meshes_.size()) meshes_.resize(static_cast<std::size_t>(slot) + 1);
        Building& b = meshes_[static_cast<std::size_t>(slot)];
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
            b.tris.push_back(t);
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

    void finish(ObjImport& out, const std::vector<int>& slot_material) {
        if (degenerate_ > 0) {
            out.warnings.push_back(UserError::located(source_, first_degenerate_,
                                                      "skipped " + std::to_string(degenerate_) +
                                                          " degenerate face(s) (no area); this is the first"));
        }
        if (self_intersecting_ > 0) {
            out.warnings.push_back(UserError::located(source_, first_self_intersecting_,
                                                      "skipped " + std::to_string(self_intersecting_) +
                                                          " self-intersecting face(s); this is the first"));
        }
        // Normals for faces without them: area-weighted over the whole OBJ, so that a vertex
        // shared by two materials gets one normal and the seam between them stays smooth.
        std::vector<dvec3> positions(a_.vertices.size() / 3);
        for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = position(static_cast<int>(i));
        bool any_missing = false;
        std::size_t zero_normals = 0;
        for (Building& b : meshes_) {
            for (Tri& t : b.tris) {
                for (int k = 0; k < 3; ++k) {
                    dvec3 n = t.vn[k] >= 0 ? normal(t.vn[k]) : dvec3(0.0);
                    if (t.vn[k] >= 0 && !normalize_safely(n)) {
                        ++zero_normals;
                        t.vn[0] = t.vn[1] = t.vn[2] = -1;  // the whole triangle takes computed ones
                    }
                }
                if (t.vn[0] < 0 || t.vn[1] < 0 || t.vn[2] < 0) any_missing = true;
            }
        }
        if (zero_normals > 0) {
            out.warnings.push_back(source_ + ": " + std::to_string(zero_normals) +
                                   " zero-length vertex normal(s) replaced by computed ones");
        }
        std::vector<dvec3> computed;
        if (any_missing) {
            std::vector<glm::ivec3> all;
            for (const Building& b : meshes_) {
                for (const Tri& t : b.tris) all.push_back({t.v[0], t.v[1], t.v[2]});
            }
            computed = area_weighted_normals(positions, all);
        }

        // Maps from OBJ indices to the current mesh's, reset after each mesh (only the entries
        // it touched, so that many materials over a big OBJ stay linear).
        std::vector<int> pmap(positions.size(), -1), nmap(a_.normals.size() / 3, -1), tmap(a_.texcoords.size() / 2, -1);
        std::vector<int> cmap(any_missing ? positions.size() : 0, -1);  // computed normals
        for (std::size_t s = 0; s < meshes_.size(); ++s) {
            Building& b = meshes_[s];
            if (b.tris.empty()) continue;
            Mesh mesh;
            mesh.material = slot_material[s];
            bool any_uv = false;
            for (const Tri& t : b.tris) any_uv |= t.vt[0] >= 0 && t.vt[1] >= 0 && t.vt[2] >= 0;
            int no_uv = -1;
            for (const Tri& t : b.tris) {
                glm::ivec3 p(0), n(0), uv(0);
                const bool has_n = t.vn[0] >= 0 && t.vn[1] >= 0 && t.vn[2] >= 0;
                const bool has_uv = t.vt[0] >= 0 && t.vt[1] >= 0 && t.vt[2] >= 0;
                for (int k = 0; k < 3; ++k) {
                    int& pm = pmap[static_cast<std::size_t>(t.v[k])];
                    if (pm < 0) {
                        pm = static_cast<int>(mesh.positions.size());
                        mesh.positions.push_back(positions[static_cast<std::size_t>(t.v[k])]);
                    }
                    p[k] = pm;
                    if (has_n) {
                        int& nm = nmap[static_cast<std::size_t>(t.vn[k])];
                        if (nm < 0) {
                            nm = static_cast<int>(mesh.normals.size());
                            dvec3 given = normal(t.vn[k]);
                            normalize_safely(given);  // zero-length ones were replaced above
                            mesh.normals.push_back(given);
                        }
                        n[k] = nm;
                    } else {
                        int& cm = cmap[static_cast<std::size_t>(t.v[k])];
                        if (cm < 0) {
                            cm = static_cast<int>(mesh.normals.size());
                            mesh.normals.push_back(computed[static_cast<std::size_t>(t.v[k])]);
                        }
                        n[k] = cm;
                    }
                    if (has_uv) {
                        int& tm = tmap[static_cast<std::size_t>(t.vt[k])];
                        if (tm < 0) {
                            tm = static_cast<int>(mesh.uvs.size());
                            const std::size_t i = static_cast<std::size_t>(t.vt[k]) * 2;
                            mesh.uvs.push_back({a_.texcoords[i], a_.texcoords[i + 1]});
                        }
                        uv[k] = tm;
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
                mesh.triangle_normals.push_back(n);
                if (any_uv) mesh.triangle_uvs.push_back(uv);
            }
            for (const Tri& t : b.tris) {
                for (int k = 0; k < 3; ++k) {
                    pmap[static_cast<std::size_t>(t.v[k])] = -1;
                    if (!cmap.empty()) cmap[static_cast<std::size_t>(t.v[k])] = -1;
                    if (t.vn[k] >= 0) nmap[static_cast<std::size_t>(t.vn[k])] = -1;
                    if (t.vt[k] >= 0) tmap[static_cast<std::size_t>(t.vt[k])] = -1;
                }
            }
            out.meshes.push_back(std::move(mesh));
        }
    }

private:
    struct Tri {
        int v[3], vn[3], vt[3];
    };
    struct Building {
        std::vector<Tri> tris;
    };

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
    std::vector<Building> meshes_;
    std::vector<dvec3> corners_;
    std::size_t degenerate_ = 0, self_intersecting_ = 0;
    int first_degenerate_ = 0, first_self_intersecting_ = 0;
};

}  // namespace

ObjImport import_obj(std::string_view obj_text, const std::string& source, const std::vector<MtlSource>& mtls,
                     const std::string& base_dir) {
    ObjImport out;
    const ObjScan scan = scan_obj(obj_text, source);
    out.warnings = scan.warnings;
    LoadedMtl lib = load_mtls(mtls, out.warnings);

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::string warn, err;
    {
        const std::string clean = scan.trailing_comments ? without_comments(obj_text) : std::string();
        ViewBuffer buf(scan.trailing_comments ? std::string_view(clean) : obj_text);
        std::istream in(&buf);
        if (!tinyobj::LoadObj(&attrib, &shapes, nullptr, &warn, &err, &in, nullptr, /*triangulate=*/false)) {
            throw UserError(source + ": " + first_line(err));
        }
    }
    if (attrib.vertices.size() / 3 != scan.positions || attrib.normals.size() / 3 != scan.normals ||
        attrib.texcoords.size() / 2 != scan.uvs) {
        throw InternalError(source + ": tinyobjloader and the scan disagree on the vertex counts");
    }

    // Material slots: one per usemtl name that an MTL defines, plus the default for the rest.
    std::vector<int> slot_of_name(scan.material_names.size(), -1);
    std::vector<int> slot_material;  // slot -> index into out.materials
    std::map<std::string, int> texture_of_path;
    int default_slot = -1;
    auto slot_for = [&](int name) -> int {
        if (name >= 0 && slot_of_name[static_cast<std::size_t>(name)] >= 0) return slot_of_name[static_cast<std::size_t>(name)];
        const auto it = name >= 0 ? lib.by_name.find(scan.material_names[static_cast<std::size_t>(name)]) : lib.by_name.end();
        if (it == lib.by_name.end()) {
            if (name >= 0) {
                out.warnings.push_back(UserError::located(source, scan.material_lines[static_cast<std::size_t>(name)],
                                                          "usemtl " + quote_token(scan.material_names[static_cast<std::size_t>(name)]) +
                                                              ": no MTL defines it; using the default material"));
            }
            if (default_slot < 0) {
                default_slot = static_cast<int>(slot_material.size());
                slot_material.push_back(static_cast<int>(out.materials.size()));
                out.materials.push_back(default_obj_material());
            }
            if (name >= 0) slot_of_name[static_cast<std::size_t>(name)] = default_slot;
            return default_slot;
        }
        MappedMaterial& mm = lib.materials[static_cast<std::size_t>(it->second)];
        Material m = mm.material;
        if (!mm.texture_file.empty()) {
            const std::string path = resolve_path(base_dir, mm.texture_file);
            auto [t, inserted] = texture_of_path.try_emplace(path, static_cast<int>(out.textures.size()));
            if (inserted) out.textures.push_back(load_image_texture(path, source + ": material " + quote_token(m.name) + ": map_Kd"));
            m.texture = t->second;
        }
        const int slot = static_cast<int>(slot_material.size());
        slot_material.push_back(static_cast<int>(out.materials.size()));
        out.materials.push_back(std::move(m));
        slot_of_name[static_cast<std::size_t>(name)] = slot;
        return slot;
    };

    MeshAssembler assembler(attrib, scan, source);
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        const tinyobj::mesh_t& mesh = shape.mesh;
        std::size_t offset = 0;
        for (const unsigned int fv : mesh.num_face_vertices) {
            if (face >= scan.face_sizes.size() || fv != scan.face_sizes[face] || offset + fv > mesh.indices.size()) {
                throw InternalError(source + ": tinyobjloader and the scan disagree on the faces");
            }
            assembler.add_face(face, &mesh.indices[offset], static_cast<int>(fv), slot_for(scan.face_material[face]));
            offset += fv;
            ++face;
        }
    }
    if (face != scan.face_sizes.size()) throw InternalError(source + ": tinyobjloader and the scan disagree on the face count");
    assembler.finish(out, slot_material);
    if (out.meshes.empty()) {
        throw UserError(source, 0, scan.face_sizes.empty() ? "no faces: nothing to draw" : "every face is degenerate: nothing to draw");
    }
    return out;
}

ObjImport import_obj_file(const std::string& path) {
    const std::string text = read_text_file(path);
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
                mtls.push_back({mtl_path, read_text_file(mtl_path)});
            } catch (const UserError& e) {
                warnings.push_back(UserError::located(path, lines.line(), "mtllib: " + std::string(e.what()) +
                                                                              "; its materials fall back to the default"));
            }
        }
    }
    ObjImport imp = import_obj(text, path, mtls, folder);
    imp.warnings.insert(imp.warnings.begin(), warnings.begin(), warnings.end());
    return imp;
}

}  // namespace luz
