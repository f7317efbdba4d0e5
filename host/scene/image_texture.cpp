#include "image_texture.h"

#include "image/image_io.h"
#include "limits.h"
#include "text_file.h"
#include "util/error.h"

namespace luz {

Texture load_image_texture(const std::string& path, const std::string& where) {
    // OpenImageIO would happily block on a FIFO or read /dev/zero: only regular files.
    try {
        require_regular_file(path, "texture");
    } catch (const UserError& e) {
        throw UserError(where + ": " + e.what());
    }
    Image image;
    try {
        image = read_image(path);
    } catch (const UserError& e) {
        std::string message = e.what();  // OpenImageIO's messages may span lines
        for (char& c : message) {
            if (c == '\n' || c == '\r') c = ' ';
        }
        throw UserError(where + ": " + message);
    }
    if (image.width > limits::kMaxTextureSide || image.height > limits::kMaxTextureSide) {
        throw UserError(where + ": texture " + path + " is " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + "; at most " + std::to_string(limits::kMaxTextureSide) +
                        " texels a side are supported");
    }
    Texture t;
    t.kind = TextureKind::Image;
    t.path = path;
    t.width = image.width;
    t.height = image.height;
    t.texels.assign(image.rgb.begin(), image.rgb.end());
    return t;
}

}  // namespace luz
