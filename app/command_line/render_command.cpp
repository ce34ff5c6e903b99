// --render --out IMG.png: one still of the scene (with --compare, an A/B split).
#include "command_line.h"

#include "exit_codes.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--render";
    RenderArgs& r = c.render;
    app.add_flag("--render", r.chosen, "Headless: render one still to --out")->group(group);
    app.add_option("--compare", r.compare, "--render: a preset (as --preset takes) drawn left of --split, the still right of it")
        ->group(group);
    app.add_option("--split", r.split, "--render --compare: where the split is, a fraction of the width")
        ->check(finiteNumber())
        ->capture_default_str()
        ->group(group);
    app.add_option("--measured", r.measured,
                   "--render: every material drawn from this measured BRDF (a name --list-measured gives, or a MERL .binary file)")
        ->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& common) {
    const RenderArgs& r = c.render;
    const SceneArgs& s = c.scene;
    if (c.out.empty()) {
        std::cerr << "phong-editor: --render needs --out IMG.png\n";
        return exit_code::kBadInput;
    }
    StillOptions o{common, std::nullopt, s.primitive, {}, std::nullopt, c.out};
    if (!s.model.empty()) o.model = s.model;
    o.presets = s.presets;
    if (!s.camera.empty()) o.camera = s.camera;
    if (!s.lightsRig.empty()) o.lightsRig = s.lightsRig;
    if (!r.compare.empty()) o.compare = r.compare;
    if (!s.sceneSession.empty()) {
        if (!s.model.empty()) {
            std::cerr << "phong-editor: --render takes --model or --scene, not both\n";
            return exit_code::kBadInput;
        }
        o.session = s.sceneSession;
        o.sessionFinal = true;
    }
    o.split = static_cast<float>(r.split);
    if (!r.measured.empty()) o.measured = r.measured;
    o.display = displayOptionsOf(c.display);
    o.converge = c.converge;
    return runStill(o, std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kRenderCommand{addOptions, [](const CommandLine& c) { return c.render.chosen; }, run};

} // namespace phong
