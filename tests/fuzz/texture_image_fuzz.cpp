// A texture map's bytes, as every map (OBJ, MTL, glTF images, a drop) is decoded: every format
// stb_image reads here (PNG, JPEG, TGA, BMP, GIF, PSD, PIC) and our own PGM/PPM reader. Every
// texel of an image accepted is read, so a decoder that hands over fewer bytes than it claims is
// an over-read ASan reports.
#include "fuzz_input.h"
#include "phong/core/texture_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        const TextureImage image = decodeTextureImage(fuzz::bytes(data, size), "fuzz.png");
        if (image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4u)
            __builtin_trap(); // the size the image says is the size it has
        volatile std::uint8_t seen = 0;
        for (const std::uint8_t byte : image.rgba) seen = seen ^ byte;
    });
}
