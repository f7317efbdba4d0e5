#include "image/image_files.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

namespace luz::test {

Image encoder_film(int width, int height) {
    std::vector<float> values = {
        -1.0f, -0.0f, 0.0f, 1e-9f, 0.0031308f, std::nextafter(0.0031308f, 1.0f), 0.5f, 1.0f, std::nextafter(1.0f, 0.0f),
        1.5f,  1e30f};
    // Both sides of every 8-bit boundary, in linear terms and in sRGB-encoded ones.
    for (int k = 0; k < 255; ++k) {
        const float edge = (k + 0.5f) / 255.0f;
        const float srgb_edge = edge <= 0.04045f ? edge / 12.92f : std::pow((edge + 0.055f) / 1.055f, 2.4f);
        for (float e : {edge, srgb_edge}) {
            values.push_back(std::nextafter(e, 0.0f));
            values.push_back(e);
            values.push_back(std::nextafter(e, 1.0f));
        }
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> any(0.0f, 1.0f);
    Image image(width, height);
    for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = i < values.size() ? values[i] : any(rng);
    std::shuffle(image.rgb.begin(), image.rgb.end(), rng);
    return image;
}

std::string file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

}  // namespace luz::test
