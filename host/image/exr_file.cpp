#include "image/exr_file.h"

#include "image/file_error.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace luz {

void write_exr(const std::string& path, const Image& image, bool half) {
    try {
        // ZIP compresses blocks of 16 lines apart: OpenEXR's threads do them on every core (one
        // thread took 320 ms for a 1024² float image here, as long as two renders of it).
        static const bool threaded = [] {
            Imf::setGlobalThreadCount(static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u)));
            return true;
        }();
        (void)threaded;
        Imf::Header header(image.width, image.height);
        header.compression() = Imf::ZIP_COMPRESSION;
        const Imf::PixelType type = half ? Imf::HALF : Imf::FLOAT;
        const char* names[3] = {"R", "G", "B"};
        for (const char* name : names) header.channels().insert(name, Imf::Channel(type));
        if (image.has_alpha())
            header.channels().insert("A", Imf::Channel(type));  // coverage, not premultiplied into RGB

        // The film is interleaved RGB floats, which OpenEXR reads in place; halves need a copy.
        std::vector<Imath::half> halves;
        if (half) halves.assign(image.rgb.begin(), image.rgb.end());
        char* base = half ? reinterpret_cast<char*>(halves.data())
                          : reinterpret_cast<char*>(const_cast<float*>(image.rgb.data()));
        const std::size_t sample = half ? sizeof(Imath::half) : sizeof(float);
        Imf::FrameBuffer frame;
        for (int c = 0; c < 3; ++c)
            frame.insert(names[c], Imf::Slice(type, base + c * sample, 3 * sample,
                                              3 * sample * static_cast<std::size_t>(image.width)));
        std::vector<Imath::half> alpha_halves;
        if (image.has_alpha()) {
            if (half) alpha_halves.assign(image.alpha.begin(), image.alpha.end());
            char* a = half ? reinterpret_cast<char*>(alpha_halves.data())
                           : reinterpret_cast<char*>(const_cast<float*>(image.alpha.data()));
            frame.insert("A", Imf::Slice(type, a, sample, sample * static_cast<std::size_t>(image.width)));
        }

        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(image.height);
    } catch (const std::exception& e) {  // Iex::BaseExc and std::bad_alloc alike
        throw ImageFileError(std::string("cannot write: ") + e.what());
    }
}

}  // namespace luz
