// --lobe --preset P.json --out lobe.csv|lobe.png: a material's reflection lobe.
#include "command_line.h"

#include "exit_codes.h"

#include <iostream>

namespace phong {
namespace {

void addOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "--lobe";
    LobeArgs& l = c.lobe;
    app.add_flag("--lobe", l.chosen, "Headless: write --preset's reflection lobe (--shading, --incidence) to --out .csv or .png")
        ->group(group);
    app.add_option("--incidence", l.incidence, "--lobe: the light's angle from the normal, degrees")
        ->check(finiteNumber())
        ->capture_default_str()
        ->group(group);
    app.add_flag("--normalize-energy", l.normalizeEnergy, "--lobe: with energy normalisation (the scene's normalize_energy)")
        ->group(group);
}

int run(const CommandLine& c, const HeadlessCommon& /*common*/) {
    const std::optional<ShadingModel> shading = shadingFromString(c.shading);
    if (c.scene.presets.size() != 1 || c.out.empty() || !shading) {
        std::cerr << "phong-editor: --lobe needs one --preset P.json, --out lobe.csv or lobe.png, and --shading phong or "
                     "blinn-phong\n";
        return exit_code::kBadInput;
    }
    const LobeArgs& l = c.lobe;
    return runLobe(LobeOptions{c.scene.presets.front(), *shading, l.normalizeEnergy, static_cast<float>(l.incidence), c.out, c.quiet},
                   std::cout, std::cerr);
}

} // namespace

const HeadlessCommand kLobeCommand{addOptions, [](const CommandLine& c) { return c.lobe.chosen; }, run};

} // namespace phong
