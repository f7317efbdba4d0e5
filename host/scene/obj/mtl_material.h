// How an MTL material becomes a Luz Material (the mapping is documented in
// docs/scene-format.md, "OBJ and MTL").
#pragma once

#include "scene/obj/mtl_scan.h"
#include "scene/scene.h"

#include <tiny_obj_loader.h>

#include <string>
#include <vector>

namespace luz {

struct MappedMaterial {
    Material material;         // texture left at -1: the caller loads texture_file
    std::string texture_file;  // map_Kd as written in the MTL, or ""
};

// `where` names the material's newmtl line in warnings ("box.mtl:12").
MappedMaterial map_mtl_material(const tinyobj::material_t& m, const MtlFacts& facts, const std::string& where,
                                std::vector<std::string>& warnings);

// The material of faces that name none (or a name no MTL defines): light grey, a soft highlight.
Material default_obj_material();

}  // namespace luz
