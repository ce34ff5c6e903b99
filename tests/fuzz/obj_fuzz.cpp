// An OBJ file's text, through the checker, tinyobjloader and the mesh builder.
#include "fuzz_input.h"
#include "phong/core/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        Diagnostics diagnostics;
        parseObj(fuzz::bytes(data, size), std::string(fuzz::kNowhere) + "/fuzz.obj", &diagnostics);
    });
}
