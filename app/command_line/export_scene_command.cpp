// --export OUT.gltf|OUT.glb|OUT.obj: the scene --render would draw, as a file other programs open.
#include "command_line.h"

#include "exit_codes.h"

#include "phong/core/obj_export.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--export";
    ExportSceneArgs& e = c.exportScene;
    app.add_option("--export", e.out,
                   "Headless: write the scene --render would draw (--model, --scene or --primitive, --preset, --camera) as OUT.gltf "
                   "(with OUT.bin), OUT.glb or OUT.obj (with OUT.mtl)")
        ->group(group);
    app.add_option("--export-maps", e.maps,
                   "--export to .obj: copy each map's image beside the MTL (copy, the default) or name it where it is (reference)")
        ->check(CLI::IsMember({std::string(kMapFilesNames[0].second), std::string(kMapFilesNames[1].second)}))
        ->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& common) {
    const SceneArgs& s = c.scene;
    if (!s.model.empty() && !s.sceneSession.empty()) {
        std::cerr << "phong-editor: --export takes --model or --scene, not both\n";
        return exit_code::kBadInput;
    }
    ExportSceneOptions o{StillOptions{common, std::nullopt, s.primitive, {}, std::nullopt, {}}, c.exportScene.out};
    if (!s.model.empty()) o.still.model = s.model;
    for (const auto& [value, name] : kMapFilesNames)
        if (name == c.exportScene.maps) o.maps = value;
    o.still.presets = s.presets;
    if (!s.camera.empty()) o.still.camera = s.camera;
    if (!s.lightsRig.empty()) o.still.lightsRig = s.lightsRig;
    if (!s.sceneSession.empty()) {
        o.still.session = s.sceneSession;
        o.still.sessionFinal = true;
    }
    return runExportScene(o, std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kExportSceneCommand{addOptions, [](const CommandLine& c) { return !c.exportScene.out.empty(); }, run};

} // namespace phong
