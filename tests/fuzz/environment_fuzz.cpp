// An environment panorama's bytes (.hdr, .png, .jpg), as --environment and a drop read them, then
// the prefiltering every read image goes through, on a small image's worth.
#include "fuzz_input.h"
#include "phong/core/environment.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        Diagnostics diagnostics;
        const EnvironmentImage image = decodeEnvironmentImage(fuzz::bytes(data, size), "fuzz.hdr", &diagnostics);
        // The chain of an image past 64 x 32 is the same code at more texels: the small ones say it.
        if (image.width <= 64 && image.height <= 32) (void)environmentLobes(image);
    });
}
