// The measured materials' commands: --fit-measured NAME --out P.json (a Phong or Blinn-Phong fit
// of a measured BRDF) and --list-measured (the shipped names).
#include "command_line.h"

#include "exit_codes.h"

#include "phong/core/measured_library.h"

#include <iostream>

namespace phong {
namespace {

void addFitMeasuredOptions(CLI::App& app, CommandLine& c) {
    const std::string group = "Measured materials";
    MeasuredArgs& m = c.measured;
    app.add_option("--fit-measured", m.fitMeasured,
                   "Headless: fit a Phong or Blinn-Phong material (--shading) to a measured one (a name --list-measured gives, "
                   "or a MERL .binary file) and write it to --out as a preset")
        ->group(group);
    app.add_option("--ngan", m.nganFits, "--fit-measured: Ngan et al.'s published fits (ngan_blinnphong.fit), to report their error too")
        ->group(group);
}

int runFitMeasuredCommand(const CommandLine& c, const HeadlessCommon& /*common*/) {
    const std::optional<ShadingModel> shading = shadingFromString(c.shading);
    if (c.out.empty() || !shading || *shading == ShadingModel::Gouraud) {
        std::cerr << "phong-editor: --fit-measured needs --out P.json and --shading phong or blinn-phong\n";
        return exit_code::kBadInput;
    }
    FitMeasuredOptions o{c.measured.fitMeasured, *shading, std::nullopt, c.out, c.quiet};
    if (!c.measured.nganFits.empty()) o.nganFits = c.measured.nganFits;
    return runFitMeasured(o, std::cout, std::cerr);
}

void addListMeasuredOptions(CLI::App& app, CommandLine& c) {
    app.add_flag("--list-measured", c.measured.list, "Headless: print the names of the 100 shipped measured materials")
        ->group("Measured materials");
}

int runListMeasuredCommand(const CommandLine& /*c*/, const HeadlessCommon& /*common*/) {
    for (const std::string& name : shippedMeasuredNames()) std::cout << name << "\n";
    return exit_code::kOk;
}

} // namespace

const HeadlessCommand kFitMeasuredCommand{addFitMeasuredOptions, [](const CommandLine& c) { return !c.measured.fitMeasured.empty(); },
                                          runFitMeasuredCommand};
const HeadlessCommand kListMeasuredCommand{addListMeasuredOptions, [](const CommandLine& c) { return c.measured.list; },
                                           runListMeasuredCommand};

} // namespace phong
