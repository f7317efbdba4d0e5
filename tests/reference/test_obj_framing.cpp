// The camera Luz frames an OBJ with, seen in the image: the whole model inside a tall or a wide
// image (the narrower field decides), and a Z-up model seen from the side with --up z. Images
// go to LUZ_TEST_OUTPUT_DIR/reference/ for a person to look at.
#include "builders.h"

#include "scene/load.h"
#include "util/obj_models.h"

#include <algorithm>
#include <string>

namespace luz {
namespace {

// The bounding box of the pixels that are not the background: x0, y0, x1, y1 (exclusive).
glm::ivec4 silhouette(const Image& image, const Scene& s) {
    glm::ivec4 box(image.width, image.height, 0, 0);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.pixel(x, y);
            const glm::vec3 background(s.background);
            if (p[0] == background.r && p[1] == background.g && p[2] == background.b) continue;
            box = glm::ivec4(std::min(box.x, x), std::min(box.y, y), std::max(box.z, x + 1), std::max(box.w, y + 1));
        }
    }
    return box;
}

Image render(const Scene& s, const std::string& name) {
    const Image image = ref::Renderer<double>(s).render();
    write_image(test::output_path(name), image);
    return image;
}

TEST(ObjFraming, ATallOrWideImageHoldsTheWholeModel) {
    const std::string cube = test::box_obj(glm::dvec3(-1), glm::dvec3(1));
    for (const glm::ivec2 size : {glm::ivec2(40, 160), glm::ivec2(160, 40)}) {
        LoadOptions o;
        o.width = size.x;
        o.height = size.y;
        const Scene s = parse_obj_scene(cube, "", "cube.obj", "", o);
        const Image image = render(s, "obj-framing-" + std::to_string(size.x) + "x" + std::to_string(size.y) + ".png");
        const glm::ivec4 box = silhouette(image, s);
        const std::string where = std::to_string(size.x) + "x" + std::to_string(size.y);
        // Nothing touches the border, and the model fills most of the narrower side (the
        // bounding sphere, 10 % smaller than the field, is wider than the cube's outline).
        EXPECT_GT(box.x, 0) << where;
        EXPECT_GT(box.y, 0) << where;
        EXPECT_LT(box.z, size.x) << where;
        EXPECT_LT(box.w, size.y) << where;
        const int narrow = std::min(size.x, size.y), extent = size.x < size.y ? box.z - box.x : box.w - box.y;
        EXPECT_GT(extent, narrow / 2) << where;
    }
}

TEST(ObjFraming, AZUpModelIsSeenFromTheSide) {
    // A tower four times as tall (in Z) as it is wide.
    const std::string tower = test::box_obj(glm::dvec3(-0.5, -0.5, 0), glm::dvec3(0.5, 0.5, 4));
    LoadOptions z_up;
    z_up.up = UpAxis::Z;
    z_up.width = z_up.height = 96;
    const Scene side = parse_obj_scene(tower, "", "tower.obj", "", z_up);
    const glm::ivec4 s = silhouette(render(side, "obj-framing-z-up.png"), side);
    // Taken as Y up, the same file lies on its side, its length running towards the camera.
    LoadOptions y_up = z_up;
    y_up.up = UpAxis::Y;
    const Scene lying = parse_obj_scene(tower, "", "tower.obj", "", y_up);
    const glm::ivec4 l = silhouette(render(lying, "obj-framing-z-up-as-y-up.png"), lying);
    const double side_ratio = double(s.w - s.y) / (s.z - s.x), lying_ratio = double(l.w - l.y) / (l.z - l.x);
    EXPECT_GT(side_ratio, 2.0) << "the tower stands upright in the image";
    EXPECT_LT(lying_ratio, 1.5) << "lying down, the tower is no taller than wide";
}

}  // namespace
}  // namespace luz
