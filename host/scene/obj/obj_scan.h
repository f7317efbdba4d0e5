// A strict first pass over an OBJ text, before tinyobjloader builds the arrays.
//
// Why: tinyobjloader is lenient where Luz must not be. It reads non-numbers as 0, takes "v 1 2"
// as (1, 2, 0), reports out-of-range indices once for the whole file with the number of the
// last line, and its triangulator reads past the vertex array on bad indices. This pass checks
// every statement with its line number (counts and kinds of numbers, NaN/Inf, indices in
// range, unknown keywords) and records what the second pass needs: the line, size, material and
// smoothing group of every face in file order, and the mtllib files.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace luz {

struct ObjScan {
    std::size_t positions = 0, normals = 0, uvs = 0;
    std::vector<int> face_lines;            // per face, in file order
    std::vector<std::uint16_t> face_sizes;  // vertex count per face
    std::vector<int> face_material;         // index into material_names, or -1 (no usemtl yet)
    // Per face, its smoothing group: 0 for the faces before any `s` statement (one group,
    // smoothed), then one index per group number in order of first use; -1 for `s off` / `s 0`
    // (flat). Only computed normals follow the groups; faces with `vn` keep theirs.
    std::vector<int> face_smoothing;
    std::vector<std::string> material_names;  // usemtl names, in order of first use
    std::vector<int> material_lines;          // line of each name's first usemtl
    struct Library {
        std::string name;
        int line;
    };
    std::vector<Library> mtllibs;
    bool trailing_comments = false;  // some statement line ends in a '#' comment
    std::vector<std::string> warnings;
};

// Throws UserError "SOURCE:LINE: what is wrong".
ObjScan scan_obj(std::string_view text, const std::string& source);

}  // namespace luz
