// A "set" event's path and value: the first line is the path, the rest the JSON value, applied
// to the default scene (which has lights "key" and "fill") with a material whose id holds a dot
// and a part assignment, as the session player applies it.
#include "fuzz_input.h"
#include "phong/core/json_place.h"
#include "phong/core/property_path.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    const std::string_view input = fuzz::bytes(data, size);
    const std::size_t newline = input.find('\n');
    if (newline == std::string_view::npos) return 0;
    const std::string_view path = input.substr(0, newline);
    return fuzz::refuseOrAccept([&] {
        const JsonContext context{"fuzz.json", fuzz::kNowhere, nullptr};
        const Place place(context, "value");
        Scene scene = defaultScene();
        scene.materials.emplace("Material.001", Material{});
        scene.assign.emplace("Left", "Material.001");
        const Scene before = scene;
        const Json previous = getProperty(scene, path, place);
        try {
            setProperty(scene, path, parseJsonText(input.substr(newline + 1), "fuzz.json"), place);
        } catch (const InputError&) {
            if (!(scene == before)) std::abort(); // a refused edit leaves the scene as it was
            throw;
        }
        setProperty(scene, path, previous, place); // undo restores the scene exactly
        if (!(scene == before)) std::abort();
    });
}
