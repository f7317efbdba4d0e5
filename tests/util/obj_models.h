// Small OBJ models written as text by the tests: a box and a faceted cylinder (header-only, so
// that the device-free reference tests can use them without the engine's test library).
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <string>

namespace luz::test {

inline std::string obj_vertex(double x, double y, double z) {
    return "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
}

// An axis-aligned box from lo to hi, its six faces wound outwards.
inline std::string box_obj(glm::dvec3 lo, glm::dvec3 hi) {
    std::string obj;
    for (int i = 0; i < 8; ++i) obj += obj_vertex(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    return obj + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
}

// A cylinder of `sides` flat sides around the Y axis (radius 1, y from -1 to 1) with two caps,
// wound outwards. `sides_group` and `caps_group` are written before the sides and the caps as
// they are (e.g. "s 1\n", "s off\n", or "" for no smoothing statement).
inline std::string cylinder_obj(int sides, const std::string& sides_group, const std::string& caps_group) {
    std::string obj;
    for (int i = 0; i < sides; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / sides;
        obj += obj_vertex(std::cos(a), -1.0, -std::sin(a)) + obj_vertex(std::cos(a), 1.0, -std::sin(a));
    }
    // 1-based indices: vertex 2i + 1 on the bottom, 2i + 2 on the top, around the circle.
    const auto add = [&obj](int index) { obj.append(" ").append(std::to_string(index)); };
    obj += sides_group;
    for (int i = 0; i < sides; ++i) {
        const int j = (i + 1) % sides;
        obj += "f";
        for (const int index : {2 * i + 1, 2 * j + 1, 2 * j + 2, 2 * i + 2}) add(index);
        obj += "\n";
    }
    obj += caps_group;
    obj += "f";
    for (int i = 0; i < sides; ++i) add(2 * i + 2);
    obj += "\nf";
    for (int i = sides - 1; i >= 0; --i) add(2 * i + 1);
    return obj + "\n";
}

}  // namespace luz::test
