// `luz verify` on OBJ files as exporters write them: smoothing groups (flat `s off` faces beside
// smooth ones), the crease angle, a material whose texture is missing, a Z-up model and a tall
// image. The kernels must agree with the reference on every one (exit 0, PASS).
#include "util/luz_cli.h"
#include "util/obj_models.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace luz {
namespace {

using test::luz;
using test::LuzRun;
using test::quoted;

struct ObjCase {
    const char* name;
    std::string obj;
    std::string mtl;      // written beside the OBJ as case.mtl (the OBJ names it), or ""
    std::string options;  // added to the verify command line
};

void PrintTo(const ObjCase& c, std::ostream* os) { *os << c.name; }

// A textured quad facing the camera, its material's map_Kd file absent.
const std::string kTexturedQuad =
    "mtllib case.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl painted\nf 1/1 "
    "2/2 3/3 4/4\n";

class VerifyObj : public ::testing::TestWithParam<ObjCase> {};

TEST_P(VerifyObj, KernelsAgreeWithTheReference) {
    const ObjCase& c = GetParam();
    const std::filesystem::path dir = std::filesystem::path(LUZ_TEST_OUTPUT_DIR) / "verify-obj" / c.name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "case.obj", std::ios::binary) << c.obj;
    if (!c.mtl.empty()) std::ofstream(dir / "case.mtl", std::ios::binary) << c.mtl;
    const LuzRun r =
        luz("verify " + quoted((dir / "case.obj").string()) + " " + c.options + " --device cpu --pixels 500");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    FromTheWild, VerifyObj,
    ::testing::Values(
        // 16 sides (22.5° apart, smooth under the default crease of 30°), caps at 90° (sharp).
        ObjCase{"crease", test::cylinder_obj(16, "", ""), "", ""},
        ObjCase{"crease_180", test::cylinder_obj(16, "", ""), "", "--crease 180"},
        // Smooth sides, flat caps by their group: two meshes of one material.
        ObjCase{"smoothing_groups", test::cylinder_obj(16, "s 1\n", "s off\n"), "", "--crease 180"},
        ObjCase{"missing_texture", kTexturedQuad, "newmtl painted\nKd 0.8 0.3 0.2\nmap_Kd gone.png\n", ""},
        ObjCase{"z_up", test::box_obj(glm::dvec3(-0.5, -0.5, 0), glm::dvec3(0.5, 0.5, 4)), "", "--up z"},
        ObjCase{"tall_image", test::cylinder_obj(16, "", ""), "", "--width 60 --height 200"}),
    [](const ::testing::TestParamInfo<ObjCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace luz
