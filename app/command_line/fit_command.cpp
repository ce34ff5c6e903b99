// --fit --ref REF.png --out FITTED.json: a material fitted to a reference image.
#include "command_line.h"

#include "exit_codes.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--fit";
    FitArgs& f = c.fit;
    app.add_flag("--fit", f.chosen, "Headless: fit a material to --ref (of --model, --primitive or --scene) and write it to --out")
        ->group(group);
    app.add_option("--ref", f.reference, "--fit: the reference image (PNG), of the size the scene is drawn at")->group(group);
    app.add_option("--mask", f.mask, "--fit: a PNG of the reference's size; only pixels brighter than mid-grey are fitted")->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& common) {
    const FitArgs& f = c.fit;
    const SceneArgs& s = c.scene;
    const int sources = int(!s.model.empty()) + int(!s.sceneSession.empty());
    if (f.reference.empty() || c.out.empty() || sources > 1 || s.presets.size() > 1) {
        std::cerr << "phong-editor: --fit needs --ref REF.png, --out FITTED.json, at most one of --model or --scene "
                     "(else --primitive), and at most one --preset START.json\n";
        return exit_code::kBadInput;
    }
    FitOptions o;
    o.common = common;
    o.reference = f.reference;
    if (!f.mask.empty()) o.mask = f.mask;
    if (!s.model.empty()) o.scene.model = s.model;
    o.scene.primitive = s.primitive;
    if (!s.sceneSession.empty()) o.scene.session = s.sceneSession;
    o.scene.presets = s.presets;
    if (!s.camera.empty()) o.scene.camera = s.camera;
    if (!s.lightsRig.empty()) o.scene.lightsRig = s.lightsRig;
    o.scene.display = displayOptionsOf(c.display);
    if (c.sizeGiven) o.sizeGiven = common.size;
    if (!s.material.empty()) o.material = s.material;
    o.outFile = c.out;
    return runFit(o, std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kFitCommand{addOptions, [](const CommandLine& c) { return c.fit.chosen; }, run};

} // namespace phong
