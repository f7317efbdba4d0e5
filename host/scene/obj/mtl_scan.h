// A strict first pass over an MTL text, before tinyobjloader reads it (see obj_scan.h for why).
// Besides checking every statement it records what tinyobjloader loses: whether Ka, Ni, Tf
// and d/Tr were given, and the single-number colour form "Kd 0.5" (MTL: g = b = r;
// tinyobjloader reads (0.5, 0, 0)).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace luz {

struct MtlFacts {
    std::string name;
    int line = 0;  // of its newmtl
    bool has_ka = false, has_ni = false, has_tf = false, has_dissolve = false;
    bool has_texture_options = false;  // map_Kd with -o/-s/... (ignored by Luz)
    int texture_line = 0;              // of its (last) map_Kd
    // Colours written with one number, to be spread to g and b: Ka, Kd, Ks, Tf, Ke.
    bool grey_ka = false, grey_kd = false, grey_ks = false, grey_tf = false, grey_ke = false;
};

struct MtlScan {
    std::vector<MtlFacts> materials;  // in newmtl order (tinyobjloader's order)
    std::vector<std::string> warnings;
};

// Throws UserError "SOURCE:LINE: what is wrong".
MtlScan scan_mtl(std::string_view text, const std::string& source);

}  // namespace luz
