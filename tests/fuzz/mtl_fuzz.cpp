// An MTL material library's text, as File > Import .mtl reads it.
#include "fuzz_input.h"
#include "phong/core/mtl.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        Diagnostics diagnostics;
        for (const Material& m : parseMtl(fuzz::bytes(data, size), "fuzz.mtl", &diagnostics)) materialToMtl(m);
    });
}
