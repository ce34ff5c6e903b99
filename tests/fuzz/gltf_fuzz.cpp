// A glTF file's bytes (JSON, or a GLB when they start with its magic), through tinygltf, the
// importer's checks of every index it follows and the material conversion.
#include "fuzz_input.h"
#include "phong/core/gltf.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        Diagnostics diagnostics;
        const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
        parseGltf(std::string(fuzz::bytes(data, size)), std::string(fuzz::kNowhere) + (glb ? "/fuzz.glb" : "/fuzz.gltf"),
                  &diagnostics);
    });
}
