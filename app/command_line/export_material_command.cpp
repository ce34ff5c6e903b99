// --export-material glsl|mtl|three --out FILE (and --export-glsl): one material, of --preset or
// of --scene's (--material picks which).
#include "command_line.h"

#include "exit_codes.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--export-material";
    ExportMaterialArgs& e = c.exportMaterial;
    app.add_option("--export-material", e.format,
                   "Headless: write one material (--preset P, or --scene S [--material ID]) to --out as glsl (a fragment shader), mtl "
                   "or three (MeshPhongMaterial JSON)")
        ->group(group);
    app.add_flag("--export-glsl", e.glsl, "Headless: the same as --export-material glsl")->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& common) {
    ExportMaterialOptions o{common, c.exportMaterial.format, c.scene.presets, std::nullopt, std::nullopt, c.out};
    if (!c.scene.sceneSession.empty()) o.scene = c.scene.sceneSession;
    if (!c.scene.material.empty()) o.material = c.scene.material;
    return runExportMaterial(o, std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kExportMaterialCommand{addOptions, [](const CommandLine& c) { return !c.exportMaterial.format.empty(); }, run};

} // namespace phong
