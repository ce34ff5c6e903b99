// The scene object of a session (what the autosave holds), and its round trip.
#include "fuzz_input.h"
#include "phong/core/json_place.h"
#include "phong/core/scene_json.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        const JsonContext context{"fuzz.json", fuzz::kNowhere, nullptr};
        const Scene scene = sceneFromJson(parseJsonText(fuzz::bytes(data, size), "fuzz.json"), Place(context, "scene"));
        const std::string saved = toJson(scene, fuzz::kNowhere).dump();
        const Scene back = sceneFromJson(parseJsonText(saved, "saved.json"), Place(context, "scene"));
        if (!(back == scene)) std::abort();
    });
}
