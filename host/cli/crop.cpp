#include "cli/crop.h"

#include "api/crop.h"

#include <cstdio>

namespace luz::cli {

bool parse_crop(const std::string& text, api::Crop& out) {
    int v[4];
    int consumed = 0;
    if (std::sscanf(text.c_str(), "%d,%d,%d,%d%n", &v[0], &v[1], &v[2], &v[3], &consumed) != 4 ||
        consumed != static_cast<int>(text.size()))
        return false;
    out = {v[0], v[1], v[2], v[3]};
    return true;
}

std::string check_crop_text(const std::string& text) {
    api::Crop c;
    return parse_crop(text, c) ? std::string() : "expected X0,Y0,X1,Y1 (four integers), not '" + text + "'";
}

void check_crop(const api::Crop& c, int width, int height) { api::check_crop(c, width, height, "--crop"); }

}  // namespace luz::cli
