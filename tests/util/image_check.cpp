#include "util/image_check.h"

#include "image/image_io.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace luz::test {

std::size_t non_finite_values(const Image& image) {
    std::size_t n = 0;
    for (float v : image.rgb)
        if (!std::isfinite(v)) ++n;
    return n;
}

std::string output_file(const std::string& area, const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(LUZ_TEST_OUTPUT_DIR) / area;
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::string save_comparison(const std::string& area, const std::string& stem, const Image& kernel,
                            const Image& reference) {
    const std::string k = output_file(area, stem + ".kernel.exr");
    const std::string r = output_file(area, stem + ".reference.exr");
    const std::string d = output_file(area, stem + ".difference.png");
    write_image(k, kernel);
    write_image(r, reference);
    write_image(output_file(area, stem + ".kernel.png"), kernel);
    write_image(output_file(area, stem + ".reference.png"), reference);
    if (kernel.width == reference.width && kernel.height == reference.height)
        write_image(d, difference_image(kernel, reference, 16.0f));
    return "images: " + k + " " + r + " " + d + " (difference ×16; .png beside the .exr)";
}

::testing::AssertionResult images_agree(const std::string& area, const std::string& stem, const Image& kernel,
                                        const Image& reference, const ImageThresholds& limits, ErrorMetrics* out) {
    if (kernel.width != reference.width || kernel.height != reference.height)
        return ::testing::AssertionFailure() << stem << ": sizes differ";
    const ErrorMetrics m = compare_images(kernel, reference);
    if (out) *out = m;
    std::ostringstream why;
    const std::size_t bad_k = non_finite_values(kernel), bad_r = non_finite_values(reference);
    if (bad_k || bad_r) why << "non-finite values: kernel " << bad_k << ", reference " << bad_r << "; ";
    if (!(m.psnr >= limits.min_psnr)) why << "PSNR " << m.psnr << " dB < " << limits.min_psnr << "; ";
    if (!(m.max_abs <= limits.max_abs)) why << "max abs " << m.max_abs << " > " << limits.max_abs << "; ";
    if (!(m.fraction_over <= limits.max_fraction_over))
        why << "fraction over 1/255 " << m.fraction_over << " > " << limits.max_fraction_over << "; ";
    if (why.str().empty()) return ::testing::AssertionSuccess() << m.summary();
    return ::testing::AssertionFailure() << stem << ": " << why.str() << "(" << m.summary() << ")\n  "
                                         << save_comparison(area, stem, kernel, reference);
}

}  // namespace luz::test
