// Parse once (issue 17): an OBJ file that several JSON objects place is read and converted once
// per crease angle, and the scene is the same as when every object read it itself.
#include "scene/json/json_scene.h"
#include "scene/load.h"
#include "scene/obj/obj_cache.h"
#include "scene/obj/obj_import.h"
#include "user_error.h"

#include <gtest/gtest.h>

#include <string>

namespace luz {
namespace {

const std::string kDir = LUZ_SOURCE_DIR "/tests/scene";

TEST(ObjCache, OneImportPerFileAndCreaseAngle) {
    ObjCache cache;
    const ObjImport& a = cache.get(ObjCache::file(kDir + "/data/fold.obj", 30.0));
    const ObjImport& b = cache.get(ObjCache::file(kDir + "/data/../data/fold.obj", 30.0));  // the same file
    const ObjImport& c = cache.get(ObjCache::file(kDir + "/data/fold.obj", 61.0));
    EXPECT_EQ(&a, &b) << "one file, one import";
    EXPECT_NE(&a, &c) << "another crease angle converts the file again";
    EXPECT_EQ(a.meshes.size(), c.meshes.size());
}

TEST(ObjCache, PrefetchedFilesEqualFilesReadInOrder) {
    ObjCache fetched, direct;
    const auto quads = ObjCache::file(kDir + "/data/two-quads.obj", 30.0);
    const auto fold = ObjCache::file(kDir + "/data/fold.obj", 30.0);
    fetched.prefetch({quads, fold, quads});
    for (const auto& f : {quads, fold}) {
        const ObjImport& p = fetched.get(f);
        const ObjImport& d = direct.get(f);
        ASSERT_EQ(p.meshes.size(), d.meshes.size());
        for (std::size_t i = 0; i < p.meshes.size(); ++i) {
            EXPECT_EQ(p.meshes[i].positions, d.meshes[i].positions);
            EXPECT_EQ(p.meshes[i].triangles, d.meshes[i].triangles);
            EXPECT_EQ(p.meshes[i].normals, d.meshes[i].normals);
        }
    }
}

TEST(ObjCache, AFailedPrefetchIsReportedWhenItsObjectIsRead) {
    ObjCache cache;
    const auto missing = ObjCache::file(kDir + "/data/missing.obj", 30.0);
    const auto fold = ObjCache::file(kDir + "/data/fold.obj", 30.0);
    EXPECT_NO_THROW(cache.prefetch({fold, missing}));
    EXPECT_NO_THROW(cache.get(fold));
    EXPECT_USER_ERROR(cache.get(missing), kDir + "/data/missing.obj", "cannot read");
}

Scene scene(const std::string& objects) {
    return parse_json_scene(R"({"lights": [{"type": "point", "position": [0, 5, 0]}], "objects": )" + objects + "}",
                            "t.json", kDir);
}

TEST(ObjCache, CopiesOfAFileAreTheSameAsOneCopyEach) {
    // Three placements of one file and one of another: each mesh equals the scene of that object
    // alone, its own transform baked in.
    const std::string a = R"({"type": "mesh", "obj": "data/two-quads.obj", "transform": {"translate": [0, 10, 0]}})";
    const std::string b = R"({"type": "mesh", "obj": "data/fold.obj", "transform": {"rotate": [0, 90, 0]}})";
    const std::string c = R"({"type": "mesh", "obj": "data/two-quads.obj", "transform": {"scale": 2}})";
    const std::string d = R"({"type": "mesh", "obj": "data/fold.obj", "crease_angle": 61})";
    // "instancing": false keeps the copies (two-quads.obj is placed twice: instances otherwise).
    const Scene all =
        parse_json_scene(R"({"instancing": false, "lights": [{"type": "point", "position": [0, 5, 0]}], "objects": [)" +
                             a + ", " + b + ", " + c + ", " + d + "]}",
                         "t.json", kDir);
    std::size_t next = 0;
    for (const std::string& one : {a, b, c, d}) {
        const Scene alone = scene("[" + one + "]");
        for (const Mesh& m : alone.meshes) {
            ASSERT_LT(next, all.meshes.size());
            const Mesh& got = all.meshes[next++];
            EXPECT_EQ(got.positions, m.positions) << one;
            EXPECT_EQ(got.normals, m.normals) << one;
            EXPECT_EQ(got.triangles, m.triangles) << one;
            EXPECT_EQ(got.triangle_normals, m.triangle_normals) << one;
        }
    }
    EXPECT_EQ(next, all.meshes.size());
}

TEST(ObjCache, AMissingFileIsReportedAtItsObjectAfterGoodCopies) {
    EXPECT_USER_ERROR(scene(R"([{"type": "mesh", "obj": "data/fold.obj"}, {"type": "mesh", "obj": "data/two-quads.obj"},
                                {"type": "mesh", "obj": "data/missing.obj"}])"),
                      "t.json: /objects/2/obj: ", "cannot read");
}

}  // namespace
}  // namespace luz
