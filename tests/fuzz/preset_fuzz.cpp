// A material preset file, and the preset written back from what was read.
#include "fuzz_input.h"
#include "phong/core/json_place.h"
#include "phong/core/preset.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        const JsonContext context{"fuzz.json", fuzz::kNowhere, nullptr};
        const Material m = presetFromJson(parseJsonText(fuzz::bytes(data, size), "fuzz.json"), Place(context, ""));
        // Round trip: what is saved reads back as the same material.
        const Json saved = presetToJson(m);
        const Material back = presetFromJson(parseJsonText(saved.dump(), "saved.json"), Place(context, ""));
        if (!(back == m)) std::abort();
    });
}
