#include "image/png_file.h"

#include "image/encoding.h"
#include "image/file_error.h"

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace luz {

namespace {

// libpng reports an error by calling on_png_error, which must not return: it longjmps back to
// the setjmp of the function that made the png struct. Those functions therefore create no
// object with a destructor after their setjmp (their buffers come from the caller).
struct PngTrouble {
    char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
    auto* trouble = static_cast<PngTrouble*>(png_get_error_ptr(png));
    std::snprintf(trouble->message, sizeof trouble->message, "%s", message);
    png_longjmp(png, 1);
}

// Warnings are about ancillary chunks (a bad gamma, a long text): nothing the image depends on.
void on_png_warning(png_structp, png_const_charp) {}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Row y of the image as 8-bit samples, or 16-bit ones in PNG's byte order (big-endian): RGB, or
// RGBA when the image has alpha. Alpha is a coverage, never sRGB-encoded (PNG's rule).
void encode_row(const Image& image, int y, int bit_depth, bool linear, unsigned char* out) {
    const float* in = image.pixel(0, y);
    const float* alpha = image.has_alpha() ? &image.alpha[static_cast<std::size_t>(y) * image.width] : nullptr;
    const std::size_t channels = alpha ? 4 : 3;
    for (std::size_t x = 0; x < static_cast<std::size_t>(image.width); ++x) {
        for (std::size_t c = 0; c < channels; ++c) {
            const std::size_t i = x * channels + c;
            const float v = c < 3 ? in[x * 3 + c] : alpha[x];
            const bool lin = linear || c == 3;
            if (bit_depth == 8) {
                out[i] = encode_8bit(v, lin);
            } else {
                const std::uint16_t e = encode_16bit(v, lin);
                out[2 * i] = static_cast<unsigned char>(e >> 8);
                out[2 * i + 1] = static_cast<unsigned char>(e & 0xff);
            }
        }
    }
}

bool write_rows(std::FILE* file, const Image& image, int bit_depth, bool linear, unsigned char* row,
                PngTrouble& trouble) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &trouble, on_png_error, on_png_warning);
    if (!png) {
        std::snprintf(trouble.message, sizeof trouble.message, "libpng cannot start");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    // zlib level 2 with its default strategy (libpng's own default for filtered rows,
    // Z_FILTERED, compresses renders worse). OpenImageIO's level 6, which Luz used before, took
    // 136 ms of a 1024² render's PNG (as long as the render); level 2 took 35 ms for a file 31 %
    // larger; on five renders, 2–4.6× faster for files 10–41 % larger (docs/bench.md, start-up).
    png_set_compression_level(png, 2);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), bit_depth,
                 image.has_alpha() ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
        encode_row(image, y, bit_depth, linear, row);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

bool read_rows(std::FILE* file, std::size_t max_pixels, PngContents& out, std::vector<unsigned char>& bytes,
               std::vector<png_bytep>& rows, PngTrouble& trouble) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &trouble, on_png_error, on_png_warning);
    if (!png) {
        std::snprintf(trouble.message, sizeof trouble.message, "libpng cannot start");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, file);
    png_read_info(png, info);
    const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
    const int colour = png_get_color_type(png, info);
    if (static_cast<std::size_t>(width) * height > max_pixels) {
        std::snprintf(trouble.message, sizeof trouble.message, "image is too large (%ux%u)",
                      static_cast<unsigned>(width), static_cast<unsigned>(height));
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colour == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
    out.has_alpha = (colour & PNG_COLOR_MASK_ALPHA) != 0;  // kept: split off into Image::alpha below
    if (colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    out.bit_depth = png_get_bit_depth(png, info);
    const std::size_t row_bytes = png_get_rowbytes(png, info);
    try {
        bytes.resize(row_bytes * height);
        rows.resize(height);
    } catch (...) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw;
    }
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = bytes.data() + y * row_bytes;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    out.image.width = static_cast<int>(width);
    out.image.height = static_cast<int>(height);
    return true;
}

}  // namespace

void write_png(const std::string& path, const Image& image, int bit_depth, bool linear) {
    std::vector<unsigned char> row(static_cast<std::size_t>(image.width) * (image.has_alpha() ? 4 : 3) *
                                   (bit_depth / 8));
    File file(std::fopen(path.c_str(), "wb"));
    if (!file) throw ImageFileError(std::string("cannot open for writing: ") + std::strerror(errno));
    PngTrouble trouble;
    const bool written = write_rows(file.get(), image, bit_depth, linear, row.data(), trouble);
    // A failed fwrite is what libpng calls a "Write Error": the system's reason says more.
    const int write_errno = std::ferror(file.get()) ? errno : 0;
    const bool closed = std::fclose(file.release()) == 0;
    if (write_errno != 0) throw ImageFileError(std::string("cannot write: ") + std::strerror(write_errno));
    if (!written) throw ImageFileError(std::string("cannot write: ") + trouble.message);
    if (!closed) throw ImageFileError(std::string("cannot write: ") + std::strerror(errno));
}

bool has_png_signature(const std::string& path) {
    File file(std::fopen(path.c_str(), "rb"));
    png_byte signature[8];
    return file && std::fread(signature, 1, sizeof signature, file.get()) == sizeof signature &&
           png_sig_cmp(signature, 0, sizeof signature) == 0;
}

PngContents read_png(const std::string& path, std::size_t max_pixels) {
    File file(std::fopen(path.c_str(), "rb"));
    if (!file) throw ImageFileError(std::string("cannot read image: ") + std::strerror(errno));
    PngContents out;
    std::vector<unsigned char> bytes;
    std::vector<png_bytep> rows;
    PngTrouble trouble;
    if (!read_rows(file.get(), max_pixels, out, bytes, rows, trouble))
        throw ImageFileError(std::string("cannot read image: ") + trouble.message);
    Image& image = out.image;
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    image.rgb.resize(pixels * 3);
    if (out.has_alpha) image.add_alpha();
    const std::size_t channels = out.has_alpha ? 4 : 3;
    // As OpenImageIO converts integers to float (a multiply by the reciprocal, not a division),
    // so that the texels stay what they were when it read them.
    const float scale = out.bit_depth == 8 ? 1.0f / 255.0f : 1.0f / 65535.0f;
    auto sample = [&](std::size_t i) {
        return static_cast<float>(out.bit_depth == 8 ? bytes[i] : (bytes[2 * i] << 8) | bytes[2 * i + 1]) * scale;
    };
    for (std::size_t p = 0; p < pixels; ++p) {
        for (std::size_t c = 0; c < 3; ++c) image.rgb[p * 3 + c] = sample(p * channels + c);
        if (out.has_alpha) image.alpha[p] = sample(p * channels + 3);
    }
    return out;
}

}  // namespace luz
